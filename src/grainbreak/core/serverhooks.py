"""The workflow's side of the job server (grainbreak.core.jobserver says what it is for and how a run
uses it): start it while the workflow is read (`start_early`, from workflow/rules/common.smk) or
in onstart (`start_server`, which adopts an early one or stops it);
put the hand-over before Snakemake's preamble while it runs (`hand_over_first`); stop it (`Handle.stop`,
onsuccess/onerror); remove the socket folders of killed runs (`remove_dead_sockets`).  The server
process itself is grainbreak.core.forkserver.

Limits: Linux (fork, SCM_RIGHTS, prctl).
"""

from __future__ import annotations

import contextlib
import os
import socket
import sys
import tempfile
import time

from .jobserver import ALLOCATION_ENV, HEADER, MIN_JOBS, REST, SOCKET_ENV, SWITCH_ENV, line

__all__ = ["Handle", "start_early", "start_server", "runs_no_jobs", "remove_dead_sockets", "hand_over_first",
           "first_line", "sparse_benchmark", "SparseBenchmark", "MAX_SOCKET_PATH", "NO_JOBS_OPTIONS", "PREFIX",
           "STALE_S", "UNADOPTED_S", "EARLY_MIN_JOBS", "tell_rest"]

#: the longest path a Unix socket's address holds on Linux (sun_path: 108 bytes, its last one a NUL)
MAX_SOCKET_PATH = 108


def first_line(src) -> str:
    """The line put before Snakemake's preamble in a one-thread job's script while a server runs: it
    hands the job over (grainbreak.core.jobserver.delegate) before the preamble imports Snakemake, and
    leaves sys.path as it found it.  In the fork it runs again and does nothing (the job is forked)."""
    return (f"import sys; sys.path.insert(0, {str(src)!r}); "
            "from grainbreak.core.jobserver import delegate as _grainbreak_delegate; del sys.path[0]; "
            "_grainbreak_delegate(1); del _grainbreak_delegate\n")


def hand_over_first(src):
    """Have Snakemake write `first_line(src)` at the top of every one-thread job's script (its Python
    `script:` writer, snakemake.script.PythonScript.write_script, wrapped), and return the function that
    undoes it -- or None, and nothing changed, when that writer is not the one this wraps.

    Why: a waiting process otherwise runs Snakemake's preamble before the script's own hand-over, and
    unpickling the job's `snakemake` object imports Snakemake (0.13-0.2 s of CPU per job on this
    machine, against 0.02-0.03 s for the line); the fork runs the preamble instead, with Snakemake
    already imported by the server (PRELOAD).  A job of more threads gets no line and runs by itself,
    as before (delegate).  The script's own bytes follow unchanged, and its start() still hands over a
    job whose line found no server yet.

    The job that gets the line is also sampled less by its `benchmark:` (`sparse_benchmark`)."""
    import inspect

    try:
        from snakemake.script import PythonScript
    except ImportError:
        return None
    original = PythonScript.__dict__.get("write_script")
    if not callable(original) or list(inspect.signature(original).parameters) != ["self", "preamble", "fd"]:
        return None
    line_text = first_line(src).encode()
    sparse = sparse_benchmark()

    def write_script(self, preamble, fd):
        forked = getattr(self, "threads", None) == 1
        if forked:
            fd.write(line_text)
        if sparse is not None:
            sparse.next_script(getattr(fd, "name", None) if forked else None)
        original(self, preamble, fd)

    PythonScript.write_script = write_script

    def restore():
        PythonScript.write_script = original
        if sparse is not None:
            sparse.restore()

    return restore


class SparseBenchmark:
    """What `sparse_benchmark` changed: `next_script(path)` names the script with the hand-over line
    that this thread has just written (None: one without it), `restore()` undoes the change."""

    def __init__(self, timer, original, local):
        self._timer, self._original, self._local = timer, original, local

    def next_script(self, path):
        self._local.script = path

    def restore(self):
        self._timer.__init__ = self._original


