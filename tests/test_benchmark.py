"""The benchmark's accuracy claims (timings are reported by the pipeline, never asserted here)."""

import pytest
from repo_copy import bench_pipeline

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
    import subprocess
    import sys

    bench = bench_pipeline()
    one = bench.one_rule_workflow(tmp_path)
    assert (one / "one.txt").exists()
    r = subprocess.run([sys.executable, "-m", "snakemake", "-j1", "-n"], cwd=one, capture_output=True, text=True)
    assert r.returncode == 0 and "Nothing to be done" in r.stdout + r.stderr, r.stdout + r.stderr


def test_the_pipeline_benchmark_accounts_for_every_core_second_of_the_machine():
    """bench_pipeline.py says where the machine's core-seconds went during a cold build (/proc/stat):
    a child burning CPU is counted as busy, and busy + idle + I/O wait + steal add up to the wall time
    times the machine's cores."""
    import os
    import subprocess
    import sys
    import time

    bench = bench_pipeline()
    if bench.cpu_accounts() is None:
        pytest.skip("no /proc/stat")
    with open("/proc/stat") as fh:
        cores = sum(1 for line in fh if line[:3] == "cpu" and line[3].isdigit())
    t0, before, c0 = time.time(), bench.cpu_accounts(), os.times()
    subprocess.run([sys.executable, "-c", "import time\nt = time.process_time()\n"
                    "while time.process_time() - t < 0.6: pass"], check=True)
    after, wall, c1 = bench.cpu_accounts(), time.time() - t0, os.times()
    own = c1.children_user - c0.children_user + c1.children_system - c0.children_system
    h = bench.host_during(before, after, own)
    # os.times() counts a child's CPU in clock ticks (its sum came out as 0.5999999999999979 once in CI
    # for a child that burned 0.6 s): one tick is the resolution of `own`
    tick = 1 / os.sysconf("SC_CLK_TCK")
    assert own >= 0.6 - tick and h["busy_core_s"] >= own - 0.05
    assert all(v >= 0 for v in h.values())
    total = h["busy_core_s"] + h["idle_core_s"] + h["iowait_core_s"] + h["steal_core_s"]
    assert abs(total - wall * cores) <= 0.1 * wall * cores + 0.05 * cores, (total, wall, cores)
    assert bench.host_during(None, after, own) is None


def test_the_no_op_phases_are_timed_in_snakemakes_own_run(tmp_path, monkeypatch):
    """snakemake_phases.py (bench_pipeline.py's no-op by phase) runs Snakemake's command itself: a built
    workflow whose Snakefile includes a rule file does nothing, each phase is timed, the included file's
    time is inside the Snakefile's and the phases fit inside the command's wall time; a workflow that
    does not parse keeps Snakemake's failing exit code, and bench_pipeline says which command failed."""
    import subprocess
    import sys

    from grainbreak.core.slurm import no_cluster_env

    for k, v in no_cluster_env(str(tmp_path / "slurm")).items():  # as bench_pipeline.py's main does
        monkeypatch.setenv(k, v)
    bench = bench_pipeline()
    wf = tmp_path / "wf"
    (wf / "rules").mkdir(parents=True)
    (wf / "Snakefile").write_text('include: "rules/one.smk"\n\nrule all:\n    input:\n        "one.txt",\n')
    (wf / "rules" / "one.smk").write_text(bench.ONE_RULE)
    subprocess.run([sys.executable, "-m", "snakemake", "-j1", "-q"], cwd=wf, check=True, capture_output=True)
    built = (wf / "one.txt").stat().st_mtime_ns
    ph = bench.noop_phases(wf, tmp_path)
    assert all(ph[k] is not None and ph[k] >= 0 for k in bench.PHASE_KEYS), ph
    assert set(ph["rule_files"]) == {"Snakefile", "rules/one.smk"}, ph["rule_files"]
    assert ph["rule_files"]["rules/one.smk"] <= ph["rule_files"]["Snakefile"] == ph["rule_files_s"]
    inside = sum(ph[k] for k in bench.PHASE_KEYS if k != "start_and_exit_s")
    assert inside <= ph["total_s"] + 1e-3 and ph["total_s"] <= ph["outside_s"], ph
    assert (wf / "one.txt").stat().st_mtime_ns == built  # a no-op: nothing was run again
    med = bench.phase_medians([ph, ph])
    assert med["rule_files"]["rules/one.smk"] == round(ph["rule_files"]["rules/one.smk"], 3)

    (wf / "rules" / "one.smk").write_text("rule broken\n")
    r = subprocess.run([sys.executable, str(bench.PHASES), "-j1"], cwd=wf, capture_output=True, text=True)
    assert r.returncode == 1, r.stdout + r.stderr
    with pytest.raises(SystemExit, match="snakemake_phases.py in .* failed"):
        bench.noop_phases(wf, tmp_path)
