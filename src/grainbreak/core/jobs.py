"""What every job script of the workflow does first: send its warnings to the rule's log, read the
part of the configuration the rule passed it, and -- when GRAINBREAK_TRACE names a directory (the
staleness tests, workflow/scripts/bench_pipeline.py) -- record what it read, which grainbreak modules
it ran and the CPU time it used (user + system, its own and its children's, from os.times).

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
import sys

__all__ = ["TRACE_ENV", "COLLECTIONS", "start", "finish", "Recording"]

TRACE_ENV = "GRAINBREAK_TRACE"
#: sections whose members are recorded one by one (the others as a whole)
COLLECTIONS = ("parameter_sets", "figures", "benchmarks", "studies")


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


def start(snakemake) -> dict:
    """Redirect stderr to the rule's log and return the job's configuration (a dict)."""
    sys.stderr = open(snakemake.log[0], "w")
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
            t = os.times()
            with open(os.path.join(trace, f"{job}.json"), "w") as fh:
                json.dump({"job": job, "rule": snakemake.rule, "wildcards": wc, "modules": mods,
                           "config_reads": sorted(reads),
                           "cpu_s": round(t.user + t.system + t.children_user + t.children_system, 3)},
                          fh, indent=1, sort_keys=True)

        atexit.register(dump)
    return cfg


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