def sparse_benchmark() -> SparseBenchmark | None:
    """Have a forked job's `benchmark:` sample at its start and then at Snakemake's long interval (30 s)
    instead of every 0.5 s for its first 15 s; None, and nothing changed, when Snakemake's sampler is
    not the one this knows.

    Snakemake's sampler (snakemake.benchmark.BenchmarkTimer, a thread in Snakemake's own process)
    observes the process it started and that process's children: for a forked job, the waiting process,
    whose CPU time and memory say nothing of the job (the fork is the server's child).  Each sample
    walks /proc (psutil: every process's parent, the observed ones' memory maps): 4.8 ms of the
    workflow's CPU on this machine, beside the jobs; 0.7-0.9 s over a cold build's 29 jobs.  The job's
    wall time (the file's `s`) is measured apart and does not change.

    Which job: one whose process runs the script with the hand-over line that its thread has just
    written (`next_script`, from `hand_over_first`: Snakemake writes a job's script and starts its
    sampler in the same thread; the script's path is in the process's command line)."""
    import inspect
    import threading

    try:
        from snakemake.benchmark import BenchmarkTimer
    except ImportError:
        return None
    original = BenchmarkTimer.__dict__.get("__init__")
    if not callable(original) or not callable(getattr(BenchmarkTimer, "_action", None)) \
            or list(inspect.signature(original).parameters)[:3] != ["self", "pid", "bench_record"]:
        return None
    local = threading.local()

    def __init__(timer, *args, **kwargs):
        original(timer, *args, **kwargs)
        script, local.script = getattr(local, "script", None), None
        if script and _runs(timer, script):
            # snakemake.benchmark.ScheduledPeriodicTimer: the short interval while _times_called <= _interval
            timer._times_called = timer._interval + 1

    BenchmarkTimer.__init__ = __init__
    return SparseBenchmark(BenchmarkTimer, original, local)


def _runs(timer, script) -> bool:
    """Whether the process a sampler observes runs `script` (an argument of its command line names it:
    the interpreter's, or the shell's command that starts it)."""
    try:
        return any(script in arg for arg in timer.main.cmdline())
    except Exception:  # psutil: the process has gone, or cannot be read
        return False


class Handle:
    """The running server of this Snakemake process: its process and its socket (and the undoing of
    `hand_over_first`, when it was done)."""

    def __init__(self, proc, path, restore=None):
        self.proc, self.path, self.restore = proc, path, restore

    def stop(self):
        """Stop the server (SIGTERM: it kills the forks still running and removes its socket) and wait."""
        os.environ.pop(SOCKET_ENV, None)
        if self.restore is not None:
            self.restore()
            self.restore = None
        if self.proc.poll() is None:
            self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except Exception:
            self.proc.kill()
            self.proc.wait()
        # the server has ended: what it did not remove itself (stopped before it listened, or killed) goes
        for leftover in (self.path, self.path + ".new"):
            with contextlib.suppress(OSError):
                os.unlink(leftover)
        with contextlib.suppress(OSError):
            os.rmdir(os.path.dirname(self.path))


PREFIX = "grainbreak-jobs-"
#: how old an empty socket folder must be to count as left behind (s)
STALE_S = 3600


def remove_dead_sockets(folder=None) -> list[str]:
    """Remove the socket folders that killed runs left in the temporary directory: those of this user
    whose socket is there and refuses a connection (its server is gone: a live one, importing or not,
    listens before its socket appears), and the empty ones older than STALE_S (a server killed before it
    listened).  A newer folder without its socket (a server still starting) is left alone."""
    import glob

    base = folder or tempfile.gettempdir()
    removed = []
    for empty in glob.glob(os.path.join(base, PREFIX + "*")):
        with contextlib.suppress(OSError):
            st = os.stat(empty)
            if st.st_uid == os.getuid() and time.time() - st.st_mtime > STALE_S and not os.listdir(empty):
                os.rmdir(empty)
                removed.append(empty)
    for path in glob.glob(os.path.join(base, PREFIX + "*", "socket")):
        try:
            if os.stat(path).st_uid != os.getuid():
                continue
            probe = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            try:
                probe.connect(path)
                continue  # a live server
            except ConnectionRefusedError:
                pass
            finally:
                probe.close()
            os.unlink(path)
            os.rmdir(os.path.dirname(path))
            removed.append(os.path.dirname(path))
        except OSError:
            continue
    return removed


