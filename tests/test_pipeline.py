"""End-to-end Snakemake runs in a copy of the repository (tracked + untracked-not-ignored files).

The cold build runs once per session (conftest fixture `clean_build`); `built` is a copy of it that
the tests below reuse and leave as they found it (up to date).  Snakemake is the one of the venv running the tests;
the copy's own src/ comes first on PYTHONPATH so the copy is self-contained.
"""

from __future__ import annotations

import json
import os
import re
import time
from pathlib import Path

import pytest
import yaml
from repo_copy import clone_build, copy_repo, snakemake, tree_state

pytestmark = pytest.mark.slow

REPO = Path(__file__).resolve().parent.parent
TARGETS = ("results/figures/fig5.pdf", "results/figures/fig5.png", "results/derivation/derivation.json",
           "results/figures/fig6.pdf", "results/figures/fig6.png", "results/figures/fig7.pdf",
           "results/figures/fig7.png",
           "results/errata/errata.json", "results/errata/errata.md", "results/errata/errata.html")
ERRATA_JOBS = {"check_equations", "errata_report"}  # the report job writes impact.json too
SEC3_JOBS = {"sec3_data", "fig6", "fig7"}
BENCH_JOBS = {"work_precision", "stress_test"}
STUDY_JOBS = {"study_chunk", "study_merge"}
SHOW_JOBS = {"notebook", "site"}  # they show the figures and the report: any of those changing re-runs them
CAPTION_JOB = {"captions"}  # the captions quote the figures' data and the errata counts
# every verdict over the unknowns: not in the default build (config robustness.in_report: false)
ROBUSTNESS_JOBS = {"robustness_chunk", "robustness_merge"}
FIT_JOBS = {"fit"}
MANIFEST_JOB = {"manifest"}  # hashes every artefact: runs after any job
MODEL_ENTRIES_JOB = {"model_entries"}  # Sec. 3 and release entries: from the model alone, not the equation files
ALL_JOBS = ({"derive", "codegen", "printed_closed_form", "fig5_data", "dem_run", "fig5", "check_claims", "all"} | ERRATA_JOBS
            | MODEL_ENTRIES_JOB
            | SEC3_JOBS | BENCH_JOBS | STUDY_JOBS | SHOW_JOBS | CAPTION_JOB | MANIFEST_JOB | FIT_JOBS)


def job_stats(output: str) -> dict[str, int]:
    """The 'Job stats' table of a Snakemake run: {rule: count}, without the 'total' row."""
    lines = output.splitlines()
    try:
        i = next(n for n, line in enumerate(lines) if line.strip() == "Job stats:")
    except StopIteration:
        return {}
    assert lines[i + 1].split() == ["job", "count"], lines[i + 1]
    assert set(lines[i + 2].replace(" ", "")) == {"-"}, lines[i + 2]
    stats = {}
    for line in lines[i + 3:]:
        parts = line.split()
        if len(parts) != 2 or not parts[1].isdigit():
            break
        if parts[0] == "total":
            assert int(parts[1]) == sum(stats.values())
            break
        stats[parts[0]] = int(parts[1])
    return stats


def rule_lines(output: str) -> set[str]:
    """Rules named in 'rule NAME:' / 'localrule NAME:' job headers."""
    return set(re.findall(r"^\s*(?:local)?rule (\w+):\s*$", output, re.M))


def touch_later(path: Path, newer_than: Path):
    """Give `path` an mtime later than its own and than `newer_than`'s, but not in the future
    (Snakemake compares script and output mtimes; a future mtime would stay 'newer' after a rerun)."""
    floor = max(path.stat().st_mtime_ns, newer_than.stat().st_mtime_ns)
    while time.time_ns() <= floor + 1_000_000:
        time.sleep(0.01)
    t = time.time_ns()
    os.utime(path, ns=(t, t))
    assert path.stat().st_mtime_ns > floor


@pytest.fixture(scope="module")
def built(clean_build, tmp_path_factory):
    """A copy of the session's clean build (conftest.clean_build), which the tests below may edit."""
    src, r = clean_build
    return clone_build(src, tmp_path_factory.mktemp("repo")), r


