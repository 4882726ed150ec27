"""Snakemake's job rate limiter, off for a local run (grainbreak.core.ratelimit, the workflow's onstart).

The function against stand-ins (what it removes and what it leaves), against the pinned Snakemake in
real runs of a one-rule workflow (the attribute it sets exists and is the one the scheduling loop
reads; a limit given on the command line stays), and the workflow registering it."""

from __future__ import annotations

import inspect
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest
from repo_copy import REPO, env_for

from grainbreak.core.ratelimit import DEFAULT_LIMIT, rate_limit_off


def workflow(local=True, limit=(100, 1), has_scheduler=True):
    sched = SimpleNamespace(job_rate_limiter=object()) if has_scheduler else None
    lim = None if limit is None else SimpleNamespace(max_jobs=limit[0], timespan=limit[1])
    return SimpleNamespace(local_exec=local, scheduler=sched, scheduling_settings=SimpleNamespace(max_jobs_per_timespan=lim))


def test_removed_for_a_local_run_with_the_default_limit():
    wf = workflow()
    assert rate_limit_off(wf) is True
    assert wf.scheduler.job_rate_limiter is None


@pytest.mark.parametrize("kw", [{"local": False}, {"limit": (50, 1)}, {"limit": (100, 60)}, {"limit": None},
                                {"has_scheduler": False}])
def test_kept_for_a_cluster_or_a_limit_of_ones_own(kw):
    wf = workflow(**kw)
    before = wf.scheduler.job_rate_limiter if wf.scheduler else None
    assert rate_limit_off(wf) is False
    if wf.scheduler:
        assert wf.scheduler.job_rate_limiter is before


def test_default_is_snakemakes_command_line_default():
    from snakemake.cli import get_argument_parser

    action = next(a for a in get_argument_parser()._actions if "--max-jobs-per-timespan" in a.option_strings)
    default = action.type(action.default) if isinstance(action.default, str) else action.default
    assert (default.max_jobs, float(default.timespan)) == DEFAULT_LIMIT


def test_the_scheduling_loop_reads_the_attribute_it_sets():
    from snakemake.scheduling.job_scheduler import JobScheduler

    assert "self.job_rate_limiter = (" in inspect.getsource(JobScheduler.__init__)
    assert "if self.job_rate_limiter is not None:" in inspect.getsource(JobScheduler.schedule)


ONE_RULE = """\
import sys
sys.path.insert(0, {src!r})
from grainbreak.core.ratelimit import rate_limit_off

onstart:
    print("rate limiter removed:", rate_limit_off(workflow), flush=True)

rule a:
    output: "a.txt"
    shell: "touch {{output}}"
"""


@pytest.mark.parametrize("args, removed", [((), True), (("--max-jobs-per-timespan", "10/1s"), False)])
def test_in_a_real_run(tmp_path, args, removed):
    (tmp_path / "Snakefile").write_text(ONE_RULE.format(src=str(REPO / "src")))
    # env_for: where SLURM's client is installed without a cluster, a refusing SLURM_CONF (else the
    # SLURM plugin, when installed, waits ~9 s for scontrol at each start)
    r = subprocess.run([sys.executable, "-m", "snakemake", "-j1", *args], cwd=tmp_path, capture_output=True,
                       text=True, timeout=120, env=env_for(tmp_path))
    assert r.returncode == 0, r.stdout + r.stderr
    assert f"rate limiter removed: {removed}" in r.stdout + r.stderr
    assert (tmp_path / "a.txt").exists()


def test_the_workflow_registers_it():
    text = (REPO / "workflow/rules/common.smk").read_text()
    assert "from grainbreak.core.ratelimit import rate_limit_off" in text
    assert "onstart:\n    rate_limit_off(workflow)" in text
