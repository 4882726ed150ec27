"""Parameter studies: validation of the config entries, the sweep, the summary."""

import pytest

from grainbreak.config import validate as config
from grainbreak.generated import cache as artefacts
from grainbreak.model import parameters as params
from grainbreak.outputs import studies
from grainbreak.solve import closedform


def check_study(name, entry, cfg):
    """A study entry through the very validation the workflow runs: the filled-in study."""
    return config.validate_config({**cfg, "studies": {name: entry}})["studies"][name]


@pytest.mark.parametrize("entry, needle", [
    ({"base": "fig5", "vary": {}}, "one or two parameters"),
    ({"base": "nope", "vary": {"alpha": [2.0]}}, "base"),
    ({"base": "fig5", "vary": {"alpha": {"lin": [3.0, 1.0, 5]}}}, "reversed"),
    ({"base": "fig5", "vary": {"alpha": {"lin": [1.0, 1.0, 5]}}}, "reversed"),
    ({"base": "fig5", "vary": {"alpha": {"log": [-1.0, 1.0, 5]}}}, "> 0"),
    ({"base": "fig5", "vary": {"alpha": {"lin": [1.0, 2.0, 1]}}}, ">= 2"),
    ({"base": "fig5", "vary": {"alpha": []}}, "empty"),
    ({"base": "fig5", "vary": {"k9": [1.0]}}, "not a parameter"),
    ({"base": "fig5", "vary": {"k1n": [-1.0]}}, "must be"),
    ({"base": "fig5", "vary": {"theta_b_energy": ["bogus"]}}, "paper_38"),
    ({"base": "fig5", "vary": {"alpha": [2.0]}, "route": "fast"}, "route"),
    ({"base": "fig5", "vary": {"alpha": [2.0]}, "plot": "map"}, "two varied"),
    ({"base": "fig5", "vary": {"alpha": [2.0], "beta": [1.0]}, "plot": "lines"}, "one varied"),
    ({"base": "fig5", "vary": {"alpha": [2.0]}, "colour": "red"}, "unknown key"),
    ({"base": "fig5", "vary": {"alpha": [2.0]}, "chunks": 0}, "chunks"),
])
def test_bad_study_is_refused_with_its_name(cfg, entry, needle):
    with pytest.raises(config.ConfigError) as err:
        check_study("my_study", entry, cfg)
    msg = str(err.value)
    assert "my_study" in msg and needle in msg and "\n" not in msg


def test_bad_study_refused_by_the_config_validation(cfg):
    bad = {**cfg, "studies": {"x": {"base": "fig5", "vary": {"alpha": {"lin": [2.0, 1.0, 3]}}}}}
    with pytest.raises(config.ConfigError, match="studies.x"):
        config.validate_config(bad)


def test_sweep_and_chunks_cover_every_point_once(cfg):
    st = check_study("m", {"base": "fig5", "vary": {"alpha": {"lin": [1.0, 4.0, 7]},
                                                             "beta": [0.5, 2.0]}, "chunks": 3}, cfg)
    pts = studies.points(st)
    assert len(pts) == 14
    got = [p for i in range(3) for p in studies.chunk(st, i)]
    assert got == pts


def test_a_point_reproduces_the_closed_form(cfg):
    st = check_study("s", {"base": "fig5", "vary": {"beta": [0.6]}}, cfg)
    row, _ = studies.evaluate_point(cfg, st, {"beta": 0.6}, artefacts.derived_module())
    ref = closedform.breakage(artefacts.derived_module(), params.resolve(cfg, "fig5", {"beta": 0.6}),
                              params.resolve_choices(cfg))
    assert row["Delta_b"] == ref.Delta_b and row["criterion"] == ref.criterion


def test_a_point_where_the_solver_fails_is_reported_not_crashed(cfg, monkeypatch):
    """Numerical trouble at one point of a sweep: that point's status says so, the sweep goes on."""
    from grainbreak.core.errors import SolverError

    def fail(*a, **k):
        raise SolverError(3, "4-3", "Newton did not converge (planted)")

    monkeypatch.setattr(studies, "solve_events", fail)
    st = check_study("s", {"base": "fig5", "vary": {"beta": [0.6]}, "route": "events"}, cfg)
    row, curve = studies.evaluate_point(cfg, st, {"beta": 0.6}, artefacts.derived_module())
    assert row["status"].startswith("numerical trouble: step 3") and row["Delta_b"] is None and curve is None
    assert list(row)[-2:] == ["rel_drop", "criterion_code"]


def test_study_captions_are_words_made_from_the_entry_and_the_summary(cfg):
    """results/report.html and Snakemake's report caption each study in words -- what was varied over
    which values, the base set, the route, which criterion governs where -- made from its config entry
    and summary (grainbreak.outputs.captions), not a Python dict."""
    import pathlib

    from grainbreak.outputs import captions as C

    mod = artefacts.derived_module()
    template = (pathlib.Path(__file__).resolve().parent.parent / "workflow/report/study.rst").read_text()
    for name in ("alpha_beta_map", "mu_m_duplicate"):
        study = cfg["studies"][name]
        pts = studies.points(study)[:: max(1, len(studies.points(study)) // 9)]
        rows = [studies.evaluate_point(cfg, study, pt, mod)[0] for pt in pts]
        text = C.render(template, C.study_context(studies.summarize(name, study, rows)))
        assert "{" not in text and "'" not in text and text.startswith(f"Parameter study {name}: ")
        for k, spec in study["vary"].items():
            if isinstance(spec, list):
                assert f"{k} = " + " and ".join(str(v) for v in spec) in text  # two values: "a and b"
            else:
                (kind, (a, b, n)), = spec.items()
                assert f"{k} from {a:.4g} to {b:.4g} ({n} values{', log' if kind == 'log' else ''})" in text
        assert f"around the set {study['base']}; {C.ROUTE_WORDS[study['route']]};" in text
        crit = {r["criterion"] for r in rows}
        assert (f"{crit.pop()} governs everywhere" in text) if len(crit) == 1 else ("governs at" in text)
    assert C.vary_words({"alpha": {"lin": [1.0, 10.0, 37]}, "beta": {"log": [0.2, 5.0, 37]}}) == \
        "alpha from 1 to 10 (37 values) × beta from 0.2 to 5 (37 values, log)"
    assert C.governs_words({"shear": 3, "tension": 1}, 4) == "shear governs at 3, tension governs at 1 of 4 points"
    with pytest.raises(Exception, match="nope"):
        C.render("{{ nope }}", {})  # a caption never shows an empty hole


def test_one_caption_file_serves_every_study():
    """Snakemake's report reads one caption file for all of a rule's outputs and renders it with the
    job's wildcards: the file picks the study's own text."""
    from types import SimpleNamespace

    from grainbreak.outputs import captions as C

    text = C.per_study({"a_b": "caption of a_b", "c1": "caption of c1"})
    for study in ("a_b", "c1"):
        got = C.render(text, {"snakemake": SimpleNamespace(wildcards=SimpleNamespace(study=study))})
        assert got.strip() == f"caption of {study}"
    with pytest.raises(ValueError, match="braces"):
        C.per_study({"x": "a {{ b }}"})
