"""grainbreak.core.quickexit: a `snakemake` run with nothing to do ends without the interpreter's
teardown, with Snakemake's status and output; every other run ends as Python ends it.

Each case runs Snakemake's command line on a small workflow whose Snakefile installs the quick exit (as
workflow/rules/common.smk does) and leaves a probe: an object whose __del__ writes a line when the
interpreter is torn down.  The probe's file says whether the teardown ran.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from grainbreak.core import quickexit
from grainbreak.core.slurm import no_cluster_env

SRC = Path(__file__).resolve().parents[1] / "src"

SNAKEFILE = f"""
import os, sys, threading, types
sys.path.insert(0, {str(SRC)!r})
from grainbreak.core.quickexit import quick_exit_after_noop
quick_exit_after_noop()


class Probe:
    def __init__(self, path):
        self.path, self.open = path, open  # builtins may be gone when it is freed

    def __del__(self):
        with self.open(self.path, "a") as fh:
            fh.write("torn down\\n")


probe = types.ModuleType("teardown_probe")
probe.probe = Probe(os.path.abspath("teardown.txt"))
sys.modules["teardown_probe"] = probe
# and one that only the collector frees: alive at the exit, then (its module cleared) held by a cycle alone
probe.cycle = Probe(os.path.abspath("cycle.txt"))
probe.cycle.itself = probe.cycle

if config.get("refuse"):
    sys.stderr.write("refused\\n")
    sys.exit(2)
if config.get("thread"):
    threading.Thread(target=__import__("time").sleep, args=(3,)).start()  # alive at Snakemake's exit


rule all:
    input:
        "out.txt",


rule out:
    output:
        "out.txt",
    shell:
        "exit 1" if config.get("fail") else "touch {{output}}"
"""


@pytest.fixture()
def wf(tmp_path):
    (tmp_path / "Snakefile").write_text(SNAKEFILE)
    return tmp_path


def _env(wf, **extra):
    env = {k: v for k, v in os.environ.items() if k != quickexit.ENV}
    env.update(no_cluster_env(str(wf / ".slurm"), env))  # grainbreak.core.slurm
    env.update(extra)
    return env


def run(wf, *args, command=None, cycles=None, **env):
    """Run a command in wf: (exit code, output, whether the interpreter was torn down); with a list as
    `cycles`, whether the collector freed the probe held by a cycle alone is appended to it."""
    probe, cycle = wf / "teardown.txt", wf / "cycle.txt"
    probe.unlink(missing_ok=True)
    cycle.unlink(missing_ok=True)
    cmd = command or [sys.executable, "-m", "snakemake", "-j1", *args]
    r = subprocess.run(cmd, cwd=wf, env=_env(wf, **env), capture_output=True, text=True)
    if cycles is not None:
        cycles.append(cycle.exists())
    return r.returncode, r.stdout + r.stderr, probe.exists()


def _left(folder):
    """What a run left in a folder: each file's path and contents (Snakemake's logs by their count: their
    names hold the time), the folders' paths."""
    out = {}
    for path in sorted(folder.rglob("*")):
        rel = str(path.relative_to(folder))
        if rel.startswith(".snakemake/log/"):
            out.setdefault("logs", 0)
            out["logs"] += 1
        elif path.is_file() and rel not in ("teardown.txt", "cycle.txt"):
            out[rel] = "metadata" if rel.startswith(".snakemake/metadata/") else path.read_bytes()
        elif path.is_dir():
            out[rel] = "dir"
    return out


def test_a_run_with_jobs_ends_with_the_teardown_less_the_collectors_walks_and_leaves_the_same(tmp_path):
    """A successful run that ran a job: the teardown still frees every object its references hold (the
    probe's __del__ runs), but not the objects only a cycle holds (gc.freeze: the collector no longer
    reaches them); with GRAINBREAK_QUICK_EXIT=0 the collector frees those too.  Either way the run leaves
    the same files in its folder and nothing in its temporary directory, and its log is complete."""
    left, cycles = {}, []
    for mode in ("frozen", "python"):
        wf = tmp_path / mode
        wf.mkdir()
        (wf / "Snakefile").write_text(SNAKEFILE)
        tmp = tmp_path / f"tmp_{mode}"
        tmp.mkdir()
        env = {"TMPDIR": str(tmp)} | ({quickexit.ENV: "0"} if mode == "python" else {})
        code, out, torn = run(wf, cycles=cycles, **env)
        assert code == 0 and (wf / "out.txt").exists() and torn, out
        log = sorted((wf / ".snakemake" / "log").glob("*.log"))[-1].read_text()
        assert "1 of 2 steps" in log and "2 of 2 steps (100%) done" in log and "Complete log" in out, log
        left[mode] = _left(wf)
        assert sorted(p.name for p in tmp.iterdir()) == [], mode
        # a failing run: Python's own exit, the collector's walks included
        (wf / "out.txt").unlink()
        failed = []
        code, out, torn = run(wf, "--config", "fail=1", cycles=failed, **env)
        assert code == 1 and torn and failed == [True], out
    assert cycles == [False, True]
    assert left["frozen"] == left["python"] and "out.txt" in left["frozen"] and left["frozen"]["logs"] == 1


