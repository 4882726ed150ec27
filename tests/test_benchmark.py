"""The benchmark's accuracy claims (timings are reported by the pipeline, never asserted here)."""

import pytest

from grainbreak.generated.loader import load_module
from grainbreak.model import parameters as params
from grainbreak.verify import benchmark


@pytest.fixture(scope="module")
def wp(cfg, f64_py, mp_py):
    p = params.resolve(cfg, cfg["benchmarks"]["work_precision_set"])
    return benchmark.work_precision(p, params.resolve_choices(cfg), load_module(mp_py), load_module(f64_py),
                                    repeats=1)


def test_exact_solvers_reach_the_reference(wp):
    ref, rows = wp
    ev = next(r for r in rows if r["solver"] == "event-driven path")
    for k in ("err_Delta_b", "err_F_b", "err_F_after", "err_curve"):
        assert ev[k] < 1e-12, k
    for r in rows:
        if r["solver"] == "fixed-step Newton":  # breakage located exactly; linear in between
            assert r["err_Delta_b"] < 1e-12 and r["err_curve"] < 1e-12


def test_fixed_step_error_respects_the_first_order_bound(cfg, f64_py):
    name = cfg["benchmarks"]["fixed_step_order_set"]
    out = benchmark.fixed_step_order(params.resolve(cfg, name), params.resolve_choices(cfg), name,
                                     load_module(f64_py), steps=(10, 40, 160))
    for r in out["rows"]:
        assert r["err_curve"] <= r["bound_first_order"] * (1 + 1e-9)
    assert any(k.startswith("slip") or k.startswith("rolling") for k in out["events"])


def test_the_no_op_floor_of_the_pipeline_benchmark_is_a_built_one_rule_workflow(tmp_path):
    """bench_pipeline.py compares our no-op with that of a one-rule workflow (Snakemake's own start-up):
    that workflow is built, so its run does nothing, as ours does."""
    import importlib.util
    import subprocess
    import sys
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "workflow" / "scripts" / "bench_pipeline.py"
    spec = importlib.util.spec_from_file_location("bench_pipeline", path)
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    one = bench.one_rule_workflow(tmp_path)
    assert (one / "one.txt").exists()
    r = subprocess.run([sys.executable, "-m", "snakemake", "-j1", "-n"], cwd=one, capture_output=True, text=True)
    assert r.returncode == 0 and "Nothing to be done" in r.stdout + r.stderr, r.stdout + r.stderr