def test_cold_build(built):
    work, r = built
    stats = job_stats(r.output)
    assert set(stats) == ALL_JOBS, stats
    for rel in TARGETS:
        path = work / rel
        assert path.is_file() and path.stat().st_size > 0, rel
    assert (work / "results/figures/fig5.pdf").read_bytes().startswith(b"%PDF-")
    assert (work / "results/figures/fig5.png").read_bytes().startswith(b"\x89PNG\r\n\x1a\n")
    der = json.loads((work / "results/derivation/derivation.json").read_text())
    assert isinstance(der, dict) and der
    # the notebook's cells print to stdout only (the order of stdout against stderr would depend on the
    # kernel's flush timing), and no two stream outputs are next to each other (grainbreak.outputs.kernel.settle)
    nb = json.loads((work / "results/notebook/notebook.ipynb").read_text())
    for cell in nb["cells"]:
        kinds = [o.get("name", o["output_type"]) for o in cell.get("outputs", [])]
        assert "stderr" not in kinds, cell["id"]
        assert all(not (a == b == "stdout") for a, b in zip(kinds, kinds[1:])), cell["id"]


def test_second_run_nothing_to_do(built):
    work, _ = built
    r = snakemake(work, "-j2", "-n")
    assert r.returncode == 0, r.output[-5000:]
    assert "Nothing to be done" in r.output
    assert job_stats(r.output) == {} and rule_lines(r.output) == set()


def test_touch_fig5_script_reruns_only_fig5(built):
    work, _ = built
    before = tree_state(work / "results")
    touch_later(work / "workflow/scripts/fig5.py", work / "results/figures/fig5.pdf")

    dry = snakemake(work, "-j2", "-n")
    assert dry.returncode == 0, dry.output[-5000:]
    stats = job_stats(dry.output)
    assert stats, dry.output[-3000:]
    assert set(stats) - {"all"} == {"fig5"} | SHOW_JOBS | MANIFEST_JOB, stats
    assert stats["fig5"] == 1
    assert rule_lines(dry.output) - {"all"} == {"fig5"} | SHOW_JOBS | MANIFEST_JOB
    for rule in ("derive", "codegen", "fig5_data", "printed_closed_form"):
        assert rule not in stats and rule not in rule_lines(dry.output)
    assert tree_state(work / "results") == before, "a dry run changed results/"

    # run it for real: only the figure is redrawn, and the copy is up to date again
    real = snakemake(work, "-j2")
    assert real.returncode == 0, real.output[-5000:]
    assert set(job_stats(real.output)) - {"all"} == {"fig5"} | SHOW_JOBS | MANIFEST_JOB
    after = tree_state(work / "results")
    changed = {p for p in after if after[p] != before.get(p)}
    assert {"figures/fig5.pdf", "figures/fig5.png"} <= changed
    shown = {"notebook/notebook.ipynb", "notebook/notebook.html", "report.html", "logs/notebook.log", "logs/site.log",
             "manifest.json", "logs/manifest.log"}
    shown |= {f"benchmarks/rules/{r}.tsv" for r in ("fig5", "notebook", "site", "manifest")}  # the jobs' timings
    assert changed <= {"figures/fig5.pdf", "figures/fig5.png", "logs/fig5.log"} | shown, changed
    again = snakemake(work, "-j2", "-n")
    assert "Nothing to be done" in again.output, again.output[-3000:]


def test_robustness_joins_the_default_build_only_when_asked(tmp_path_factory):
    """robustness.in_report: false (the default) leaves the study out of `all` and of the errata report;
    true brings its chunk and merge jobs into the default build, ahead of the report."""
    work = copy_repo(tmp_path_factory.mktemp("robust") / "repo")
    r = snakemake(work, "-j2", "-n")
    assert r.returncode == 0, r.output[-3000:]
    assert not ROBUSTNESS_JOBS & set(job_stats(r.output))
    cfg = (work / "config/config.yaml").read_text()
    assert "  in_report: false\n" in cfg
    (work / "config/config.yaml").write_text(cfg.replace("  in_report: false\n", "  in_report: true\n"))
    r = snakemake(work, "-j2", "-n")
    assert r.returncode == 0, r.output[-3000:]
    stats = job_stats(r.output)
    assert ROBUSTNESS_JOBS <= set(stats) and stats["robustness_chunk"] == 4, stats
    assert set(job_stats(r.output)) >= ALL_JOBS


