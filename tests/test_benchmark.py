"""The benchmark's accuracy claims (timings are reported by the pipeline, never asserted here)."""

import pytest

from grainbreak import artefacts, benchmark, params, precision


@pytest.fixture(scope="module")
def wp(derivation_json, tmp_path_factory):
    cfg = params.load_config(artefacts.REPO + "/config/config.yaml")
    p = params.resolve(cfg, "fig5")
    mp = precision.mp_module(derivation_json, str(tmp_path_factory.mktemp("mp") / "closed_form_mp.py"))
    return benchmark.work_precision(p, params.resolve_choices(cfg), mp, artefacts.derived_module(), repeats=1)


def test_exact_solvers_reach_the_reference(wp):
    ref, rows = wp
    ev = next(r for r in rows if r["solver"] == "event-driven path")
    for k in ("err_Delta_b", "err_F_b", "err_F_after", "err_curve"):
        assert ev[k] < 1e-12, k
    for r in rows:
        if r["solver"] == "fixed-step Newton":  # breakage located exactly; linear in between
            assert r["err_Delta_b"] < 1e-12 and r["err_curve"] < 1e-12


def test_fixed_step_error_respects_the_first_order_bound():
    cfg = params.load_config(artefacts.REPO + "/config/config.yaml")
    out = benchmark.fixed_step_order(params.resolve(cfg, "fig7_beta0.6"), params.resolve_choices(cfg),
                                     "fig7_beta0.6", steps=(10, 40, 160))
    for r in out["rows"]:
        assert r["err_curve"] <= r["bound_first_order"] * (1 + 1e-9)
    assert any(k.startswith("slip") or k.startswith("rolling") for k in out["events"])
