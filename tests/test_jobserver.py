"""The job server (grainbreak.core.jobserver, forkserver, serverhooks): a job handed over to it runs in a fork that has the
caller's working directory, arguments, environment, umask and standard streams, and the caller ends
with the fork's exit status; a caller that dies takes its fork with it, and so does a server that dies;
without a server (or with it switched off) a job runs in its own process.  In the clean build most
jobs ran in forks, and a build without the server gives the same bytes (tests/test_reliability.py,
whose second build runs with GRAINBREAK_JOB_SERVER=0)."""

from __future__ import annotations

import ast
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import pytest

from grainbreak.core import jobserver, serverhooks
from grainbreak.core.jobs import TRACE_ENV

REPO = Path(__file__).resolve().parent.parent
SRC = REPO / "src"

JOB = f"""
import json, os, signal, sys, time
sys.path.insert(0, {str(SRC)!r})
from grainbreak.core import jobserver
jobserver.delegate(int(os.environ.get("PROBE_THREADS", "1")))
mode = sys.argv[1]
umask = os.umask(0); os.umask(umask)
print(json.dumps({{"forked": jobserver.forked(), "pid": os.getpid(), "cwd": os.getcwd(), "argv": sys.argv,
                  "probe": os.environ.get("PROBE"), "umask": umask, "caller": jobserver.caller(),
                  "own_start": jobserver.process_started(),
                  "stdin": sys.stdin.read() if mode == "stdin" else None}}))
sys.stdout.flush()
sys.stderr.write("to stderr\\n")
if mode == "exit3":
    sys.exit(3)
if mode == "raise":
    raise ValueError("boom")
if mode == "killed":
    os.kill(os.getpid(), signal.SIGKILL)
if mode == "sleep":
    with open(sys.argv[2], "w") as fh:
        fh.write(str(os.getpid()))
    time.sleep(120)
"""


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:  # a zombie is not alive
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _wait(cond, timeout=20.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if cond():
            return True
        time.sleep(0.02)
    return False


def _start_server(tmp_path, run_args="preload=('json',)", path_first=(), server_args="", env=None):
    """A job server at tmp_path/s/socket, child of this process, started with
    Server(path, parent<server_args>).run(<run_args>) and with `path_first` before the checkout's src on
    its sys.path (env: its environment); once its socket is there."""
    folder = tmp_path / "s"
    folder.mkdir()
    path = folder / "socket"
    code = (f"import os, sys; sys.path[:0] = {[str(SRC), *map(str, path_first)]!r}; "
            "from grainbreak.core.forkserver import Server; "
            f"Server({str(path)!r}, os.getppid(){server_args}).run({run_args})")
    proc = subprocess.Popen([sys.executable, "-c", code], env=env)
    assert _wait(path.exists), "the server's socket did not appear"
    return SimpleNamespace(proc=proc, path=path, folder=folder)


@pytest.fixture()
def server(tmp_path):
    """A job server (preloading only json, to be quick) at tmp_path/s/socket, child of this process."""
    srv = _start_server(tmp_path)
    proc = srv.proc
    yield srv
    if proc.poll() is None:
        proc.terminate()
        proc.wait(timeout=10)


def _job(tmp_path, server, *args, extra=None, **kw):
    script = tmp_path / "job.py"
    script.write_text(JOB)
    work = tmp_path / "work"
    work.mkdir(exist_ok=True)
    env = {**os.environ, "PROBE": "probe-value", **(extra or {})}
    if server is not None:
        env[jobserver.SOCKET_ENV] = str(server.path)
    return [sys.executable, str(script), *args], dict(cwd=work, env=env, **kw)


def _run(tmp_path, server, *args, extra=None, input="", umask=0o022):
    cmd, kw = _job(tmp_path, server, *args, extra=extra)
    r = subprocess.run(cmd, capture_output=True, text=True, input=input, timeout=60,
                       preexec_fn=lambda: os.umask(umask), **kw)
    out = json.loads(r.stdout.splitlines()[0]) if r.stdout.strip() else None
    return r, out


def test_a_job_runs_in_a_fork_with_the_callers_state(tmp_path, server):
    r, out = _run(tmp_path, server, "stdin", "x y", input="line from stdin", umask=0o027)
    assert r.returncode == 0, r.stderr
    assert out["forked"] is True
    assert out["pid"] != os.getpid()
    assert out["cwd"] == str(tmp_path / "work")
    assert out["argv"] == [str(tmp_path / "job.py"), "stdin", "x y"]
    assert out["probe"] == "probe-value"
    assert out["umask"] == 0o027  # the caller's, not the server's
    assert out["stdin"] == "line from stdin"
    assert r.stderr == "to stderr\n"
    assert server.proc.poll() is None  # the server goes on
    # the job's record (grainbreak.core.jobs) spans the waiting process too: its start and its CPU time
    assert out["caller"]["started"] <= out["own_start"] and out["caller"]["cpu_s"] > 0
    assert out["caller"]["before_preamble"] is True  # this probe never imports Snakemake


@pytest.mark.parametrize("mode, code, stderr", [
    ("exit3", 3, "to stderr\n"),
    ("raise", 1, "ValueError: boom"),
    ("killed", -signal.SIGKILL, "to stderr\n"),
])
def test_the_callers_exit_status_is_the_forks(tmp_path, server, mode, code, stderr):
    r, out = _run(tmp_path, server, mode)
    assert out["forked"] is True
    assert r.returncode == code, r.stderr
    assert stderr in r.stderr
    if mode == "raise":
        assert "Traceback" in r.stderr  # as Python reports an exception at the top level


def _sleeping_job(tmp_path, server):
    """A handed-over job that sleeps: (the waiting process, the fork's pid)."""
    pidfile = tmp_path / "pid"
    cmd, kw = _job(tmp_path, server, "sleep", str(pidfile))
    caller = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)
    assert _wait(pidfile.exists)
    fork = int(pidfile.read_text())
    assert fork != caller.pid and _alive(fork)
    return caller, fork


