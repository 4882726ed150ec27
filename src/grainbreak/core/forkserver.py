"""The job server's own side (grainbreak.core.jobserver says what it is for and how a run uses it):
the process that imports PRELOAD once, listens on its socket and forks each job it is handed; and the
workflow's hooks that start and stop it (workflow/rules/common.smk: onstart, onsuccess, onerror).

Limits: Linux (fork, SCM_RIGHTS, prctl); one thread, so that no lock is held at a fork.
"""

from __future__ import annotations

import contextlib
import gc
import importlib
import json
import os
import selectors
import signal
import socket
import struct
import sys
import tempfile
import time

from .jobs import TRACE_ENV
from .jobserver import (ALLOCATION_ENV, HEADER, JOB_SERVER_DIR, JOB_SERVER_RECORD, MIN_JOBS, ONE_THREAD, PRELOAD,
                        SOCKET_ENV, SWITCH_ENV, line, mark_forked)

__all__ = ["Server", "serve", "Handle", "start_server", "remove_dead_sockets", "hand_over_first", "first_line",
           "MAX_SOCKET_PATH", "PREFIX", "STALE_S"]

#: the longest path a Unix socket's address holds on Linux (sun_path: 108 bytes, its last one a NUL)
MAX_SOCKET_PATH = 108


def _pdeathsig():
    """Have the kernel kill this process when its parent (the server) dies (Linux; else nothing)."""
    with contextlib.suppress(Exception):
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG


def _exit_code(exc: SystemExit) -> int:
    code = exc.code
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    sys.stderr.write(f"{code}\n")
    return 1