def test_one_figure_target_builds_only_its_inputs(tmp_path_factory):
    """From nothing, `snakemake results/figures/fig6.pdf` runs only what Fig. 6 needs."""
    work = copy_repo(tmp_path_factory.mktemp("fig6only"))
    r = snakemake(work, "-j2", "-n", "results/figures/fig6.pdf")
    assert r.returncode == 0, r.output[-3000:]
    assert set(job_stats(r.output)) == {"derive", "codegen", "printed_closed_form", "sec3_data", "fig6"}, job_stats(r.output)


@pytest.mark.parametrize("eq, expected", [
    # not used by any figure: only the check and the report (and its readers, the captions quote its counts)
    ("12", ERRATA_JOBS | SHOW_JOBS | CAPTION_JOB | MANIFEST_JOB),
    ("35", ERRATA_JOBS | SEC3_JOBS | SHOW_JOBS | CAPTION_JOB | MANIFEST_JOB
     | {"printed_closed_form", "fig5_data", "fig5", "check_claims"}),
])
def test_editing_one_equation_reruns_only_what_uses_it(built, eq, expected):
    work, _ = built
    path = work / f"paper/equations/eq{int(eq):02d}.yaml"
    original = path.read_text()
    try:
        path.write_text(original + "# an edit of the transcription\n")
        dry = snakemake(work, "-j2", "-n")
        assert dry.returncode == 0, dry.output[-3000:]
        assert set(job_stats(dry.output)) - {"all"} == expected, job_stats(dry.output)
    finally:
        path.write_text(original)
    assert "Nothing to be done" in snakemake(work, "-j2", "-n").output


def test_editing_one_equation_rechecks_only_its_changed_items(built):
    """Issue #14: a note of (30) edited -> the audit checks nothing again (a note is not part of the
    check), a formula of (30) edited -> that item alone (the others come from the per-item cache, in
    .snakemake/grainbreak/, never in results/); checks.json is what a check of every item from nothing
    gives."""
    from grainbreak.audit.impact_memo import EQUATION, STATIC
    from grainbreak.audit.incremental import LAST_RUN, audit
    from grainbreak.core.memo import Memo

    work, _ = built
    path = work / "paper/equations/eq30.yaml"
    original = path.read_text()
    memo = Memo(str(work / ".snakemake/grainbreak"))
    impact = (work / "results/errata/impact.json").read_text()
    try:
        for edited, checked in ((original.replace("note: '", "note: '(edited) ", 1), []),
                                (original.replace("3*u - sqrt(3)*v", "3*u + sqrt(3)*v", 1), ["30/dpsi31_du"])):
            static_keys, equation_keys = memo.keys(STATIC), memo.keys(EQUATION)
            path.write_text(edited)
            r = snakemake(work, "-j2")
            assert r.returncode == 0, r.output[-3000:]
            assert set(job_stats(r.output)) - {"all"} == ERRATA_JOBS | SHOW_JOBS | CAPTION_JOB | MANIFEST_JOB, \
                job_stats(r.output)
            assert memo.get(LAST_RUN, "check_equations")["checked"] == checked
            checks = json.loads((work / "results/errata/checks.json").read_text())
            fresh = audit(str(work / "paper"), str(work / "results/derivation/derivation.json"), None)
            assert checks["entries"] == fresh.entries
            # the impact: from its memo after the note's edit (same keys, same bytes); after the formula's,
            # (30)'s part computed again (the item is now an erratum, with an impact entry) and the rest,
            # the part no erratum changes included, from the memo
            now = json.loads((work / "results/errata/impact.json").read_text())
            assert memo.keys(STATIC) == static_keys and len(static_keys) == 1
            if not checked:
                assert memo.keys(EQUATION) == equation_keys
                assert (work / "results/errata/impact.json").read_text() == impact
            else:
                assert len(set(memo.keys(EQUATION)) - set(equation_keys)) == 1
                assert len(memo.keys(EQUATION)) == len(equation_keys)
                assert "30/dpsi31_du" in now["impact"] and "30/dpsi31_du" not in json.loads(impact)["impact"]
        assert not (work / "results/.snakemake").exists()
    finally:
        path.write_text(original)
    r = snakemake(work, "-j2")
    assert r.returncode == 0, r.output[-3000:]
    assert "Nothing to be done" in snakemake(work, "-j2", "-n").output