def test_sigterm_to_the_caller_reaches_the_fork(tmp_path, server):
    caller, fork = _sleeping_job(tmp_path, server)
    caller.send_signal(signal.SIGTERM)
    assert caller.wait(timeout=20) == -signal.SIGTERM
    assert _wait(lambda: not _alive(fork))


def test_a_caller_that_dies_takes_its_fork_with_it(tmp_path, server):
    caller, fork = _sleeping_job(tmp_path, server)
    caller.kill()
    caller.wait(timeout=20)
    assert _wait(lambda: not _alive(fork)), "the fork outlived the process that waited for it"
    assert server.proc.poll() is None


def test_a_server_that_dies_fails_its_callers_with_one_line(tmp_path, server):
    caller, fork = _sleeping_job(tmp_path, server)
    server.proc.kill()
    server.proc.wait(timeout=20)
    _, err = caller.communicate(timeout=30)
    assert caller.returncode == 1
    assert err.strip().splitlines()[-1].startswith("grainbreak: job server: lost the job's process"), err
    assert "Traceback" not in err
    assert _wait(lambda: not _alive(fork)), "the fork outlived its server"


def test_a_stopped_server_removes_its_socket_and_kills_nothing_else(tmp_path, server):
    r, out = _run(tmp_path, server, "plain")
    assert r.returncode == 0 and out["forked"] is True
    server.proc.terminate()
    assert server.proc.wait(timeout=20) == 0
    assert not server.path.exists() and not server.folder.exists()


@pytest.mark.parametrize("extra", [
    {},  # no server
    {jobserver.SWITCH_ENV: "0"},
    {"PROBE_THREADS": "2"},  # a job of two threads
    {"SLURM_JOB_ID": "12345"},  # a job inside a SLURM allocation
], ids=["no-server", "switched-off", "two-threads", "slurm-job"])
def test_otherwise_the_job_runs_in_its_own_process(tmp_path, server, extra):
    srv = None if not extra else server
    cmd, kw = _job(tmp_path, srv, "plain", extra=extra)
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)
    out, err = proc.communicate(timeout=60)
    info = json.loads(out.splitlines()[0])
    assert proc.returncode == 0, err
    assert info["forked"] is False and info["pid"] == proc.pid
    assert info["caller"] == {"started": None, "cpu_s": 0.0, "before_preamble": False}


def test_a_server_that_is_not_there_is_not_waited_for(tmp_path):
    """No socket at the path (a server not started yet, or gone): the job runs by itself at once."""
    r, out = _run(tmp_path, SimpleNamespace(path=tmp_path / "absent" / "socket"), "plain")
    assert r.returncode == 0 and out["forked"] is False


SLOW = "import time; time.sleep({s})\n"
# what a job that probes the server's imports prints: was it forked, and which of the slow modules it had
PROBE_MODULES = f"""import json, sys
sys.path.insert(0, {str(SRC)!r})
from grainbreak.core import jobserver
jobserver.delegate(1)
print(json.dumps({{"forked": jobserver.forked(), "first": "slow_first" in sys.modules,
                  "later": "slow_later" in sys.modules}}))
"""


def test_a_job_that_comes_while_the_server_imports_waits_for_its_first_modules(tmp_path):
    """The socket is there before the imports: a job that connects meanwhile waits until the first
    PRELOAD_FIRST modules are imported and is forked with them; the later modules are imported between
    jobs, so a job after that has them too."""
    mods = tmp_path / "mods"
    mods.mkdir()
    (mods / "slow_first.py").write_text(SLOW.format(s=1.0))
    (mods / "slow_later.py").write_text(SLOW.format(s=1.0))
    srv = _start_server(tmp_path, "preload=('json', 'slow_first', 'slow_later'), first=2", path_first=[mods])
    proc, path, folder = srv.proc, srv.path, srv.folder
    try:
        script = tmp_path / "probe.py"
        script.write_text(PROBE_MODULES)
        env = {**os.environ, jobserver.SOCKET_ENV: str(path)}
        t0 = time.monotonic()
        early = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, env=env, timeout=60)
        waited = time.monotonic() - t0
        assert early.returncode == 0, early.stderr
        got = json.loads(early.stdout)
        assert got["forked"] is True and got["first"] is True
        assert waited > 0.3  # it came during slow_first's second and waited for it
        assert got["later"] is False  # forked as soon as the first modules were there, not after the rest
        assert _wait(lambda: json.loads(subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                                                       env=env, timeout=60).stdout)["later"], timeout=30)
    finally:
        proc.terminate()
        proc.wait(timeout=10)
    assert proc.returncode == 0 and not folder.exists()


