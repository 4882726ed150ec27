"""Snakemake's job rate limiter, off for a local run (the workflow's `onstart` hook, common.smk).

Snakemake's command line always sets a job rate limit (`--max-jobs-per-timespan`, default 100/1s; its
Python API has none by default).  With a limit, every pass of the scheduler that leaves a ready job
waiting for a core starts a one-second `threading.Timer` that runs the job selection again, and the
last timer keeps the `snakemake` process alive for up to a second after its last job has finished
(Python waits for non-daemon threads at exit).  Measured on this machine with Snakemake 9.27.1:
`snakemake -j2 -R manifest` (one 0.1 s job) took 2.4-2.8 s with the limiter and 1.4-1.5 s without;
in alternating cold builds on a busy machine, 20.6 and 21.0 s without it against 23.6 and 24.9 s
with it (README, "Build speed").

A local run starts at most `--cores` jobs at a time, so a limit of 100 jobs a second never binds there.
`rate_limit_off` removes the limiter when the executor is local and the limit is Snakemake's default;
a cluster executor keeps it (there it paces the submissions), and so does a limit other than the
default given on the command line or in a profile.  Nothing else of the run changes: which jobs run,
in which order they may start, and what they write.

Limits: it sets an attribute of Snakemake's JobScheduler (`job_rate_limiter`, read by its scheduling
loop); tests/test_ratelimit.py checks that the pinned Snakemake still has it, so an upgrade that
renames it fails a test instead of silently bringing the delay back.
"""

from __future__ import annotations

__all__ = ["DEFAULT_LIMIT", "rate_limit_off"]

#: Snakemake's command-line default, --max-jobs-per-timespan 100/1s: (jobs, seconds)
DEFAULT_LIMIT = (100, 1.0)


def rate_limit_off(workflow) -> bool:
    """Remove the job rate limiter of a local run whose limit is the default; True if removed."""
    if not getattr(workflow, "local_exec", False):
        return False
    scheduler = getattr(workflow, "scheduler", None)
    settings = getattr(workflow, "scheduling_settings", None)
    limit = getattr(settings, "max_jobs_per_timespan", None)
    if scheduler is None or limit is None or getattr(scheduler, "job_rate_limiter", None) is None:
        return False
    if (limit.max_jobs, float(limit.timespan)) != DEFAULT_LIMIT:
        return False
    scheduler.job_rate_limiter = None
    return True
