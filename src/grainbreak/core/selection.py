"""Snakemake's job selection: the greedy one, not the integer program (the workflow's `onstart` hook,
workflow/rules/common.smk).

Whenever more jobs are ready than there are free cores, Snakemake's default scheduler (`ilp`,
snakemake.scheduling.milp) chooses the jobs to start by solving an integer program with PuLP's CBC,
with two solver threads and a 10 s time limit, and falls back to its greedy selection when the solver
has not finished.  With both cores busy, CBC sometimes does not finish: measured on this 2-core machine
with PuLP 3.3.2, a 6-variable selection problem solved 71 times beside two busy processes took about
0.01 s 67 times and the full 10.0 s 4 times (with one solver thread: 400 times, none over 0.01 s).  In
builds of this workflow it showed where a third process competed with the two jobs for the cores (2 of
19 cold builds of a variant that started one more process at the build's start had no job running for
10 s); in 16 builds of the workflow as it is (10 on a quiet machine, 6 beside one busy process) it did
not, and the greedy selection took as long as the integer program (README, "Build speed").  What the
integer program adds over the greedy selection is the early deletion of `temp()` files, of which this
workflow has none; the greedy selection keeps the rules' priorities and resources.

`greedy_selection(workflow)` makes the greedy selector -- the one Snakemake falls back to -- the
scheduler's selector, for every run (local and cluster), unless the command line names a scheduler
(`--scheduler ilp` keeps the integer program).  Nothing else changes: which jobs run, what they write.

Limits: it sets an attribute of Snakemake's JobScheduler (`_job_selector`, read by its `job_selector`,
from its own `job_selector_greedy`); tests/test_selection.py checks that the pinned Snakemake still
has both, so that an upgrade that renames them fails a test instead of silently bringing the stalls back.
"""

from __future__ import annotations

import sys

__all__ = ["ILP_MODULE", "greedy_selection", "scheduler_on_command_line"]

#: the module of Snakemake's integer-program scheduler (its plugin "ilp")
ILP_MODULE = "snakemake.scheduling.milp"


def scheduler_on_command_line(argv=None) -> bool:
    """True if the command line chooses a scheduler itself (`--scheduler NAME` or `--scheduler=NAME`)."""
    return any(a == "--scheduler" or a.startswith("--scheduler=") for a in (sys.argv if argv is None else argv))


def greedy_selection(workflow, argv=None) -> bool:
    """Select jobs greedily instead of by the integer program; True if the selector was changed."""
    scheduler = getattr(workflow, "scheduler", None)
    if scheduler is None or scheduler_on_command_line(argv):
        return False
    plugin = getattr(scheduler, "_scheduler", None)
    greedy = getattr(scheduler, "job_selector_greedy", None)
    if greedy is None or type(plugin).__module__ != ILP_MODULE or not hasattr(scheduler, "_job_selector"):
        return False
    scheduler._job_selector = greedy
    return True