def test_a_server_started_early_holds_the_rest_of_its_imports_until_told(tmp_path):
    """hold_rest (serverhooks.start_early): after its first modules the server imports no more until a
    REST request (serverhooks.tell_rest, from onstart) says import -- and never, if it says skip: its
    record then lists the first modules only."""
    mods = tmp_path / "mods"
    mods.mkdir()
    (mods / "slow_later.py").write_text(SLOW.format(s=0.2))
    script = tmp_path / "probe.py"
    script.write_text(PROBE_MODULES)
    for told in ("import", "skip"):
        base = tmp_path / told
        base.mkdir()
        trace = base / "trace"
        srv = _start_server(base, "preload=('json', 'slow_later'), first=1", path_first=[mods],
                            server_args=", 0, True", env={**os.environ, TRACE_ENV: str(trace)})
        env = {**os.environ, jobserver.SOCKET_ENV: str(srv.path)}

        def probe():
            r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, env=env, timeout=60)
            assert r.returncode == 0, r.stderr
            return json.loads(r.stdout)

        try:
            assert probe()["forked"] is True
            time.sleep(1.0)  # ample time for a 0.2 s import, were it not held
            assert probe()["later"] is False
            assert serverhooks.tell_rest(str(srv.path), told == "import")
            if told == "import":
                assert _wait(lambda: probe()["later"], timeout=30)
            else:
                time.sleep(1.0)
                assert probe()["later"] is False
        finally:
            srv.proc.terminate()
            srv.proc.wait(timeout=10)
        (record,) = (trace / jobserver.JOB_SERVER_DIR).glob("*.json")
        assert json.loads(record.read_text())["preload"] == (["json", "slow_later"] if told == "import" else ["json"])
    assert not serverhooks.tell_rest(str(tmp_path / "none" / "socket"), True, timeout=0.2)  # no server there


def test_an_early_server_is_adopted_by_a_run_for_a_server_and_stopped_by_any_other(monkeypatch):
    """start_early (the workflow, while it is read) starts a server no job is sent to; onstart's
    start_server adopts it (same process, SOCKET_ENV now set) when the run is a local one of
    EARLY_MIN_JOBS jobs or more, fewer than MIN_JOBS, and stops it when not; it tells an adopted one to
    import the rest of PRELOAD for a run of MIN_JOBS jobs or more only."""
    monkeypatch.delenv(jobserver.SOCKET_ENV, raising=False)
    monkeypatch.delenv(jobserver.ALLOCATION_ENV, raising=False)
    monkeypatch.delenv(jobserver.SWITCH_ENV, raising=False)
    none = SimpleNamespace(deployment_method=frozenset())
    told, tell = [], serverhooks.tell_rest
    monkeypatch.setattr(serverhooks, "tell_rest", lambda path, importing: told.append((path, importing)) or tell(path, importing))
    early = serverhooks.start_early(str(SRC), argv=[])
    assert early is not None and jobserver.SOCKET_ENV not in os.environ
    handle = serverhooks.start_server(SimpleNamespace(local_exec=True, dag=_Dag(30), deployment_settings=none),
                                     str(SRC), early=early)
    try:
        assert handle.proc is early.proc and os.environ[jobserver.SOCKET_ENV] == early.path
        assert told == [(early.path, True)]  # a run of MIN_JOBS jobs or more: the rest of PRELOAD imported
        assert _wait(lambda: os.path.exists(handle.path), timeout=120)
    finally:
        handle.stop()
    assert handle.proc.returncode == 0 and not os.path.exists(os.path.dirname(handle.path))
    # one that has ended (killed) is not adopted: what it left is removed and another server starts
    early = serverhooks.start_early(str(SRC), argv=[])
    early.proc.kill()
    early.proc.wait(timeout=10)
    handle = serverhooks.start_server(SimpleNamespace(local_exec=True, dag=_Dag(30), deployment_settings=none),
                                      str(SRC), early=early)
    try:
        assert handle.proc is not early.proc and os.environ[jobserver.SOCKET_ENV] == handle.path != early.path
        assert not os.path.exists(os.path.dirname(early.path))
    finally:
        handle.stop()
    # a run of fewer than MIN_JOBS jobs adopts a server started early (its imports are made): an edit
    early = serverhooks.start_early(str(SRC), argv=[])
    handle = serverhooks.start_server(SimpleNamespace(local_exec=True, dag=_Dag(serverhooks.EARLY_MIN_JOBS),
                                                      deployment_settings=none), str(SRC), early=early)
    try:
        assert handle is not None and handle.proc is early.proc and os.environ[jobserver.SOCKET_ENV] == early.path
        assert told[-1] == (early.path, False)  # fewer than MIN_JOBS: it imports no more than it has
    finally:
        handle.stop()
    for workflow in (SimpleNamespace(local_exec=True, dag=_Dag(serverhooks.EARLY_MIN_JOBS - 1), deployment_settings=none),
                     SimpleNamespace(local_exec=False, dag=_Dag(30), deployment_settings=none)):
        early = serverhooks.start_early(str(SRC), argv=[])
        assert serverhooks.start_server(workflow, str(SRC), early=early) is None
        assert early.proc.returncode is not None and jobserver.SOCKET_ENV not in os.environ
        assert _wait(lambda: not os.path.exists(os.path.dirname(early.path)))


