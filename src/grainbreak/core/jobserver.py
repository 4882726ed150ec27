"""The job server of a local run: one process that has imported the heavy libraries once and forks a
copy of itself for each job, so that the jobs do not each import numpy, sympy and matplotlib again.

Every job of the workflow is its own Python process (Snakemake's `script:`), and most of them begin
by importing the same libraries: numpy, and matplotlib or sympy.  In a py-spy profile of every process
of a cold build on this 2-core machine, 36 of the 117 sampled seconds were imports.  A fork of a
process that has already imported them starts with them in memory.

How it runs (workflow/rules/common.smk; the server's side is grainbreak.core.forkserver):
  * `onstart` (Snakemake calls it only when jobs are to run: not for a no-op or a dry run, not with
    --no-hooks) starts the server when the executor is local, the run has at least MIN_JOBS jobs and
    the environment does not set GRAINBREAK_JOB_SERVER=0, and puts its socket's path in SOCKET_ENV for
    the jobs; `onsuccess`/`onerror` stop it and wait for it (its CPU time is Snakemake's child's).
    For every command that may run jobs (not a dry run, not with one usable CPU) the server is started
    earlier, while Snakemake reads the workflow (grainbreak.core.serverhooks.start_early, from
    workflow/rules/common.smk), and `onstart` adopts it for a run of EARLY_MIN_JOBS jobs or more
    (an edit of one equation, whose check then starts with sympy imported), or stops it when the run is
    not one for a server; one that no onstart adopts (a no-op, a dry run) ends with its Snakemake,
    stopping the import under way, or after UNADOPTED_S seconds without a job.
  * The server listens on a Unix socket in a fresh private directory at once, imports the first
    modules of PRELOAD, FIRST_IMPORTS (what the first jobs of a cold build import), and then forks the
    jobs that have connected meanwhile (they wait) and every later one; between jobs, while no job
    waits, it compiles grainbreak's sources, which its forks then do not compile again
    (grainbreak.core.codecache.CodeCache), and imports the rest of PRELOAD, one module at a time --
    a server started early holds that rest until `onstart` tells it (a REST request) to import it, for
    a run of MIN_JOBS jobs or more, or to skip it (grainbreak.core.serverhooks.start_server).
    PRELOAD is third-party libraries only: no module of grainbreak but this one's package, which every
    job imports anyway, so a job's trace of the grainbreak modules it ran is what it was.
  * While the server runs, Snakemake writes one line before its preamble in each one-thread job's
    script (grainbreak.core.serverhooks.hand_over_first), which calls `delegate` before the preamble
    imports Snakemake; a job whose line found no server yet tries again in its script's first call,
    grainbreak.core.jobs.start().  When SOCKET_ENV names a socket that answers, `delegate` hands the
    job over: it sends the server its script (Snakemake's temporary file: that line, the preamble with
    the pickled `snakemake` object, then the rule's script), its
    argv, working directory, environment, umask and its stdin, stdout and stderr (the descriptors
    themselves), and waits.  The server forks; the fork takes those over and runs the script from its
    first line as `__main__`, as `python <script>` would, and its exit status becomes the waiting
    process's.  SIGTERM and SIGHUP sent to the waiting process are passed on to the fork (Ctrl-C's SIGINT
    reaches the fork itself: it is in Snakemake's process group, as the job would be); if the waiting
    process dies, the server kills the fork; if the server dies, the fork is killed (PR_SET_PDEATHSIG)
    and the waiting process fails with one line; if Snakemake dies, even by SIGKILL, the kernel sends the
    server SIGTERM (PR_SET_PDEATHSIG) and it ends as when stopped.  A server itself killed with SIGKILL
    can leave the socket's folder behind (`grainbreak-jobs-*` under the temporary directory): the next
    server's start removes the folders whose socket refuses a connection
    (grainbreak.core.serverhooks.remove_dead_sockets).
  * Anything else runs the job in its own process, as before: no server (a cluster executor, a run of
    fewer than MIN_JOBS jobs, GRAINBREAK_JOB_SERVER=0, a software deployment method such as
    --use-conda, whose jobs run in their rules' environments, a job whose SOCKET_ENV names no socket), a
    job with more than one thread (Snakemake sets
    the BLAS thread counts of a job's environment from its threads; the server's libraries were loaded
    for one), a job inside a SLURM allocation.

What changes and what does not: the jobs' outputs are the same bytes (the figures, the report and the
derivation of a build with the server against one without: the second clean build of
tests/test_reliability.py).  A forked job's trace (grainbreak.core.jobs) spans both of its processes:
it starts when the waiting process started, and its CPU time is the fork's plus the waiting process's
up to the hand-over (its interpreter's start, and Snakemake's preamble when the line found no server);
the imports are paid once, by the server, whose CPU time the trace records as JOB_SERVER_RECORD (in
JOB_SERVER_DIR).  A study job's usage record (getrusage of its process) is the fork's alone.
Snakemake's `benchmark:` files sample the process tree of the waiting process, which the fork is not
part of: their wall time is the job's, their CPU time and memory are the waiting process's only.

Limits: Linux (fork, SCM_RIGHTS, prctl); a job whose script imports something heavy before calling
start() imports it twice (the workflow's scripts do not: tests/test_jobserver.py).  The fork shares
the server's hash seed and numpy's legacy global generator (`random` is reseeded in each fork); the
workflow's jobs draw only from generators they seed themselves (numpy's default_rng).
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import socket
import struct
import sys
import time

__all__ = ["SOCKET_ENV", "SWITCH_ENV", "ALLOCATION_ENV", "FIRST_IMPORTS", "PRELOAD", "PRELOAD_FIRST", "MIN_JOBS", "JOB_SERVER_RECORD", "JOB_SERVER_DIR",
           "ONE_THREAD", "HEADER", "REST", "delegate", "forked", "mark_forked", "caller", "process_started", "line"]

#: the socket of the run's job server (set by the workflow's onstart for its jobs)
SOCKET_ENV = "GRAINBREAK_JOB_SERVER_SOCKET"
#: set to 0 to run every job in its own fresh process
SWITCH_ENV = "GRAINBREAK_JOB_SERVER"
#: set inside a SLURM allocation, where every job runs in its own process (and no server is started)
ALLOCATION_ENV = "SLURM_JOB_ID"
#: what the first jobs of a cold build import (`derive` and `printed_closed_form`: numpy, yaml, sympy;
#: Snakemake's preamble, `from snakemake import script` and its logger, which unpickle the job's
#: `snakemake` object): the server imports these before it forks its first job
FIRST_IMPORTS = ("numpy", "yaml", "sympy", "snakemake.script", "snakemake.logging")
#: what the server imports: the libraries most jobs import, FIRST_IMPORTS first; the rest it imports
#: between jobs, one module at a time, while no job waits (grainbreak.core.forkserver)
PRELOAD = FIRST_IMPORTS + ("matplotlib", "matplotlib.pyplot", "matplotlib.backends.backend_agg",
                           "matplotlib.backends.backend_pdf",
                           # and its mathtext parser built (grainbreak.core.forkserver.WARM_UPS)
                           "matplotlib.mathtext",
                           # what sympy imports on first use: simplify() looks for units (and so imports
                           # sympy.physics), Add.flatten for tensor expressions: 0.1-0.2 s of CPU in each
                           # job that simplifies
                           "sympy.physics.units", "sympy.tensor.tensor")
#: how many of PRELOAD come before the first job
PRELOAD_FIRST = len(FIRST_IMPORTS)
#: the fewest jobs of a run (Snakemake's count, its target rule `all` included) for which a server is
#: started: its imports cost about 1.5-2.5 s of CPU once.  Measured on this 2-core machine (alternating
#: runs with and without it, README "Build speed"): 4, 6 and 7 jobs ran 0-2.3 s slower with it, 10 about
#: as fast, 25 and 29 2-6 s faster.  That was before the server listened ahead of its imports, when the
#: first jobs of a run started before it was ready and imported for themselves (now they wait for
#: FIRST_IMPORTS); not measured again since.
MIN_JOBS = 10
#: the name of the server's record, and the folder of a GRAINBREAK_TRACE directory it is written to
#: (one file per server, named by its pid; the jobs' records are the directory's own *.json)
JOB_SERVER_RECORD = "(job server)"
JOB_SERVER_DIR = "job_server"
#: the thread counts Snakemake sets in a job's environment (shell.py), for one thread
ONE_THREAD = {k: "1" for k in ("OMP_NUM_THREADS", "GOTO_NUM_THREADS", "OPENBLAS_NUM_THREADS",
                               "MKL_NUM_THREADS", "VECLIB_MAXIMUM_THREADS", "NUMEXPR_NUM_THREADS")}

HEADER = struct.Struct("!I")
#: the request (no descriptors) by which onstart tells a server started early what to do with the rest of
#: PRELOAD, which it holds until told: {REST: "import"} for a run of MIN_JOBS jobs or more, {REST: "skip"}
#: for a smaller one (grainbreak.core.serverhooks.start_server, which says why)
REST = "rest"
_FORKED = False  # this process is a fork of the server, running a job
_CALLER = {"started": None, "cpu_s": 0.0, "before_preamble": False}


def process_started():
    """Wall clock (s since the epoch) at which this process started, to 10 ms (Linux: its start in clock
    ticks since boot, against the boot-time clock; psutil's create_time is off by up to a second, since
    the boot time it adds is whole seconds); None elsewhere."""
    try:
        with open("/proc/self/stat") as fh:
            ticks = int(fh.read().rsplit(")", 1)[1].split()[19])
        age = time.clock_gettime(time.CLOCK_BOOTTIME) - ticks / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError, AttributeError):
        return None
    return round(time.time() - age, 3)


def caller() -> dict:
    """In a fork: the start (s since the epoch) and CPU time (s) of the process that handed the job over,
    up to the hand-over, and whether it handed it over before it had imported Snakemake (the first line
    of grainbreak.core.serverhooks.hand_over_first, not the script's start()); elsewhere started None,
    0 s and False."""
    return dict(_CALLER)


def forked() -> bool:
    """Whether this process is a job forked by the server."""
    return _FORKED


def mark_forked(request: dict) -> None:
    """Called in a fork of the server (grainbreak.core.forkserver) before it runs the job's script."""
    global _FORKED
    _FORKED = True
    _CALLER.update(started=request.get("started"), cpu_s=float(request.get("cpu_s", 0.0)),
                   before_preamble=bool(request.get("before_preamble", False)))


def line(msg):
    """One line on the process's own stderr: `grainbreak: job server: <msg>`."""
    sys.__stderr__.write(f"grainbreak: job server: {msg}\n")
    sys.__stderr__.flush()


# ----------------------------------------------------------------------------------------- the job side

def _readline(reader):
    """The server's next line ("started PID", "exit STATUS"), None at the end of the connection.  The
    reader buffers, so two lines that arrive together are two lines."""
    data = reader.readline()
    return data.decode().strip() if data.endswith(b"\n") else None


def delegate(threads=1) -> None:
    """Hand this job over to the run's job server and end with the fork's exit status; return (and let
    the job run here) when there is no server to take it (module docstring)."""
    path = os.environ.get(SOCKET_ENV)
    if (not path or _FORKED or os.environ.get(SWITCH_ENV) == "0" or threads != 1
            or os.environ.get(ALLOCATION_ENV)):
        return
    script = os.path.abspath(sys.argv[0]) if sys.argv and sys.argv[0] else ""
    if not os.path.isfile(script):
        return
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        sock.connect(path)
        umask = os.umask(0)
        os.umask(umask)
        t = os.times()
        request = json.dumps({"script": script, "argv": sys.argv, "cwd": os.getcwd(), "path": sys.path,
                              "env": dict(os.environ), "umask": umask, "started": process_started(),
                              "cpu_s": t.user + t.system,
                              "before_preamble": "snakemake" not in sys.modules}).encode()
        socket.send_fds(sock, [HEADER.pack(len(request))], [0, 1, 2])
        sock.sendall(request)
        reader = sock.makefile("rb")
        started = _readline(reader)
    except OSError:
        started = None
    if not started or not started.startswith("started "):
        sock.close()
        return  # the server did not take it: run here
    pid = int(started.split()[1])

    def forward(sig, frame):
        with contextlib.suppress(OSError):
            os.kill(pid, sig)

    for sig in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, forward)
    # Ctrl-C: the terminal sends SIGINT to the whole process group, the fork included
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        status = _readline(reader)
    except OSError:
        status = None
    if status is None or not status.startswith("exit "):
        line(f"lost the job's process {pid} (the server ended before it did)")
        os._exit(1)
    code = int(status.split()[1])
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.flush()
    if code < 0:  # the fork was killed by a signal: so is this process
        with contextlib.suppress(OSError, ValueError):  # (SIGKILL and SIGSTOP have no handler to reset)
            signal.signal(-code, signal.SIG_DFL)
        os.kill(os.getpid(), -code)
    os._exit(code)