def test_errata_report_is_complete(built):
    work, _ = built
    rep = json.loads((work / "results/errata/errata.json").read_text())
    ids = {e["id"] for e in rep["entries"]}
    assert {str(i) for i in range(1, 58)} <= ids and "params" in ids
    for e in rep["entries"]:
        assert {"id", "item", "status", "printed", "corrected", "evidence", "impact"} <= set(e)
    assert sum(rep["summary"]["counts"].values()) == len(rep["entries"])
    html = (work / "results/errata/errata.html").read_text()
    assert "<math" in html and "http://" not in html.replace("http://www.w3.org/1998/Math/MathML", "")
    assert "https://" not in html and "<script" not in html


def test_adding_a_study_runs_only_its_jobs(built):
    """The README's worked example: a new study is one config entry; a dry run lists only its jobs."""
    work, _ = built
    path = work / "config/config.yaml"
    original = path.read_text()
    try:
        path.write_text(original + "  my_beta_scan:\n    base: fig5\n    vary: {beta: {log: [0.5, 4.0, 5]}}\n"
                        "    chunks: 1\n")
        dry = snakemake(work, "-j2", "-n")
        assert dry.returncode == 0, dry.output[-3000:]
        assert set(job_stats(dry.output)) - {"all"} == {"study_merge", "captions", "site", "manifest"}, \
            job_stats(dry.output)
        assert "results/studies/my_beta_scan/figure.pdf" in dry.output
    finally:
        path.write_text(original)
    assert "Nothing to be done" in snakemake(work, "-j2", "-n").output


def _bad_R(cfg):
    cfg["paper_constants"]["R"] = -1
    return ["paper_constants", "R = -1"]


def _unknown_key(cfg):
    cfg["not_a_config_key"] = {"x": 1}
    return ["not_a_config_key"]


def _bad_choice(cfg):
    cfg["choices"]["theta_b_energy"] = "bogus"
    return ["theta_b_energy", "bogus"]


def _bad_sec3(cfg):
    cfg["sec3"]["cell_area"] = -1.0
    return ["sec3", "cell_area"]


@pytest.mark.parametrize("mutate", [_bad_R, _unknown_key, _bad_choice, _bad_sec3],
                         ids=["R=-1", "unknown-key", "choice-bogus", "sec3-cell-area"])
def test_bad_config_rejected_before_any_job(built, mutate):
    work, _ = built
    cfg = yaml.safe_load((work / "config/config.yaml").read_text())
    needles = mutate(cfg)
    bad = work / "bad.yaml"
    bad.write_text(yaml.safe_dump(cfg, sort_keys=False))
    script = work / "workflow/scripts/fig5.py"
    st = script.stat()
    before = tree_state(work / "results")
    assert before, "the built copy has results"
    try:
        # make a job pending, so that a run that got past the configuration check would run it
        touch_later(script, work / "results/figures/fig5.pdf")
        r = snakemake(work, "-j2", "--configfile", "bad.yaml")
    finally:
        os.utime(script, ns=(st.st_atime_ns, st.st_mtime_ns))
        bad.unlink()
    assert r.returncode != 0, r.output[-3000:]
    for needle in needles:
        assert needle in r.output, f"{needle!r} not in output: {r.output[-3000:]}"
    assert rule_lines(r.output) == set(), "a job was started"
    assert "Finished job" not in r.output and "jobid:" not in r.output
    assert tree_state(work / "results") == before, "results/ changed"