def test_a_server_stopped_while_it_imports_stops_at_once(tmp_path):
    """SIGTERM while the server imports (a no-op's early server when Snakemake ends, a run's at its end)
    ends the import under way: the server does not first finish a module that takes 30 s, and it
    removes its socket as when stopped between jobs."""
    mods = tmp_path / "mods"
    mods.mkdir()
    (mods / "slow_first.py").write_text(SLOW.format(s=30.0))
    srv = _start_server(tmp_path, "preload=('json', 'slow_first'), first=2", path_first=[mods])
    time.sleep(0.5)  # inside slow_first's import
    t0 = time.monotonic()
    srv.proc.terminate()
    srv.proc.wait(timeout=20)
    assert time.monotonic() - t0 < 10
    assert srv.proc.returncode == 0 and not srv.folder.exists()


def test_an_early_server_that_no_run_adopts_ends_by_itself(tmp_path):
    """A server started early for a run that never reached onstart (a dry run, --no-hooks, an API caller
    that goes on) ends after its time without a job, and removes its socket."""
    folder = tmp_path / "s"
    folder.mkdir()
    code = (f"import os, sys; sys.path.insert(0, {str(SRC)!r}); from grainbreak.core.forkserver import serve; "
            f"serve({str(folder / 'socket')!r}, os.getppid(), 0.5)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    assert not folder.exists()


def test_a_server_ends_with_the_snakemake_that_started_it_even_killed(tmp_path):
    """The server asks the kernel for SIGTERM when its parent dies (PR_SET_PDEATHSIG; its loop also checks
    its parent): a Snakemake killed with SIGKILL leaves no server and no socket."""
    code = (f"import os, sys, time; sys.path.insert(0, {str(SRC)!r}); from grainbreak.core import serverhooks; "
            "h = serverhooks.start_early(sys.argv[1], argv=[]); print(h.proc.pid, h.path, flush=True); time.sleep(60)")
    env = {k: v for k, v in os.environ.items() if k not in (jobserver.SWITCH_ENV, jobserver.ALLOCATION_ENV)}
    parent = subprocess.Popen([sys.executable, "-c", code, str(SRC)], stdout=subprocess.PIPE, text=True,
                              env={**env, "TMPDIR": str(tmp_path)})
    pid, path = parent.stdout.readline().split()
    assert _wait(lambda: os.path.exists(path), timeout=60)
    parent.kill()
    parent.wait(timeout=10)
    assert _wait(lambda: not _alive(int(pid)), timeout=30), "the server outlived its parent"
    assert _wait(lambda: not os.path.exists(os.path.dirname(path)))


@pytest.mark.parametrize("argv, none", [
    (["-j2"], False), (["-j2", "results/figures/fig6.pdf"], False), (["--cores", "2", "-p", "-F"], False),
    (["--config", "n=1"], False), (["-j2", "-n"], True), (["-np"], True), (["-pn", "-j2"], True),
    (["--dry-run"], True), (["--dryrun"], True), (["--lint"], True), (["--dag"], True), (["--rulegraph"], True),
    (["--summary"], True), (["--report=r.html"], True), (["--unlock"], True), (["--no-hooks"], True),
])
def test_no_early_server_for_a_command_that_runs_no_job(argv, none):
    assert serverhooks.runs_no_jobs(argv) is none


def test_a_dry_run_of_a_cold_build_leaves_no_server_behind(tmp_path):
    """A fresh copy (no derivation artefact) would start a server while the workflow is read; a dry run
    starts none (its -n is seen), and one it did start would end with it: no process, no socket folder."""
    from repo_copy import copy_repo, snakemake

    work = copy_repo(tmp_path / "repo")
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    r = snakemake(work, "-j2", "-n", env={"TMPDIR": str(tmp)})
    assert r.returncode == 0, r.output[-3000:]
    assert _wait(lambda: not list(tmp.glob(serverhooks.PREFIX + "*")), timeout=30), list(tmp.iterdir())


# what a job's preamble records: the process it ran in, whether that was a fork, sys.path as it found it
PREAMBLE = """import json, os, sys
from grainbreak.core import jobserver
print(json.dumps({"pid": os.getpid(), "forked": jobserver.forked(), "path": sys.path,
                  "caller": jobserver.caller()}))
"""


class _Script:
    """What snakemake.script.PythonScript.write_script reads of its job."""

    def __init__(self, threads, source="print('the rule script')\n"):
        self.threads, self.source = threads, source


@pytest.mark.parametrize("threads", [1, 2])
def test_the_wrapped_writer_puts_the_hand_over_first_for_a_one_thread_job_only_and_is_undone(threads):
    import io

    from snakemake.script import PythonScript

    def written():
        fd = io.BytesIO()
        PythonScript.write_script(_Script(threads), "#preamble\n", fd)
        return fd.getvalue().decode()

    before = written()
    assert before == "#preamble\nprint('the rule script')\n"
    restore = serverhooks.hand_over_first(str(SRC))
    assert restore is not None, "Snakemake's script writer is not the one hand_over_first wraps"
    try:
        during = written()
    finally:
        restore()
    assert during == (serverhooks.first_line(str(SRC)) if threads == 1 else "") + before
    assert written() == before  # undone


def test_a_forked_jobs_benchmark_samples_at_snakemakes_long_interval_and_no_other_job_does(tmp_path):
    """The sampler of a job whose script got the hand-over line (its process runs that script, in the
    thread that wrote it) is on Snakemake's long interval from its first sample; a job of two threads, a
    process that runs another script, a sampler made in another thread, and every job once the wrap is
    undone keep the short one."""
    import io
    import threading

    from snakemake.benchmark import BenchmarkRecord, BenchmarkTimer
    from snakemake.script import PythonScript

    class Fd(io.BytesIO):
        name = ""

    def job(threads, runs_it=True, elsewhere=False):
        fd = Fd()
        fd.name = str(tmp_path / f"tmp{threads}{runs_it}{elsewhere}.rule.py")
        PythonScript.write_script(_Script(threads), "#preamble\n", fd)
        proc = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(30)",
                                 fd.name if runs_it else str(tmp_path / "another.py")])
        timers = []
        try:
            make = lambda: timers.append(BenchmarkTimer(proc.pid, BenchmarkRecord()))  # noqa: E731
            if elsewhere:
                t = threading.Thread(target=make)
                t.start()
                t.join()
            else:
                make()
        finally:
            proc.kill()
            proc.wait()
        timer = timers[0]
        return "long" if timer._times_called + 1 > timer._interval else "short"  # as start() then schedules

    assert job(1) == "short"  # Snakemake's own sampler
    restore = serverhooks.hand_over_first(str(SRC))
    assert restore is not None
    try:
        seen = (job(1), job(2), job(1, runs_it=False), job(1, elsewhere=True), job(1))
    finally:
        restore()
    assert seen == ("long", "short", "short", "short", "long")
    assert job(1) == "short"  # undone