def test_a_run_with_nothing_to_do_ends_without_the_teardown(wf):
    code, out, torn = run(wf)
    assert code == 0 and (wf / "out.txt").exists() and torn, out  # a job ran: Python's own exit
    code, out, torn = run(wf)
    assert code == 0 and "Nothing to be done" in out and not torn, out
    log = sorted((wf / ".snakemake" / "log").glob("*.log"))[-1]
    assert "Nothing to be done" in log.read_text()  # the exit handlers ran: the log is complete
    code, out, torn = run(wf, "-n")
    assert code == 0 and "Nothing to be done" in out and not torn, out
    code, out, torn = run(wf, **{quickexit.ENV: "0"})
    assert code == 0 and "Nothing to be done" in out and torn, out
    script = Path(sys.executable).with_name("snakemake")  # the `snakemake` command itself
    if script.exists():
        code, out, torn = run(wf, command=[str(script), "-j1"])
        assert code == 0 and "Nothing to be done" in out and not torn, out


def test_every_other_exit_is_pythons_with_its_status(wf):
    code, out, torn = run(wf, "--config", "fail=1")
    assert code == 1 and torn, out  # a failing job
    code, out, torn = run(wf, "--config", "refuse=1")
    assert code == 2 and "refused" in out and torn, out  # the workflow's own exit
    assert run(wf)[0] == 0  # built
    code, out, torn = run(wf, "--config", "thread=1")
    assert code == 0 and "Nothing to be done" in out and torn, out  # a thread Python waits for
    # Snakemake's main called by a program that goes on: its exit is the program's, after the teardown
    prog = wf / "prog.py"
    prog.write_text("import sys\nimport snakemake.cli\ntry:\n    snakemake.cli.main(['-j1'])\n"
                    "except SystemExit as e:\n    print('snakemake said', e.code)\nsys.exit(3)\n")
    code, out, torn = run(wf, command=[sys.executable, str(prog)])
    assert code == 3 and "snakemake said 0" in out and torn, out


def test_the_pinned_snakemake_has_what_the_quick_exit_relies_on():
    """The names of Snakemake that grainbreak.core.quickexit reads (its docstring, "Limits")."""
    import logging

    import snakemake.cli
    from snakemake.common import NOTHING_TO_BE_DONE_MSG
    from snakemake.logging import logger

    assert callable(snakemake.cli.main) and hasattr(snakemake.cli.main, "__code__")
    assert NOTHING_TO_BE_DONE_MSG.startswith("Nothing to be done")
    assert isinstance(logger, logging.Logger) and logger.name == "snakemake.logging"
    assert not quickexit.command_line_program()  # pytest is not Snakemake's command line


def test_the_quick_exit_needs_every_condition(monkeypatch):
    """quickexit's decision (its docstring's list): each condition, taken away alone, keeps Python's exit."""
    import snakemake.cli

    main, other = snakemake.cli.main, test_the_quick_exit_needs_every_condition
    monkeypatch.delenv(quickexit.ENV, raising=False)
    monkeypatch.setattr(quickexit, "command_line_program", lambda: True)
    monkeypatch.setitem(quickexit._state, "nothing_to_do", True)
    assert quickexit._quick(0, main, main.__code__)
    assert not quickexit._quick(1, main, main.__code__)  # Snakemake's status is not 0
    assert not quickexit._quick(False, main, main.__code__)  # 0, but not the int Snakemake passes
    assert not quickexit._quick(0, main, other.__code__)  # sys.exit(0) called by someone else
    monkeypatch.setenv(quickexit.ENV, "0")
    assert not quickexit._quick(0, main, main.__code__)
    monkeypatch.delenv(quickexit.ENV)
    monkeypatch.setitem(quickexit._state, "nothing_to_do", False)
    assert not quickexit._quick(0, main, main.__code__)  # Snakemake did not say "Nothing to be done"
    monkeypatch.setitem(quickexit._state, "nothing_to_do", True)
    monkeypatch.setattr(quickexit, "command_line_program", lambda: False)
    assert not quickexit._quick(0, main, main.__code__)