#: how long a server started early (start_early) waits for its first job before it ends by itself (s): the
#: Snakemake that started it never ran its onstart and lives on (an API caller's dry run; a Snakemake that
#: ends takes its server with it at once).  Long, since an adopted server that ended so would leave the
#: rest of the run's jobs to their own processes: a cold build's first job, `derive`, comes at once
UNADOPTED_S = 600


def _supported() -> bool:
    return (os.environ.get(SWITCH_ENV) != "0" and not os.environ.get(ALLOCATION_ENV)
            and hasattr(socket, "send_fds") and hasattr(os, "fork"))


def _spawn(src, unadopted_after=0, hold_rest=False):
    """A server process and its socket's path (not yet in SOCKET_ENV), or None."""
    import subprocess

    remove_dead_sockets()
    try:
        path = os.path.join(tempfile.mkdtemp(prefix=PREFIX), "socket")
    except OSError as exc:
        line(f"no temporary folder for its socket ({exc.strerror or exc}); the jobs run in their own processes")
        return None
    if len(os.fsencode(path)) + len(".new") >= MAX_SOCKET_PATH:  # too long for a Unix socket's address
        os.rmdir(os.path.dirname(path))
        line(f"the temporary folder's path is too long for a socket ({path}); the jobs run in their own processes")
        return None
    code = (f"import sys; sys.path.insert(0, {str(src)!r}); "
            f"from grainbreak.core.forkserver import serve; "
            f"serve({path!r}, {os.getpid()}, {unadopted_after!r}, {hold_rest!r})")
    return subprocess.Popen([sys.executable, "-c", code], stdin=subprocess.DEVNULL), path


#: Snakemake's options after which it runs no job (a dry run, a listing, a graph, a report, ...): no
#: early server for them.  Only a guess made before Snakemake has decided: one missed costs a server
#: that ends with the command, one too many a cold build whose server starts in onstart, as without
NO_JOBS_OPTIONS = frozenset({
    "-n", "--dry-run", "--dryrun", "--lint", "--dag", "--rulegraph", "--filegraph", "--d3dag", "--summary",
    "-S", "--detailed-summary", "-D", "--list-rules", "--list", "-l", "--list-target-rules", "--lt",
    "--list-changes", "--lc", "--report", "--unlock", "--cleanup-metadata", "--cm", "--touch", "-t",
    "--delete-all-output", "--delete-temp-output", "--archive", "--containerize", "--export-cwl",
    "--print-compilation", "--generate-unit-tests", "--conda-create-envs-only", "--cleanup-shadow",
    "--version", "-v", "--help", "-h", "--no-hooks"})


def runs_no_jobs(argv) -> bool:
    """True if Snakemake's command line `argv` (its arguments) names an option after which no job runs,
    alone or in a cluster of short flags (`-np`)."""
    for arg in argv:
        name = arg.split("=", 1)[0]
        if name in NO_JOBS_OPTIONS:
            return True
        if arg.startswith("-") and not arg.startswith("--") and arg[1:].isalpha() and "n" in arg[1:]:
            return True
    return False


def start_early(src, argv=None) -> Handle | None:
    """Start a job server while Snakemake reads the workflow (workflow/rules/common.smk calls this for
    every command that may run jobs), so that it has imported what the first jobs need by the time they
    start: Snakemake reads the workflow on one core, the server imports on the other.  It is not the
    run's server yet: no job is sent to it (SOCKET_ENV is not set) until `start_server` adopts it in
    onstart, which stops it instead when the run does not qualify.  Not when the command line says no
    job will run (`runs_no_jobs`; argv: sys.argv[1:] by default), nor with one usable CPU.  A Snakemake
    that never reaches onstart (a no-op, a dry run not seen as one, an error) leaves it: it ends when
    Snakemake ends (stopped, it stops an import under way), or after UNADOPTED_S seconds without a job.
    It imports FIRST_IMPORTS and compiles grainbreak's sources, and holds the rest of PRELOAD until
    start_server says (`tell_rest`) whether the run is one for it."""
    if not _supported() or runs_no_jobs(sys.argv[1:] if argv is None else argv) or _usable_cpus() < 2:
        return None
    spawned = _spawn(src, UNADOPTED_S, hold_rest=True)
    return None if spawned is None else Handle(*spawned)