def test_the_first_line_hands_the_job_over_before_the_preamble_and_leaves_sys_path_as_it_was(tmp_path, server):
    """The waiting process runs only the line; the fork runs the line again (doing nothing), then the
    preamble and the script, with the sys.path the preamble would have seen in a process of its own."""
    script = tmp_path / "job.py"
    script.write_text(serverhooks.first_line(str(SRC)) + PREAMBLE)
    env = {k: v for k, v in os.environ.items() if k != jobserver.SOCKET_ENV}
    env["PYTHONPATH"] = str(SRC)  # the preamble's own import of grainbreak, in both processes
    alone = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, env=env, timeout=60)
    handed = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, env={**env, jobserver.SOCKET_ENV: str(server.path)})
    out, err = handed.communicate(timeout=60)
    assert alone.returncode == 0 and handed.returncode == 0, (alone.stderr, err)
    a, h = json.loads(alone.stdout), json.loads(out)
    assert a["forked"] is False and a["caller"]["before_preamble"] is False
    assert h["forked"] is True and h["pid"] != handed.pid  # the preamble ran in the fork only
    assert h["caller"]["before_preamble"] is True
    assert h["path"] == a["path"]


class _Dag:
    def __init__(self, n):
        self.n = n

    def needrun_jobs(self):
        return iter(range(self.n))


