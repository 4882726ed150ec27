"""Greedy job selection instead of Snakemake's integer program (grainbreak.core.selection, the
workflow's onstart).

The function against stand-ins (what it changes and what it leaves), against the pinned Snakemake
(the attributes it reads and sets exist, and the scheduler's selection reads the one it sets), in real
runs of a small workflow with more ready jobs than cores (the selector is changed, the integer program
is not solved; `--scheduler ilp` keeps it), and the workflow registering it."""

from __future__ import annotations

import inspect
import subprocess
import sys
from types import SimpleNamespace

import pytest
from repo_copy import REPO, env_for

from grainbreak.core.selection import ILP_MODULE, greedy_selection, scheduler_on_command_line


class Ilp:
    pass


Ilp.__module__ = ILP_MODULE


class Greedy:
    pass


def scheduler(plugin):
    greedy = object()
    return SimpleNamespace(_scheduler=plugin, _job_selector=object(), job_selector_greedy=greedy)


def test_the_integer_program_is_replaced_by_the_greedy_selector():
    wf = SimpleNamespace(scheduler=scheduler(Ilp()))
    assert greedy_selection(wf, argv=["snakemake", "-j2"]) is True
    assert wf.scheduler._job_selector is wf.scheduler.job_selector_greedy


@pytest.mark.parametrize("argv", [["snakemake", "-j2", "--scheduler", "ilp"], ["snakemake", "--scheduler=ilp"]])
def test_a_scheduler_named_on_the_command_line_is_kept(argv):
    wf = SimpleNamespace(scheduler=scheduler(Ilp()))
    before = wf.scheduler._job_selector
    assert scheduler_on_command_line(argv)
    assert greedy_selection(wf, argv=argv) is False and wf.scheduler._job_selector is before


def test_a_greedy_or_other_scheduler_and_no_scheduler_are_left_alone():
    wf = SimpleNamespace(scheduler=scheduler(Greedy()))
    before = wf.scheduler._job_selector
    assert greedy_selection(wf, argv=[]) is False and wf.scheduler._job_selector is before
    assert greedy_selection(SimpleNamespace(scheduler=None), argv=[]) is False
    assert not scheduler_on_command_line(["snakemake", "--scheduler-ilp-solver", "COIN_CMD"])


def test_the_pinned_snakemake_selects_through_the_attribute_it_sets():
    from snakemake.scheduling import milp
    from snakemake.scheduling.job_scheduler import JobScheduler

    assert milp.__name__ == ILP_MODULE and hasattr(milp, "Scheduler")
    init = inspect.getsource(JobScheduler.__init__)
    assert "self.job_selector_greedy = " in init and "self._job_selector = scheduler.select_jobs" in init
    assert "self._scheduler = scheduler" in init
    assert "run_selector(self._job_selector)" in inspect.getsource(JobScheduler.job_selector)


WORKFLOW = """\
import sys
sys.path.insert(0, {src!r})
from grainbreak.core.selection import greedy_selection

onstart:
    print("greedy selection:", greedy_selection(workflow), flush=True)
    import pulp
    solve = pulp.LpProblem.solve
    def counted(self, *a, **k):
        print("integer program solved", flush=True)
        return solve(self, *a, **k)
    pulp.LpProblem.solve = counted

rule all:
    input: expand("{{i}}.txt", i=range(4))

rule one:
    output: "{{i}}.txt"
    shell: "sleep 0.2; touch {{output}}"
"""


@pytest.mark.parametrize("args, greedy", [((), True), (("--scheduler", "ilp"), False)])
def test_in_a_real_run(tmp_path, args, greedy):
    pytest.importorskip("pulp")
    (tmp_path / "Snakefile").write_text(WORKFLOW.format(src=str(REPO / "src")))
    r = subprocess.run([sys.executable, "-m", "snakemake", "-j1", *args], cwd=tmp_path, capture_output=True,
                       text=True, timeout=120, env=env_for(tmp_path))
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert f"greedy selection: {greedy}" in out
    # four jobs ready, one core: the selection runs; the integer program only without the change
    assert ("integer program solved" in out) is (not greedy), out
    assert all((tmp_path / f"{i}.txt").exists() for i in range(4))


def test_the_workflow_registers_it():
    text = (REPO / "workflow/rules/common.smk").read_text()
    assert "from grainbreak.core.selection import greedy_selection" in text
    assert "    rate_limit_off(workflow)\n    greedy_selection(workflow)" in text


def test_what_the_report_and_the_notebook_wait_for_comes_before_every_other_job(tmp_path):
    """The priorities of the workflow's rules, against its DAG (a dry run of a cold build): every job
    the errata report or the notebook waits for, however indirectly, has a higher priority than every
    job neither waits for and that does not wait for them (the fit, the studies, the captions), so that
    the cold build's critical path (derivation -> equation check -> report -> notebook) never waits for
    a core while those run; and a chunked study's chunks start before its merge's fellow merges."""
    from repo_copy import bench_pipeline, copy_repo, snakemake

    work = copy_repo(tmp_path / "repo")
    r = snakemake(work, "--forceall", "-n")
    assert r.returncode == 0, r.output[-3000:]
    # the dry run's jobs and their dependencies as the pipeline benchmark reads them for its critical path
    bench = bench_pipeline()
    jobs = {bench.job_name(j["rule"], j["wildcards"]): j for j in bench.dry_run_jobs(r.stdout) if j["rule"] != "all"}
    needs = bench.dependencies(jobs.values())

    def upstream(names):
        seen, todo = set(), list(names)
        while todo:
            for m in needs[todo.pop()]:
                if m not in seen:
                    seen.add(m)
                    todo.append(m)
        return seen

    ends = {n for n, j in jobs.items() if j["rule"] in ("errata_report", "notebook")}
    waited_for = upstream(ends) | ends
    after = {n for n in jobs if ends & upstream([n])} - waited_for
    others = set(jobs) - waited_for - after
    rules = lambda ns: {jobs[n]["rule"] for n in ns}  # noqa: E731
    assert {"derive", "check_equations", "stress_test", "dem_run", "fig5", "model_entries"} <= rules(waited_for)
    assert {"study_chunk", "study_merge", "fit"} <= rules(others) and "site" in rules(after)
    low = max(jobs[n]["priority"] for n in others)
    assert min(jobs[n]["priority"] for n in waited_for) > low, sorted(
        (jobs[n]["priority"], n) for n in waited_for | others)
    chunk = {j["priority"] for j in jobs.values() if j["rule"] == "study_chunk"}
    merge = {j["priority"] for j in jobs.values() if j["rule"] == "study_merge"}
    assert chunk and merge and min(chunk) > max(merge)