#: the fewest jobs of a run that adopts a server started early (Snakemake's count, as for MIN_JOBS: the
#: target rule `all` is one of them).  Measured in a built copy on this 2-core
#: machine (alternating runs, 2026-12-24, reference 1.8-2.3 s): an edit of one equation (6 jobs) had its
#: report 4.01-4.24 s after the command with the early server against 4.55-4.87 s without (five pairs),
#: and the whole run 7.9-8.4 s against 8.7-9.3 s; a run of one job (`-R manifest`: 2 with `all`) took
#: 2.8-3.5 s adopting it against 2.3-2.7 s before (five pairs), and 2.6-3.5 s not adopting it (this
#: threshold) against 2.4-2.5 s with GRAINBREAK_JOB_SERVER=0 (three pairs): the server's imports share
#: the machine while the workflow is read.
EARLY_MIN_JOBS = 3


def _usable_cpus() -> int:
    """The CPUs this process may run on: with one, a server started early would share it with
    Snakemake's reading of the workflow (and a no-op never uses the server)."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def start_server(workflow, src, early=None) -> Handle | None:
    """Start the run's job server (Snakemake's onstart; module docstring), or None when it is not used;
    `early`, a server from start_early, is adopted when the run qualifies and stopped when not.  A run
    qualifies with MIN_JOBS jobs or more, or with EARLY_MIN_JOBS when a server started early is there:
    its imports were made while Snakemake read the workflow, beside it, and the run's jobs need not
    import again what it has (an edit of one equation: 6 jobs).

    An adopted early server is told (`tell_rest`) to import the rest of PRELOAD (matplotlib and what
    sympy imports on first use) only for a run of MIN_JOBS jobs or more: in a smaller one those imports
    take the second core from the run's own jobs, and few of them, if any, are forked after them (an edit
    of one equation has no job that draws: in built copies on the 2-core machine, five alternating
    pairs, 2026-12-24, reference about 1.8 s, its report came 3.14-3.36 s after the command without
    them against 3.32-3.72 s with them)."""
    alive = early is not None and early.proc.poll() is None
    jobs = _needrun(workflow)
    if not (_supported() and getattr(workflow, "local_exec", False)
            # --use-conda, --use-apptainer, --use-envmodules: each job runs in the software stack its
            # rule names, not in a fork of this interpreter
            and not getattr(getattr(workflow, "deployment_settings", None), "deployment_method", None)
            and jobs >= (EARLY_MIN_JOBS if alive else MIN_JOBS)):
        if early is not None:
            early.stop()
        return None
    if early is not None and early.proc.poll() is not None:  # it has ended: what it left goes, another starts
        early.stop()
        early = None
    if early is not None and not tell_rest(early.path, jobs >= MIN_JOBS):
        line("could not tell the job server what to import: it imports no more than the first jobs need")
    spawned = (early.proc, early.path) if early is not None else _spawn(src)
    if spawned is None:
        return None
    os.environ[SOCKET_ENV] = spawned[1]
    return Handle(*spawned, hand_over_first(src))


def tell_rest(path, importing: bool, timeout=5.0) -> bool:
    """Tell the server at `path`, started early, to import the rest of PRELOAD (importing) or to skip it
    (a REST request: grainbreak.core.jobserver); False if it could not be told within `timeout` (its
    socket not there yet, or refusing)."""
    import json

    body = json.dumps({REST: "import" if importing else "skip"}).encode()
    end = time.monotonic() + timeout
    while True:
        try:
            with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as sock:
                sock.settimeout(timeout)
                sock.connect(path)
                sock.sendall(HEADER.pack(len(body)) + body)
            return True
        except (FileNotFoundError, ConnectionRefusedError):  # a server still starting: its socket comes
            if time.monotonic() > end:
                return False
            time.sleep(0.02)
        except OSError:
            return False


def _needrun(workflow) -> int:
    try:
        return sum(1 for _ in workflow.dag.needrun_jobs())
    except Exception:
        return 0