def _run_job(request, fds, close):
    """In the fork: take over the job's descriptors and state, run its script, exit with its status."""
    mark_forked(request)
    signal.set_wakeup_fd(-1)
    for sig in (signal.SIGCHLD, signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    for fd in close:
        with contextlib.suppress(OSError):
            os.close(fd)
    _pdeathsig()
    for target, fd in enumerate(fds):
        os.dup2(fd, target)
        os.close(fd)
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.reconfigure(line_buffering=stream.isatty())
    os.chdir(request["cwd"])
    os.umask(request["umask"])
    os.environ.clear()
    os.environ.update(request["env"])
    sys.argv[:] = request["argv"]
    sys.path[:] = request["path"]
    if "random" in sys.modules:
        sys.modules["random"].seed()
    # the job's grainbreak modules are those its script imports (its trace, grainbreak.core.jobs, lists
    # them against the rule's code inputs): this module is the server's, not the job's
    sys.modules.pop(__name__, None)
    import runpy

    code = 0
    try:
        runpy.run_path(request["script"], run_name="__main__")
    except SystemExit as exc:
        code = _exit_code(exc)
    except BaseException:  # as Python does at the top level: the hook (the job's, once it set one), 1
        sys.excepthook(*sys.exc_info())
        code = 1
    import atexit

    try:
        atexit._run_exitfuncs()
    finally:
        for stream in (sys.stdout, sys.stderr, sys.__stdout__, sys.__stderr__):
            with contextlib.suppress(Exception):
                stream.flush()
        os._exit(code)


class Server:
    """The server's loop: accept a job, fork it, report its exit status; one thread, no locks held at
    a fork (the loop forks between its own steps)."""

    def __init__(self, path, parent):
        self.path, self.parent = path, parent
        self.jobs = {}  # pid -> connection
        self.stopping = False
        self.t0 = time.perf_counter()
        self.forks = 0

    def _stop(self, sig, frame):
        self.stopping = True

    def run(self, preload=PRELOAD):
        os.environ.update(ONE_THREAD)
        for name in preload:
            try:
                importlib.import_module(name)
            except Exception as exc:  # a library missing here is imported by the job that needs it
                line(f"could not preload {name}: {exc}")
        # what is loaded now is left out of the forks' garbage collections (and so is not copied into
        # each of them by the collector's touching it): Python's advice for a server that forks
        gc.collect()
        gc.freeze()
        ready = self.path + ".new"
        listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            listener.bind(ready)
            listener.listen(64)
            os.rename(ready, self.path)  # the socket appears only now: a job before this runs by itself
        except OSError as exc:  # no socket: every job runs by itself
            line(f"cannot listen at {self.path}: {exc.strerror or exc}; the jobs run in their own processes")
            listener.close()
            return
        wake_r, wake_w = os.pipe()
        os.set_blocking(wake_w, False)
        os.set_blocking(wake_r, False)
        signal.set_wakeup_fd(wake_w)
        signal.signal(signal.SIGCHLD, lambda s, f: None)
        signal.signal(signal.SIGTERM, self._stop)
        # Ctrl-C reaches the whole process group: the jobs take it as they would without a server, and
        # Snakemake, which then stops the server (onerror) once they are done
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        sel = selectors.DefaultSelector()
        sel.register(listener, selectors.EVENT_READ, "accept")
        sel.register(wake_r, selectors.EVENT_READ, "wake")
        try:
            while not self.stopping and os.getppid() == self.parent:
                for key, _ in sel.select(timeout=1.0):
                    if key.data == "accept":
                        self._accept(listener, sel, [listener.fileno(), wake_r, wake_w, sel.fileno()])
                    elif key.data == "wake":
                        with contextlib.suppress(OSError):
                            os.read(wake_r, 512)
                    else:  # a waiting process closed its end: it is gone, so goes its job
                        pid = key.data
                        sel.unregister(key.fileobj)
                        with contextlib.suppress(OSError):
                            os.kill(pid, signal.SIGKILL)
                self._reap(sel)
        finally:
            for pid in list(self.jobs):
                with contextlib.suppress(OSError):
                    os.kill(pid, signal.SIGKILL)
            with contextlib.suppress(OSError):
                os.unlink(self.path)
            with contextlib.suppress(OSError):
                os.rmdir(os.path.dirname(self.path))
            self._record()

    def _accept(self, listener, sel, server_fds):
        conn, _ = listener.accept()
        try:
            msg, fds, _, _ = socket.recv_fds(conn, HEADER.size, 3)
            (size,) = HEADER.unpack(msg)
            body = b""
            while len(body) < size:
                chunk = conn.recv(size - len(body))
                if not chunk:
                    raise OSError("short request")
                body += chunk
            request = json.loads(body)
        except (OSError, ValueError, struct.error):
            conn.close()
            return
        if len(fds) != 3:
            for fd in fds:
                os.close(fd)
            conn.close()
            return
        for stream in (sys.stdout, sys.stderr):
            stream.flush()
        others = [c.fileno() for c in self.jobs.values()]
        pid = os.fork()
        if pid == 0:
            _run_job(request, fds, server_fds + others + [conn.fileno()])
        for fd in fds:
            os.close(fd)
        self.forks += 1
        self.jobs[pid] = conn
        sel.register(conn, selectors.EVENT_READ, pid)
        with contextlib.suppress(OSError):
            conn.sendall(f"started {pid}\n".encode())

    def _reap(self, sel):
        while self.jobs:
            try:
                pid, status = os.waitpid(-1, os.WNOHANG)
            except ChildProcessError:
                return
            if pid == 0:
                return
            conn = self.jobs.pop(pid, None)
            if conn is None:
                continue
            with contextlib.suppress(KeyError, ValueError):
                sel.unregister(conn)
            with contextlib.suppress(OSError):
                conn.sendall(f"exit {os.waitstatus_to_exitcode(status)}\n".encode())
            conn.close()

    def _record(self):
        trace = os.environ.get(TRACE_ENV)
        if not trace:
            return
        t = os.times()
        folder = os.path.join(trace, JOB_SERVER_DIR)
        with contextlib.suppress(OSError):
            os.makedirs(folder, exist_ok=True)
            with open(os.path.join(folder, f"{os.getpid()}.json"), "w") as fh:
                json.dump({"job": JOB_SERVER_RECORD, "preload": list(PRELOAD), "forks": self.forks,
                           "wall_s": round(time.perf_counter() - self.t0, 3),
                           "cpu_s": round(t.user + t.system, 3)}, fh, indent=1, sort_keys=True)


def serve(path, parent):
    """The server's program (started by `start_server`): preload, listen at `path`, fork jobs until
    SIGTERM or until its parent (Snakemake) is gone."""
    Server(path, parent).run()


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
    job whose line found no server yet."""
    import inspect

    try:
        from snakemake.script import PythonScript
    except ImportError:
        return None
    original = PythonScript.__dict__.get("write_script")
    if not callable(original) or list(inspect.signature(original).parameters) != ["self", "preamble", "fd"]:
        return None
    line_text = first_line(src).encode()

    def write_script(self, preamble, fd):
        if getattr(self, "threads", None) == 1:
            fd.write(line_text)
        original(self, preamble, fd)

    PythonScript.write_script = write_script

    def restore():
        PythonScript.write_script = original

    return restore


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


PREFIX = "grainbreak-jobs-"
#: how old an empty socket folder must be to count as left behind (s)
STALE_S = 3600


def remove_dead_sockets(folder=None) -> list[str]:
    """Remove the socket folders that killed runs left in the temporary directory: those of this user
    whose socket is there and refuses a connection (its server is gone: a live one listens before its
    socket appears), and the empty ones older than STALE_S (a server killed while importing, which
    takes seconds).  A newer folder without its socket (a server still importing) is left alone."""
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


def start_server(workflow, src) -> Handle | None:
    """Start the run's job server (Snakemake's onstart; module docstring), or None when it is not used."""
    if os.environ.get(SWITCH_ENV) == "0" or not getattr(workflow, "local_exec", False):
        return None
    if os.environ.get(ALLOCATION_ENV) or not hasattr(socket, "send_fds") or not hasattr(os, "fork"):
        return None
    # --use-conda, --use-apptainer, --use-envmodules: each job runs in the software stack its rule names,
    # not in a fork of this interpreter
    if getattr(getattr(workflow, "deployment_settings", None), "deployment_method", None):
        return None
    dag = getattr(workflow, "dag", None)
    try:
        n = sum(1 for _ in dag.needrun_jobs())
    except Exception:
        n = 0
    if n < MIN_JOBS:
        return None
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
            f"from grainbreak.core.forkserver import serve; serve({path!r}, {os.getpid()})")
    proc = subprocess.Popen([sys.executable, "-c", code], stdin=subprocess.DEVNULL)
    os.environ[SOCKET_ENV] = path
    return Handle(proc, path, hand_over_first(src))
