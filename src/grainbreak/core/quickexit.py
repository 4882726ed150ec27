"""Snakemake's process, after a run with nothing to do, ends without tearing the interpreter down;
after a run that ran jobs, without the garbage collector's walks over what is alive at its exit.

A `snakemake` command with nothing to do (the no-op, or a dry run of it) reads the workflow, builds the
DAG, logs "Nothing to be done" and writes nothing but its log.  Python then tears the interpreter down:
it frees the objects of every module Snakemake has loaded (its plugin registries, docutils and
jinja2, numpy for yte, and from Snakemake 9.17 on sqlalchemy and pydantic, ...) -- work that has no result.  Measured on this
machine with Snakemake 9.27.1, on a slow afternoon (README, "Build speed"): about a sixth of the
no-op.  `quick_exit_after_noop()` (workflow/rules/common.smk, at parse time) ends such a process as
grainbreak's jobs end (grainbreak.core.jobs.finish): every exit handler runs (Snakemake's log closed,
logging shut down, its temporary files removed), the standard streams are flushed, and the process
exits with Snakemake's status, 0, without the teardown.

Only when all of these hold; otherwise the exit is Python's own (but see the next paragraph):
  * the program is Snakemake's command line: its `__main__` is Snakemake's entry point (the
    `snakemake` script or `python -m snakemake`), or a script that says it is one
    (`SNAKEMAKE_COMMAND_LINE = True`: workflow/scripts/snakemake_phases.py), so that the exit of
    `snakemake.cli.main` is the program's exit (nobody above it catches it);
  * `snakemake.cli.main` itself asks for sys.exit(0): sys.exit is wrapped, and the wrapper passes every
    other call on unchanged;
  * Snakemake logged its "Nothing to be done" in this process (a filter on its logger, which lets
    every record through): no job ran;
  * no thread but the main one is alive (Python would wait for it);
  * the environment does not set GRAINBREAK_QUICK_EXIT=0 (to compare, or to rule it out).

A run that did run jobs and succeeded (the conditions above but the third and the fourth) ends with
Python's teardown, as before, with one thing left out: as Snakemake asks for its exit, `gc.freeze()`
moves every object alive at that moment out of the collector's reach (the threads still alive, such as
the two Snakemake leaves after a run with jobs, are waited for as before; what they make afterwards the
collector still frees).  Python's teardown clears the modules one by one and runs a full
collection at several of its steps, and each walked the whole of Snakemake's heap (about 144 000
objects and 1500 modules after a run of three of this workflow's jobs): that walking was about 0.45 s
of a 0.5 s teardown (measured with an exit handler of Snakemake's process, with and without the
freeze, on a host where the reference workload of workflow/scripts/bench_pipeline.py took 1.9 s;
README, "Build speed").  Everything else of the
teardown is done as before: each object freed as its last reference goes, with its `__del__`, and every
exit handler.  What is not done is what only the collector does: freeing the objects of Snakemake's
heap that only reference cycles keep alive, which the process's end returns to the system, with their
finalizers (`__del__`, weakref callbacks) not run.  A file that such a finalizer alone would flush or
remove would stay as it was; the tests compare what a run leaves in its folder and in the temporary
directory with and without the freeze (tests/test_quickexit.py).

Limits: it relies on three names of the pinned Snakemake -- `snakemake.cli.main`, the logger of
`snakemake.logging` and `snakemake.common.NOTHING_TO_BE_DONE_MSG`.  If one is missing nothing is
installed (the exit is Python's), and tests/test_quickexit.py fails, so an upgrade that renames one is
noticed instead of silently bringing the teardown back.
"""

from __future__ import annotations

import atexit
import contextlib
import gc
import logging
import os
import sys
import threading

__all__ = ["ENV", "quick_exit_after_noop", "command_line_program"]

#: set to 0 to keep Python's own exit (the teardown included)
ENV = "GRAINBREAK_QUICK_EXIT"

_state = {"installed": False, "nothing_to_do": False}


def command_line_program() -> bool:
    """Whether this program is Snakemake's command line (module docstring)."""
    main = sys.modules.get("__main__")
    if main is None:
        return False
    spec = getattr(main, "__spec__", None)
    if spec is not None and spec.name == "snakemake.__main__":
        return True
    if getattr(main, "SNAKEMAKE_COMMAND_LINE", False) is True:
        return True
    return os.path.basename(getattr(main, "__file__", None) or "") == "snakemake"


class _NothingToDo(logging.Filter):
    """Notes Snakemake's "Nothing to be done"; lets every record through."""

    def __init__(self, message):
        super().__init__()
        self.message = message

    def filter(self, record):
        if isinstance(record.msg, str) and record.msg == self.message:
            _state["nothing_to_do"] = True
        return True


def _success(status, cli_main, caller) -> bool:
    """Snakemake's command line ends with its success: the conditions of the module docstring but the
    third and the fourth (whether a job ran, whether a thread is alive)."""
    return (status == 0 and type(status) is int and caller is cli_main.__code__
            and os.environ.get(ENV, "1") != "0" and command_line_program())


def _quick(status, cli_main, caller) -> bool:
    return (_state["nothing_to_do"] and _success(status, cli_main, caller)
            and all(t is threading.main_thread() or t.daemon for t in threading.enumerate()))


def quick_exit_after_noop() -> bool:
    """Install the quick exit (module docstring) in this process, once; False where Snakemake lacks the
    names it relies on (nothing is installed then)."""
    if _state["installed"]:
        return True
    try:
        import snakemake.cli
        from snakemake.common import NOTHING_TO_BE_DONE_MSG
        from snakemake.logging import logger
    except ImportError:
        return False
    cli_main = getattr(snakemake.cli, "main", None)
    if not callable(cli_main) or not hasattr(cli_main, "__code__") or not isinstance(logger, logging.Logger):
        return False
    python_exit = sys.exit

    def exit(status=None):  # noqa: A001  (sys.exit, as called)
        caller = sys._getframe(1).f_code
        if _quick(status, cli_main, caller):
            atexit._run_exitfuncs()  # every exit handler, once (then none is left)
            for stream in (sys.stdout, sys.stderr, sys.__stdout__, sys.__stderr__):
                with contextlib.suppress(Exception):
                    stream.flush()
            os._exit(0)
        if _success(status, cli_main, caller):
            gc.freeze()  # a run with jobs: the teardown without the collector's walks (module docstring)
        python_exit(status)

    exit.__doc__ = python_exit.__doc__
    logger.addFilter(_NothingToDo(NOTHING_TO_BE_DONE_MSG))
    sys.exit = exit
    _state["installed"] = True
    return True
