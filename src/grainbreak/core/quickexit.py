"""Snakemake's process, after a run with nothing to do, ends without tearing the interpreter down.

A `snakemake` command with nothing to do (the no-op, or a dry run of it) reads the workflow, builds the
DAG, logs "Nothing to be done" and writes nothing but its log.  Python then tears the interpreter down:
it frees the objects of every module Snakemake has loaded (its plugin registries, sqlalchemy and
pydantic, docutils and jinja2, numpy for yte, ...) -- work that has no result.  Measured on this
machine with Snakemake 9.27.1, on a slow afternoon (README, "Build speed"): about a sixth of the
no-op.  `quick_exit_after_noop()` (workflow/rules/common.smk, at parse time) ends such a process as
grainbreak's jobs end (grainbreak.core.jobs.finish): every exit handler runs (Snakemake's log closed,
logging shut down, its temporary files removed), the standard streams are flushed, and the process
exits with Snakemake's status, 0, without the teardown.

Only when all of these hold; otherwise the exit is Python's own, unchanged:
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

Limits: it relies on three names of the pinned Snakemake -- `snakemake.cli.main`, the logger of
`snakemake.logging` and `snakemake.common.NOTHING_TO_BE_DONE_MSG`.  If one is missing nothing is
installed (the exit is Python's), and tests/test_quickexit.py fails, so an upgrade that renames one is
noticed instead of silently bringing the teardown back.
"""

from __future__ import annotations

import atexit
import contextlib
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


def _quick(status, cli_main, caller) -> bool:
    return (status == 0 and type(status) is int and caller is cli_main.__code__
            and _state["nothing_to_do"] and os.environ.get(ENV, "1") != "0" and command_line_program()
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
        if _quick(status, cli_main, sys._getframe(1).f_code):
            atexit._run_exitfuncs()  # every exit handler, once (then none is left)
            for stream in (sys.stdout, sys.stderr, sys.__stdout__, sys.__stderr__):
                with contextlib.suppress(Exception):
                    stream.flush()
            os._exit(0)
        python_exit(status)

    exit.__doc__ = python_exit.__doc__
    logger.addFilter(_NothingToDo(NOTHING_TO_BE_DONE_MSG))
    sys.exit = exit
    _state["installed"] = True
    return True
