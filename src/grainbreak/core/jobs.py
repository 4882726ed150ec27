"""What every job script of the workflow does first: send its warnings to the rule's log, read the
part of the configuration the rule passed it, and -- when GRAINBREAK_TRACE names a directory (the
staleness tests, workflow/scripts/bench_pipeline.py) -- record what it read, which grainbreak modules
it ran and the CPU time it used (user + system, its own and its children's, from os.times).

A job that stops on a grainbreak error (grainbreak.core.errors: LAMMPS that cannot be loaded, a
solver that does not converge, ...) fails with its one line, `grainbreak: <kind>: <message>`, on the
job's stderr (which Snakemake shows) and in its log, and the error's exit code -- no traceback.

The rule passes the configuration as one params entry, `config`: a canonical JSON string of exactly
the sections (and, for parameter_sets, figures, benchmarks and studies, exactly the members) its
script reads (workflow/rules/common.smk, `job_config`).  Snakemake compares params between runs, so
an edit of any of them re-runs the job, and an edit of anything else does not.
"""

from __future__ import annotations

import atexit
import contextlib
import json
import os
import resource
import socket
import sys
import time

from . import jobserver
from .errors import GrainbreakError, report_line
from .jsonio import leftover_temporaries

__all__ = ["TRACE_ENV", "COLLECTIONS", "SYMPY_CACHE", "NO_PROPERTY_LIST", "no_property_lists", "size_sympy_cache",
           "start", "finish", "usage", "in_job", "Recording", "one_line_errors", "remove_leftovers"]

TRACE_ENV = "GRAINBREAK_TRACE"
#: sympy's cache in a job: room for 100000 results per cached function instead of sympy's 1000.  The
#: derivation alone keeps 6331 results in 125 cached functions with room for them all, 4795 of them in
#: one (AssocOp.__new__, which builds every sum and product), so that with 1000 sympy computed again what
#: it had just forgotten: in 4 alternating in-process runs
#: (2026-12-24) `derive()` took 2.74-2.89 s of CPU with 1000 and 2.29-2.42 s with 100000, the
#: equation check 6.50-8.08 s and 6.37-7.18 s, the code generation 2.44-2.82 s and 2.24-2.98 s, the
#: same results (tests/test_fast_sympy.py), 12 MB more at the peak.  sympy reads SYMPY_CACHE_SIZE
#: once, as it is imported; a value already in the environment is kept.
SYMPY_CACHE = {"SYMPY_CACHE_SIZE": "100000"}
#: sections whose members are recorded one by one (the others as a whole)
COLLECTIONS = ("parameter_sets", "figures", "benchmarks", "studies", "solver")


class Recording(dict):
    """A dict that records which keys are read (top level; members of COLLECTIONS).  Iteration and
    items() read every key; copies (dict(d), {**d}) go through keys() and __getitem__, so they count."""

    def __init__(self, data, reads, prefix=""):
        super().__init__(data)
        self._reads, self._prefix = reads, prefix

    def _note(self, key):
        self._reads.add(f"{self._prefix}{key}")

    def __getitem__(self, key):
        self._note(key)
        value = super().__getitem__(key)
        if not self._prefix and key in COLLECTIONS and isinstance(value, dict):
            return Recording(value, self._reads, f"{key}.")
        return value

    def get(self, key, default=None):
        return self[key] if key in self else default

    def __iter__(self):
        for k in super().keys():
            self._note(k)
        return super().__iter__()

    def keys(self):
        return list(iter(self))

    def items(self):
        return [(k, self[k]) for k in list(super().keys())]

    def values(self):
        return [v for _, v in self.items()]


def one_line_errors(log):
    """sys.excepthook: a GrainbreakError ends the job with its one line (on the job's own stderr and
    in the log) and its exit code; anything else keeps its traceback (in the log)."""
    default = sys.excepthook

    def hook(kind, exc, tb):
        if isinstance(exc, GrainbreakError):
            line = report_line(exc)
            for stream in (log, sys.__stderr__):
                stream.write(line + "\n")
                stream.flush()
            sys.stdout.flush()
            os._exit(exc.exit_code)  # the error's exit code (the trace of a failed job is not written)
        default(kind, exc, tb)

    return hook


_IN_JOB = False  # set by start(): this process is a job of the workflow


def in_job() -> bool:
    """Whether this process is a job of the workflow (its script called start()): a batch process that
    builds artefacts and ends, where what only an interactive reader uses can be left out
    (grainbreak.outputs.mpl: the property lists of matplotlib's docstrings)."""
    return _IN_JOB


#: what matplotlib.artist.kwdoc returns in a job (no_property_lists)
NO_PROPERTY_LIST = "Properties: see matplotlib's documentation (not listed in a grainbreak job)."


