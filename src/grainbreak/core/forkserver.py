"""The job server's own side (grainbreak.core.jobserver says what it is for and how a run uses it):
the process that listens on its socket, imports PRELOAD once, compiles grainbreak's sources once
(grainbreak.core.codecache.CodeCache, re-exported here) and forks each job it is handed.  The
workflow's side, which starts, adopts and stops it, is grainbreak.core.serverhooks.

Limits: Linux (fork, SCM_RIGHTS, prctl); one thread, so that no lock is held at a fork.
"""

from __future__ import annotations

import contextlib
import functools
import gc
import importlib
import json
import os
import selectors
import signal
import socket
import struct
import sys
import time

from .codecache import CodeCache
from .jobs import TRACE_ENV, no_property_lists, size_sympy_cache
from .jobserver import (HEADER, JOB_SERVER_DIR, JOB_SERVER_RECORD, ONE_THREAD, PRELOAD, PRELOAD_FIRST, REST, line,
                        mark_forked)

__all__ = ["CODE", "CodeCache", "Server", "serve"]

def _pdeathsig(sig=signal.SIGKILL):
    """Have the kernel send this process `sig` when its parent dies (Linux; else nothing)."""
    with contextlib.suppress(Exception):
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(1, int(sig))  # PR_SET_PDEATHSIG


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
    # them against the rule's code inputs): this module and its CodeCache's are the server's, not the job's
    sys.modules.pop(__name__, None)
    sys.modules.pop(CodeCache.__module__, None)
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


def _mathtext_parser():
    """matplotlib builds its mathtext grammar (pyparsing) on a process's first math text -- the first
    tick label of a log axis, 10^k -- and keeps it for the process (MathTextParser._parser): 0.1-0.15 s
    of CPU in each job that draws one (forks measured beside a server that had built it and one that had
    not). Built here once, the forks start with it."""
    from matplotlib.mathtext import MathTextParser

    MathTextParser("path").parse("$x$")


#: what the server does right after importing a module of PRELOAD, so that its forks start with it done
WARM_UPS = {"matplotlib.mathtext": _mathtext_parser}
#: what it does before importing one: matplotlib as a job imports it, without the property lists of its
#: docstrings (grainbreak.outputs.mpl)
BEFORE = {"matplotlib": no_property_lists}


#: the server's CodeCache (its forks inherit it, and what it has kept by then)
CODE = CodeCache()


def _precompile_grainbreak():
    """The server's step that compiles the grainbreak package it runs (CodeCache)."""
    import grainbreak

    for folder in grainbreak.__path__:
        CODE.precompile(folder)


class _Stopped(SystemExit):
    """SIGTERM while the server imports (its preload, its precompile): the server exits now, not after
    the import (not an error: what passes `except Exception` in the import machinery and ours)."""