@pytest.mark.parametrize("local, n, switch, started, deployment", [
    (True, jobserver.MIN_JOBS, None, True, frozenset()),
    (True, jobserver.MIN_JOBS - 1, None, False, frozenset()),
    (False, 30, None, False, frozenset()),  # a cluster executor
    (True, 30, "0", False, frozenset()),
    (True, 30, None, False, frozenset({"conda"})),  # --use-conda: each job in its rule's environment
])
def test_the_workflow_starts_a_server_only_for_a_local_run_of_several_jobs(monkeypatch, local, n, switch, started,
                                                                           deployment):
    monkeypatch.delenv(jobserver.SOCKET_ENV, raising=False)
    monkeypatch.delenv(jobserver.ALLOCATION_ENV, raising=False)
    if switch is None:
        monkeypatch.delenv(jobserver.SWITCH_ENV, raising=False)
    else:
        monkeypatch.setenv(jobserver.SWITCH_ENV, switch)
    workflow = SimpleNamespace(local_exec=local, dag=_Dag(n),
                               deployment_settings=SimpleNamespace(deployment_method=deployment))
    handle = serverhooks.start_server(workflow, str(SRC))
    if not started:
        assert handle is None and jobserver.SOCKET_ENV not in os.environ
        return
    try:
        assert os.environ[jobserver.SOCKET_ENV] == handle.path
        assert _wait(lambda: os.path.exists(handle.path), timeout=120), "the server never became ready"
    finally:
        handle.stop()
    assert handle.proc.returncode == 0
    assert jobserver.SOCKET_ENV not in os.environ
    assert not os.path.exists(os.path.dirname(handle.path))


def _before_start(script: Path) -> list[str]:
    """The modules a rule script imports before it calls start(snakemake)."""
    names = []
    for node in ast.parse(script.read_text()).body:
        if "start(snakemake)" in ast.unparse(node):
            return names
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            names.append(node.module)
    raise AssertionError(f"{script.name} never calls start(snakemake)")


def test_every_rule_script_is_handed_over_before_its_imports():
    """What a script imports before start() is imported by the waiting process as well as by the fork."""
    import re

    scripts = sorted({REPO / "workflow" / "scripts" / m for smk in (REPO / "workflow" / "rules").glob("*.smk")
                      for m in re.findall(r'"\.\./scripts/(\w+\.py)"', smk.read_text())})
    assert len(scripts) >= 20
    for script in scripts:
        assert set(_before_start(script)) <= {"sys", "time", "grainbreak.core.jobs"}, script.name


@pytest.mark.slow
def test_in_the_clean_build_most_jobs_ran_in_forks(clean_build):
    work, _ = clean_build
    records = [json.loads(p.read_text()) for p in (work / ".trace").glob("*.json")]
    forked = sorted(r["job"] for r in records if r["forked"])
    servers = [json.loads(p.read_text()) for p in (work / ".trace" / jobserver.JOB_SERVER_DIR).glob("*.json")]
    assert len(servers) == 1 and servers[0]["job"] == jobserver.JOB_SERVER_RECORD
    assert servers[0]["forks"] == len(forked)
    assert len(forked) >= len(records) // 2, (forked, len(records))
    # a cold build starts the server while the workflow is read (start_early): the first jobs, the
    # derivation and the printed closed form, are forked too
    assert {"derive", "printed_closed_form"} <= set(forked), forked
    # the others were handed over by the line Snakemake wrote before its preamble (hand_over_first), but
    # for a job whose line came just before the server was ready (its start() handed it over)
    early = [r["job"] for r in records if r["forked"] and r["before_preamble"]]
    assert len(early) >= len(forked) - 2, sorted(set(forked) - set(early))


def test_a_socket_that_cannot_be_made_is_one_line_and_no_server(tmp_path, monkeypatch, capfd):
    """No traceback when the server cannot listen (a folder that is gone) or the temporary directory's
    path is too long for a socket's address: the jobs then run in their own processes."""
    code = (f"import os, sys; sys.path.insert(0, {str(SRC)!r}); from grainbreak.core.forkserver import Server; "
            f"Server({str(tmp_path / 'gone' / 'socket')!r}, os.getppid()).run(preload=())")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "Traceback" not in r.stderr
    assert r.stderr.strip().startswith("grainbreak: job server: cannot listen at "), r.stderr
    deep = tmp_path / ("d" * 120)
    deep.mkdir()
    monkeypatch.setenv("TMPDIR", str(deep))
    monkeypatch.delenv(jobserver.SWITCH_ENV, raising=False)
    monkeypatch.delenv(jobserver.ALLOCATION_ENV, raising=False)
    monkeypatch.setattr("tempfile.tempdir", None)  # read TMPDIR again
    capfd.readouterr()
    assert serverhooks.start_server(SimpleNamespace(local_exec=True, dag=_Dag(30)), str(SRC)) is None
    assert list(deep.iterdir()) == [] and jobserver.SOCKET_ENV not in os.environ
    err = capfd.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("grainbreak: job server: the temporary folder's path is too long"), err


def test_two_replies_that_arrive_together_are_read_as_two():
    """A job that ends at once: "started" and "exit" can reach the waiting process in one read."""
    import socket

    a, b = socket.socketpair()
    a.sendall(b"started 123\nexit 0\n")
    a.close()
    reader = b.makefile("rb")
    assert jobserver._readline(reader) == "started 123"
    assert jobserver._readline(reader) == "exit 0"
    assert jobserver._readline(reader) is None  # the server closed the connection
    b.close()