def _no_property_list(artist):
    return NO_PROPERTY_LIST


def no_property_lists():
    """Have matplotlib leave the property lists out of its docstrings (grainbreak.outputs.mpl says why):
    matplotlib.artist.kwdoc returns NO_PROPERTY_LIST.  Called before matplotlib defines its artist
    classes -- by a job (grainbreak.outputs.mpl, when in_job()) and by the job server before it imports
    matplotlib for its forks (grainbreak.core.forkserver) -- it reaches all of them."""
    import matplotlib.artist

    matplotlib.artist.kwdoc = _no_property_list


def size_sympy_cache():
    """Give sympy the job's cache size (SYMPY_CACHE), unless it is imported already (then it is too late)
    or the environment sets one."""
    if "sympy" not in sys.modules:
        for key, value in SYMPY_CACHE.items():
            os.environ.setdefault(key, value)


def start(snakemake) -> dict:
    """Redirect stderr to the rule's log and return the job's configuration (a dict).  First, a job of
    a local run with a job server is handed over to it (grainbreak.core.jobserver): this process then
    waits for the server's fork of the job and ends with its exit status, and the fork runs the script
    from its first line, this function included, and goes on past this point."""
    global _IN_JOB
    size_sympy_cache()  # before the hand-over: the fork's environment is this one's
    jobserver.delegate(getattr(snakemake, "threads", 1))
    _IN_JOB = True
    sys.stderr = open(snakemake.log[0], "w")
    remove_leftovers(snakemake.output)
    sys.excepthook = one_line_errors(sys.stderr)
    params = snakemake.params
    cfg = json.loads(params.config) if "config" in params.keys() else {}
    trace = os.environ.get(TRACE_ENV)
    if trace:
        reads = set()
        cfg = Recording(cfg, reads)
        wc = dict(snakemake.wildcards.items())
        job = snakemake.rule + "".join(f"[{k}={v}]" for k, v in sorted(wc.items()))

        def dump():
            mods = sorted(m for m in sys.modules if m == "grainbreak" or m.startswith("grainbreak."))
            os.makedirs(trace, exist_ok=True)
            t, handed_over = os.times(), jobserver.caller()
            with open(os.path.join(trace, f"{job}.json"), "w") as fh:
                json.dump({"job": job, "rule": snakemake.rule, "wildcards": wc, "modules": mods,
                           "config_reads": sorted(reads), "forked": jobserver.forked(),
                           "before_preamble": handed_over["before_preamble"],
                           # wall clock (s since the epoch): the process's start and the record's writing;
                           # a forked job starts with the process that handed it over, and its CPU time is
                           # both processes' (the waiting one's until the hand-over)
                           "started": handed_over["started"] or jobserver.process_started(),
                           "ended": round(time.time(), 3),
                           "cpu_s": round(t.user + t.system + t.children_user + t.children_system
                                          + handed_over["cpu_s"], 3)},
                          fh, indent=1, sort_keys=True)

        atexit.register(dump)
    return cfg


def remove_leftovers(outputs) -> list[str]:
    """Remove the temporary files that an earlier run of this job, killed while it wrote, left next to
    its outputs (grainbreak.core.jsonio.leftover_temporaries); Snakemake removes the outputs themselves
    before it runs the job again, not those.  Only this job writes its outputs, so none of them is another
    writer's.  Returns what it removed."""
    removed = []
    for out in outputs:
        for tmp in leftover_temporaries(out):
            with contextlib.suppress(FileNotFoundError):
                os.remove(tmp)
                removed.append(tmp)
    return removed


def usage(t0, **extra) -> dict:
    """This job's wall time since t0 (time.perf_counter), CPU time and peak memory (getrusage of its one
    process: exact, unlike Snakemake's sampled benchmark files), the host, and `extra` -- a timing record."""
    ru = resource.getrusage(resource.RUSAGE_SELF)
    return {**extra, "wall_s": round(time.perf_counter() - t0, 3), "cpu_s": round(ru.ru_utime + ru.ru_stime, 3),
            "max_rss_mb": round(ru.ru_maxrss / 1024, 1), "host": socket.gethostname()}


def finish():
    """The last line of every job script: run the exit handlers (the trace record, logging, process
    pools), flush stdout and the log, and end the process without tearing the interpreter down --
    freeing every module's objects costs up to half a second of CPU in a job that has loaded sympy or
    matplotlib, and the job has nothing left to do.  Reached only when the script got there: an
    exception or sys.exit before it ends the process as usual (with its exit code)."""
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr, sys.__stdout__, sys.__stderr__):
        with contextlib.suppress(Exception):
            stream.flush()
    os._exit(0)