class Server:
    """The server's loop: accept a job, fork it, report its exit status; one thread, no locks held at
    a fork (the loop forks between its own steps)."""

    def __init__(self, path, parent, unadopted_after=0, hold_rest=False):
        self.path, self.parent, self.unadopted_after = path, parent, unadopted_after
        self.hold_rest = hold_rest  # the rest of PRELOAD waits for a REST request (serverhooks.start_early)
        self.steps, self.held = [], []  # what it does between jobs; the imports it holds until told
        self.imported = []  # the modules of PRELOAD it has imported (its record)
        self.jobs = {}  # pid -> connection
        self.stopping = False
        self.importing = False  # in _preload or _precompile: SIGTERM ends them at once
        self.t0 = time.perf_counter()
        self.forks = 0

    def _stop(self, sig, frame):
        self.stopping = True
        if self.importing:  # a stop does not wait for the import under way (_Stopped ends it)
            raise _Stopped

    def _preload(self, names):
        with self._importing():
            self._import(names)
        # what is loaded now is left out of the forks' garbage collections (and so is not copied into
        # each of them by the collector's touching it): Python's advice for a server that forks
        gc.collect()
        gc.freeze()

    @contextlib.contextmanager
    def _importing(self):
        if self.stopping:
            raise _Stopped
        self.importing = True
        try:
            yield
        finally:
            self.importing = False

    def _import(self, names):
        for name in names:
            try:
                if name in BEFORE and name not in sys.modules:
                    BEFORE[name]()
                importlib.import_module(name)
                if name in WARM_UPS:
                    WARM_UPS[name]()
                self.imported.append(name)
            except Exception as exc:  # a library missing here is imported by the job that needs it
                line(f"could not preload {name}: {exc}")

    def _precompile(self):
        try:
            with self._importing():
                _precompile_grainbreak()
        except Exception as exc:  # nothing kept: each job compiles its modules, as without it
            line(f"could not compile grainbreak's sources ahead: {exc}")
        gc.collect()
        gc.freeze()

    def run(self, preload=PRELOAD, first=PRELOAD_FIRST):
        """Listen, import preload[:first], then serve; the rest of preload is imported between jobs, one
        module at a time, whenever no job waits (a job forked before that imports what it needs) -- with
        hold_rest, once a REST request says so, and never if it says skip."""
        os.environ.update(ONE_THREAD)
        size_sympy_cache()  # before PRELOAD imports sympy: the forks' cache (grainbreak.core.jobs)
        signal.signal(signal.SIGTERM, self._stop)
        # Ctrl-C reaches the whole process group: the jobs take it as they would without a server, and
        # Snakemake, which then stops the server (onerror) once they are done
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        _pdeathsig(signal.SIGTERM)  # Snakemake gone (even by SIGKILL): stop as if it had stopped us
        ready = self.path + ".new"
        listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            listener.bind(ready)
            listener.listen(64)
            # the socket appears before the imports: a job that connects meanwhile waits for them
            os.rename(ready, self.path)
        except OSError as exc:  # no socket: every job runs by itself
            line(f"cannot listen at {self.path}: {exc.strerror or exc}; the jobs run in their own processes")
            listener.close()
            return
        try:
            self._serve(listener, list(preload[:first]), list(preload[first:]))
        except _Stopped:  # stopped while it imported: it ends as when stopped between jobs
            pass
        finally:
            for pid in list(self.jobs):
                with contextlib.suppress(OSError):
                    os.kill(pid, signal.SIGKILL)
            with contextlib.suppress(OSError):
                os.unlink(self.path)
            with contextlib.suppress(OSError):
                os.rmdir(os.path.dirname(self.path))
            self._record()

    def _serve(self, listener, first, later):
        CODE.install()
        self._preload(first)
        # between jobs: grainbreak's sources compiled (CodeCache), then the rest of PRELOAD (held until a
        # REST request says what to do with it, when the server was started early)
        rest = [functools.partial(self._preload, [name]) for name in later]
        self.steps = [self._precompile] + ([] if self.hold_rest else rest)
        self.held = rest if self.hold_rest else []
        wake_r, wake_w = os.pipe()
        os.set_blocking(wake_w, False)
        os.set_blocking(wake_r, False)
        signal.set_wakeup_fd(wake_w)
        signal.signal(signal.SIGCHLD, lambda s, f: None)
        sel = selectors.DefaultSelector()
        sel.register(listener, selectors.EVENT_READ, "accept")
        sel.register(wake_r, selectors.EVENT_READ, "wake")
        while not self.stopping and os.getppid() == self.parent:
            if self.unadopted_after and not self.forks and time.perf_counter() - self.t0 > self.unadopted_after:
                return  # started early for a run that never came (serverhooks.start_early)
            events = sel.select(timeout=0 if self.steps else 1.0)
            if self.steps and not events:  # no job waits: the next step
                self.steps.pop(0)()
                continue
            for key, _ in events:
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
        if not fds and isinstance(request, dict) and REST in request:  # what to do with the rest of PRELOAD
            if request[REST] == "import":
                self.steps += self.held
            self.held = []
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
                json.dump({"job": JOB_SERVER_RECORD, "preload": self.imported, "forks": self.forks,
                           "wall_s": round(time.perf_counter() - self.t0, 3),
                           "cpu_s": round(t.user + t.system, 3)}, fh, indent=1, sort_keys=True)


def serve(path, parent, unadopted_after=0, hold_rest=False):
    """The server's program (started by grainbreak.core.serverhooks): listen at `path`, preload, fork
    jobs until SIGTERM or until its parent (Snakemake) is gone -- or, unadopted_after > 0, until that
    many seconds have passed without a job; hold_rest: the rest of PRELOAD waits for a REST request."""
    Server(path, parent, unadopted_after, hold_rest).run()