def test_the_socket_folders_of_killed_runs_are_removed_and_no_other(tmp_path, server):
    """A folder whose socket refuses (its server was SIGKILLed) goes, and so does an empty one older than
    STALE_S; a live server's, a new one still without its socket, and anything else stay."""
    import socket as sk

    def folder(name, with_socket):
        d = tmp_path / f"{serverhooks.PREFIX}{name}"
        d.mkdir()
        if with_socket:  # a socket bound, then its listener gone: what SIGKILL leaves
            s = sk.socket(sk.AF_UNIX, sk.SOCK_STREAM)
            s.bind(str(d / "socket"))
            s.close()
        return d

    dead, starting, old = folder("dead", True), folder("starting", False), folder("killed-importing", False)
    os.utime(old, (time.time() - serverhooks.STALE_S - 60,) * 2)
    live = tmp_path / f"{serverhooks.PREFIX}live"
    live.mkdir()
    (live / "socket").symlink_to(server.path)  # answers: a live server
    other = tmp_path / "unrelated"
    other.mkdir()
    assert sorted(serverhooks.remove_dead_sockets(str(tmp_path))) == sorted([str(dead), str(old)])
    assert not dead.exists() and not old.exists()
    assert starting.exists() and live.exists() and other.exists()
    r, out = _run(tmp_path, server, "plain")  # the live server still serves
    assert r.returncode == 0 and out["forked"] is True


SYMPY_CACHE_JOB = f"""
import os, sys
sys.path.insert(0, {str(SRC)!r})
from grainbreak.core import jobs, jobserver
if sys.argv[1] == "sympy-first":
    import sympy
if sys.argv[1] == "start":  # what every job script does first
    import types
    jobs.start(types.SimpleNamespace(log=[os.path.join(os.path.dirname(sys.argv[0]), "log.txt")], params={{}}, output=[]))
else:
    jobs.size_sympy_cache()
    jobserver.delegate(1)
import sympy.core.cache
print(sympy.core.cache.SYMPY_CACHE_SIZE, os.environ.get("SYMPY_CACHE_SIZE"), jobserver.forked())
"""


def _sympy_cache(tmp_path, how, env):
    """(sympy's cache size, SYMPY_CACHE_SIZE in the environment, forked) as the probe job saw them."""
    script = tmp_path / "job.py"
    script.write_text(SYMPY_CACHE_JOB)
    r = subprocess.run([sys.executable, str(script), how], capture_output=True, text=True, timeout=120, env=env)
    assert r.returncode == 0, r.stderr
    return tuple(r.stdout.split("\n")[0].split())


def _without_size(**extra):
    return {**{k: v for k, v in os.environ.items() if k not in ("SYMPY_CACHE_SIZE", jobserver.SOCKET_ENV)},
            **extra}


def test_a_job_gives_sympy_the_jobs_cache_size_before_it_is_imported(tmp_path):
    from grainbreak.core.jobs import SYMPY_CACHE

    size = SYMPY_CACHE["SYMPY_CACHE_SIZE"]
    # a job in its own process: sympy imported after the call has the job's size; jobs.start() makes it
    assert _sympy_cache(tmp_path, "plain", _without_size()) == (size, size, "False")
    assert _sympy_cache(tmp_path, "start", _without_size()) == (size, size, "False")
    # a value of the environment is kept
    assert _sympy_cache(tmp_path, "plain", _without_size(SYMPY_CACHE_SIZE="321")) == ("321", "321", "False")
    # sympy imported already: too late, nothing set (sympy's own default)
    own, env, _ = _sympy_cache(tmp_path, "sympy-first", _without_size())
    assert own != size and env == "None"


def test_the_server_imports_sympy_with_the_jobs_cache_size_and_its_forks_have_it(tmp_path):
    folder = tmp_path / "s"
    folder.mkdir()
    path = folder / "socket"
    base = {k: v for k, v in os.environ.items() if k != "SYMPY_CACHE_SIZE"}
    code = (f"import os, sys; sys.path.insert(0, {str(SRC)!r}); from grainbreak.core.forkserver import Server; "
            f"Server({str(path)!r}, os.getppid()).run(preload=('sympy',), first=1)")
    proc = subprocess.Popen([sys.executable, "-c", code], env=base)
    try:
        assert _wait(path.exists), "the server's socket did not appear"
        script = tmp_path / "job.py"
        script.write_text(SYMPY_CACHE_JOB)
        # the caller's own environment sets another size: the fork has sympy as the server imported it
        r = subprocess.run([sys.executable, str(script), "plain"], capture_output=True, text=True, timeout=120,
                           env={**base, jobserver.SOCKET_ENV: str(path), "SYMPY_CACHE_SIZE": "321"})
        assert r.returncode == 0, r.stderr
        from grainbreak.core.jobs import SYMPY_CACHE

        assert r.stdout.split("\n")[0] == f"{SYMPY_CACHE['SYMPY_CACHE_SIZE']} 321 True"
    finally:
        proc.terminate()
        proc.wait(timeout=10)


