"""Run Snakemake's command line in this process and write where its wall time went, by phase.

    GRAINBREAK_PHASES=phases.json python workflow/scripts/snakemake_phases.py -j2

For the no-op of workflow/scripts/bench_pipeline.py, run in a built workflow (ours, and a one-rule
workflow beside it): the command is Snakemake's own (`snakemake.cli.main` with these arguments), with
the clock read where each phase begins and ends, so that the part of the no-op above Snakemake's
start-up can be told apart:

  * `import_s`: importing `snakemake.cli` (everything Snakemake loads before it reads an argument);
  * `command_line_s`: from there to the first rule file: the arguments, the plugin registries (every
    installed executor, storage, report and logger plugin is imported), the API objects;
  * `rule_files_s`: reading the workflow -- Snakemake parsing the Snakefile and every file it includes
    and running them (our parse-time code, the config's validation and the rules' code inputs, runs
    here, in workflow/rules/common.smk); `rule_files` gives each file's time, the files it includes
    counted in it;
  * `dag_s`: building the DAG of jobs (Snakemake's `DAG.init`: the jobs, which need to run, their
    metadata);
  * `after_dag_s`: the rest up to the exit handlers (scheduling; "Nothing to be done" in a no-op).

The interpreter's start (before this file's first line) and its end after the exit handlers (Python's
teardown, or grainbreak.core.quickexit's exit after a no-op) are not in these: bench_pipeline.py times
the command from outside as well.  This program is Snakemake's command line as far as the quick exit is
concerned (SNAKEMAKE_COMMAND_LINE): Snakemake's exit is its exit, and the phases are written by an exit
handler, which runs either way.  Measuring only: it patches two of Snakemake's methods in this process
to read the clock (`Workflow.include`, `DAG.init`), with the Snakemake of environment.lock; with another
whose methods are gone it says so in one line and exits with 2.  The exit code is Snakemake's.
"""

import time

T0 = time.perf_counter()

import atexit  # noqa: E402
import json  # noqa: E402
import os  # noqa: E402
import sys  # noqa: E402

import snakemake.cli  # noqa: E402

T_IMPORT = time.perf_counter()

import snakemake.dag  # noqa: E402
import snakemake.workflow  # noqa: E402

OUT_ENV = "GRAINBREAK_PHASES"
#: grainbreak.core.quickexit: the exit of snakemake.cli.main is this program's exit
SNAKEMAKE_COMMAND_LINE = True
_marks = {"rule_files": {}, "include_start": None, "include_end": None, "dag_start": None, "dag_end": None}
_stack = []


def _name(snakefile):
    name = str(snakefile)
    return os.path.relpath(name) if os.path.isabs(name) else name


def _patch():
    workflow, dag = snakemake.workflow.Workflow, snakemake.dag.DAG
    if not callable(getattr(workflow, "include", None)) or not callable(getattr(dag, "init", None)):
        print(f"{__file__}: snakemake {snakemake.__version__} has no Workflow.include or DAG.init to time "
              "(written for the Snakemake of environment.lock)", file=sys.stderr)
        sys.exit(2)
    include, init = workflow.include, dag.init

    def timed_include(self, snakefile, *args, **kwargs):
        t = time.perf_counter()
        if not _stack:
            _marks["include_start"] = _marks["include_start"] or t
        _stack.append(snakefile)
        try:
            return include(self, snakefile, *args, **kwargs)
        finally:
            _stack.pop()
            now = time.perf_counter()
            name = _name(snakefile)
            _marks["rule_files"][name] = round(_marks["rule_files"].get(name, 0.0) + now - t, 4)
            if not _stack:
                _marks["include_end"] = now

    async def timed_init(self, *args, **kwargs):
        _marks["dag_start"] = _marks["dag_start"] or time.perf_counter()
        try:
            return await init(self, *args, **kwargs)
        finally:
            _marks["dag_end"] = time.perf_counter()

    workflow.include, dag.init = timed_include, timed_init


def phases(t_exit):
    """The phases (s) from the marks; a phase whose marks were not reached (an error before it) is None."""
    m = _marks
    inc0, inc1, dag0, dag1 = m["include_start"], m["include_end"], m["dag_start"], m["dag_end"]
    span = (lambda a, b: round(b - a, 4) if a is not None and b is not None else None)
    return {"import_s": span(T0, T_IMPORT), "command_line_s": span(T_IMPORT, inc0),
            "rule_files_s": span(inc0, inc1), "dag_s": span(dag0, dag1),
            "after_dag_s": span(dag1, t_exit), "total_s": span(T0, t_exit),
            "rule_files": dict(sorted(m["rule_files"].items()))}


def _write():
    out = os.environ.get(OUT_ENV)
    if out:
        with open(out, "w") as fh:
            json.dump(phases(time.perf_counter()), fh, indent=1, sort_keys=True)


def main(argv):
    """Snakemake's command line with these arguments; it ends the program (its SystemExit is not caught)."""
    _patch()
    atexit.register(_write)
    snakemake.cli.main(argv)


if __name__ == "__main__":
    main(sys.argv[1:])