def test_crosscheck_target_runs_lammps_at_every_paper_set(built):
    """`snakemake -j2 crosscheck` is optional (not in `all`): the DEM base run of every paper set (the
    Fig. 5 set's is already there: `all` draws it in Fig. 5), its repeats, the record and the figure."""
    from grainbreak.config.validate import load_config
    from grainbreak.model.parameters import figure_sets

    work, r = built
    assert not (work / "results/crosscheck").exists()  # the default build leaves it out
    sets = figure_sets(load_config(work / "config/config.yaml"))
    x = snakemake(work, "-j2", "crosscheck")
    assert x.returncode == 0, x.output[-5000:]
    stats = job_stats(x.output)
    assert stats == {"dem_run": len(sets) - 1, "crosscheck_repeats": len(sets), "crosscheck_lammps": 1,
                     "crosscheck_figure": 1, "crosscheck": 1}, stats
    rec = json.loads((work / "results/crosscheck/lammps.json").read_text())
    assert list(rec["sets"]) == sets and [row["set"] for row in rec["table"]] == sets
    for name, s in rec["sets"].items():
        c = s["comparison"]
        assert c["breakage_both"] and s["rate_sensitivity"] and s["scaling"], name
        assert set(s["cell_stress"]["points"]) >= {"before_breakage", "after_breakage"}, name
        assert abs(s["rate_sensitivity"]["F_after_rel"]) < 1e-4, name  # quasi-static
    fig5 = rec["sets"][sets[0]]["comparison"]
    assert abs(fig5["Delta_b_rel"]) < 1e-3 and abs(fig5["F_after_rel"]) < 2e-3
    # the β = 0.6 set: its base contacts slide before breakage (the solver's record says which)
    assert any(s["solver"]["sliding_before_breakage"] for s in rec["sets"].values())
    timing = json.loads((work / "results/crosscheck/lammps_timing.json").read_text())
    assert set(timing["sets"]) == set(sets) and all(t["wall_time_s"]["lammps"] > 0 for t in timing["sets"].values())
    assert "wall_time" not in (work / "results/crosscheck/lammps.json").read_text()
    assert (work / "results/crosscheck/lammps.png").read_bytes().startswith(b"\x89PNG")
    assert "Nothing to be done" in snakemake(work, "-j2", "-n", "crosscheck").output
    assert "Nothing to be done" in snakemake(work, "-j2", "-n").output  # `all` is not affected


def test_snakemake_report_builds_and_lists_every_figure(built, tmp_path):
    """`snakemake --report results/snakemake_report.zip`: every figure, the errata pages and every
    study figure, each with its caption in words and the build's numbers."""
    import zipfile

    from grainbreak.config.validate import load_config

    work, _ = built
    out = work / "results/snakemake_report.zip"
    r = snakemake(work, "--report", str(out))
    try:
        assert r.returncode == 0 and "Report created" in r.output, r.output[-3000:]
        names = zipfile.ZipFile(out).namelist()
        html = zipfile.ZipFile(out).read("snakemake_report/report.html").decode()
    finally:
        out.unlink(missing_ok=True)
    files = [n.rsplit("/", 1)[-1] for n in names]
    for f in ("fig5.png", "fig6.png", "fig7.png", "errata.html", "errata.md", "work_precision.png"):
        assert f in files, (f, names)
    studies = sorted(load_config(work / "config/config.yaml")["studies"])
    assert files.count("figure.png") == len(studies)
    fig5 = json.loads((work / "results/data/fig5.json").read_text())
    db = fig5["sets"]["derived"]["result"]["Delta_b"] * 1e6
    for needle in (f"{db:.4g} \\u00b5m", "Parameter study", "governs", "LAMMPS", "Figures", "Errata",
                   "Parameter studies"):
        assert needle in html, needle
    for s in studies:
        assert f"Parameter study {s}:" in html, s
    assert "{%" not in html  # every caption rendered
    assert "Nothing to be done" in snakemake(work, "-j2", "-n").output  # the report changes no output


def test_missing_lammps_fails_the_build_with_one_line(built, tmp_path):
    """If LAMMPS cannot be imported, the DEM run of Fig. 5 fails with the one line of
    grainbreak.core.errors.Unavailable (exit 4) -- no figure without its DEM curve, no traceback."""
    work, _ = built
    fake = tmp_path / "fake"
    (fake / "lammps").mkdir(parents=True)
    (fake / "lammps" / "__init__.py").write_text("raise ImportError('no LAMMPS here (a test)')\n")
    fig5 = work / "results/figures/fig5.png"
    before = fig5.read_bytes()
    r = snakemake(work, "-j1", "--forcerun", "dem_run", "results/figures/fig5.png",
                  env={"PYTHONPATH": os.pathsep.join([str(work / "src"), str(fake)])})
    assert r.returncode != 0, r.output[-3000:]
    lines = [ln for ln in r.output.splitlines() if ln.startswith("grainbreak: not available: LAMMPS cannot be loaded")]
    assert len(lines) == 1 and "pip install -r environment.lock" in lines[0], r.output[-3000:]
    assert "Traceback" not in r.output and "exit status 4" in r.output
    assert fig5.read_bytes() == before  # Fig. 5 not redrawn without its DEM curve
    fix = snakemake(work, "-j2")  # LAMMPS back: the build recovers
    assert fix.returncode == 0, fix.output[-3000:]