# what a job prints about its grainbreak module: the server's compiled code served, and the module as it is
PROBE_CODE = f"""import json, sys
sys.path.insert(0, {str(SRC)!r})
from grainbreak.core import jobserver
jobserver.delegate(1)
import importlib.machinery
served = getattr(importlib.machinery.SourceFileLoader.source_to_code, "cache", None)
import grainbreak.model.geometry as geometry
print(json.dumps({{"forked": jobserver.forked(), "hits": served.hits if served else None,
                  "file": geometry.__file__, "disc_count": len(geometry.DISC_CENTRES)}}))
"""


def test_a_forked_job_runs_the_servers_compiled_sources_which_are_what_it_would_compile(tmp_path, server):
    """Between jobs the server compiles grainbreak's sources (codecache.CodeCache); a job forked after
    that imports its grainbreak modules from those code objects instead of compiling them again -- and
    each is what a compile of the same file gives, byte for byte in marshal's form (version 2: no
    back-references, the file name included)."""
    import marshal

    from grainbreak.core.forkserver import CodeCache

    script = tmp_path / "probe.py"
    script.write_text(PROBE_CODE)
    env = {**os.environ, jobserver.SOCKET_ENV: str(server.path), "PYTHONDONTWRITEBYTECODE": "1"}

    def probe():
        r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, env=env, timeout=60)
        assert r.returncode == 0, r.stderr
        return json.loads(r.stdout)

    assert _wait(lambda: (probe()["hits"] or 0) > 0, timeout=30), "no job got the server's compiled sources"
    got = probe()
    assert got["forked"] is True and got["file"] == str(SRC / "grainbreak" / "model" / "geometry.py")
    import grainbreak.model.geometry as geometry

    assert got["disc_count"] == len(geometry.DISC_CENTRES) == 6
    cache = CodeCache()
    assert cache.precompile(SRC / "grainbreak") > 50
    for path, (data, code) in cache.codes.items():
        assert marshal.dumps(code, 2) == marshal.dumps(compile(data, path, "exec", dont_inherit=True), 2), path


def test_the_code_cache_serves_the_same_file_only_and_is_undone(tmp_path):
    """The kept code object for the same path and bytes; an edited file, another path or another
    optimization level compiled as before; the loader given back as it was."""
    import importlib.machinery
    import importlib.util

    from grainbreak.core.forkserver import CodeCache

    class Loader(importlib.machinery.SourceFileLoader):
        pass

    pkg = tmp_path / "pkg"
    pkg.mkdir()
    mod = pkg / "m.py"
    mod.write_text("VALUE = 1\n")
    cache = CodeCache()
    assert cache.precompile(pkg) == 1 and cache.precompile(pkg) == 0  # kept: not compiled again

    def load():
        spec = importlib.util.spec_from_file_location("m_probe", str(mod), loader=Loader("m_probe", str(mod)))
        m = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(m)
        return m

    undo = cache.install(Loader)
    try:
        assert load().VALUE == 1 and cache.hits == 1
        mod.write_text("VALUE = 2\n")  # edited after it was compiled: compiled from the file
        assert load().VALUE == 2 and cache.hits == 1
        data = mod.read_bytes()
        assert cache.precompile(pkg) == 1 and load().VALUE == 2 and cache.hits == 2
        loader = Loader("m_probe", str(mod))
        loader.source_to_code(data, str(mod), _optimize=2)  # another level: not served
        loader.source_to_code(data, str(tmp_path / "elsewhere.py"))  # another path: not served
        assert cache.hits == 2
    finally:
        undo()
    assert "source_to_code" not in Loader.__dict__
    assert load().VALUE == 2 and cache.hits == 2


PROBE_DOCS = f"""import json, sys
sys.path.insert(0, {str(SRC)!r})
from grainbreak.core import jobserver
jobserver.delegate(1)
preloaded = "matplotlib.lines" in sys.modules
from matplotlib.lines import Line2D
print(json.dumps({{"forked": jobserver.forked(), "preloaded": preloaded, "doc": Line2D.set.__doc__}}))
"""


def test_the_server_imports_matplotlib_as_a_job_does_without_property_lists(tmp_path):
    """The server's matplotlib, which its forks start with, has the property lists of its docstrings left
    out, as a job's own import does (grainbreak.outputs.mpl); the server's own process is no job."""
    from grainbreak.core.jobs import NO_PROPERTY_LIST

    srv = _start_server(tmp_path, "preload=('json', 'matplotlib', 'matplotlib.pyplot'), first=3")
    proc, path = srv.proc, srv.path
    try:
        script = tmp_path / "probe.py"
        script.write_text(PROBE_DOCS)
        env = {**os.environ, jobserver.SOCKET_ENV: str(path)}
        r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, env=env, timeout=60)
        assert r.returncode == 0, r.stderr
        got = json.loads(r.stdout)
        assert got["forked"] is True and got["preloaded"] is True
        assert NO_PROPERTY_LIST in got["doc"] and "linewidth" not in got["doc"].split(NO_PROPERTY_LIST)[-1]
    finally:
        proc.terminate()
        proc.wait(timeout=10)
