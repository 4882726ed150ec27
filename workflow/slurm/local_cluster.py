#!/usr/bin/env python3
"""A one-node SLURM cluster on this Debian machine, for the tests and for trying the SLURM profile
(`workflow/profiles/slurm`) on a laptop.  Run as root:

    python3 workflow/slurm/local_cluster.py up       # install if missing, configure, start; prints SLURM_CONF
    eval "$(python3 workflow/slurm/local_cluster.py env)"   # SLURM_CONF for sinfo, sbatch, snakemake
    python3 workflow/slurm/local_cluster.py status
    python3 workflow/slurm/local_cluster.py down     # cancel its jobs, stop its daemons by PID
    python3 workflow/slurm/local_cluster.py install  # only the Debian packages (what .ci/run does as root)

`up` installs Debian's slurmctld, slurmd, slurm-client and munge with apt-get when a binary is missing
(apt-get update first; no service is started by the packages), writes a slurm.conf for this host (its
name, CPU count and memory; proctrack/linuxproc, task/none, select/cons_tres, no accounting,
MinJobAge >= 120 s so that `squeue` still reports finished jobs), and starts munged (as the munge user,
with a key and socket of its own), `slurmctld -D` and `slurmd -D` in the background.  Everything lives
in a private state directory (default /run/grainbreak-slurm; --state-dir or GRAINBREAK_SLURM_DIR):
slurm.conf, the daemons' PIDs, logs and spool.  Nothing under /etc is written; the SLURM commands find
the cluster through the environment variable SLURM_CONF=<state dir>/slurm.conf, and the daemons listen
on free ports chosen at start-up, so a system SLURM, if any, is left alone.

`down` cancels the cluster's jobs, stops the daemons by the PIDs it recorded (SIGTERM, then SIGKILL
after a grace period), and removes the PID files; a PID file whose process is gone, or is not the
daemon it names, is stale and just removed.  When the cluster cannot run (not root, not Debian/no
apt-get, a failed install, a daemon that does not start) it says why in one line and exits 2.
"""

from __future__ import annotations

import argparse
import json
import os
import pwd
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

PACKAGES = ("slurmctld", "slurmd", "slurm-client", "munge")
#: binary -> Debian package that ships it
BINARIES = {"slurmctld": "slurmctld", "slurmd": "slurmd", "sinfo": "slurm-client", "sbatch": "slurm-client",
            "squeue": "slurm-client", "scontrol": "slurm-client", "srun": "slurm-client", "munged": "munge"}
DAEMONS = ("munged", "slurmctld", "slurmd")  # started in this order, stopped in the reverse one
DEFAULT_STATE = os.environ.get("GRAINBREAK_SLURM_DIR", "/run/grainbreak-slurm")
#: where SLURM's commands look for slurm.conf when SLURM_CONF is unset and /etc/slurm/slurm.conf is absent
#: (the cache of a "configless" node).  The jobstep plugin drops SLURM_CONF from the environment of the
#: `srun` it runs inside each job, so the config must be found there too: a link to ours, ours alone.
RUN_CONF = Path("/run/slurm/conf/slurm.conf")
ETC_CONF = Path("/etc/slurm/slurm.conf")
PARTITION = "local"  # the partition workflow/profiles/slurm/config.yaml names (users change it there)
CLUSTER = "grainbreak"


class ClusterError(Exception):
    """One line for the user; exit code 2."""


def say(msg: str):
    print(f"local_cluster: {msg}", flush=True)


def which(name: str):
    return shutil.which(name, path=os.environ.get("PATH", "") + ":/usr/sbin:/sbin:/usr/bin")


# --- installation --------------------------------------------------------------------------------

def check_can_run():
    if not sys.platform.startswith("linux"):
        raise ClusterError(f"a local SLURM cluster needs Linux (this is {sys.platform})")
    if os.geteuid() != 0:
        raise ClusterError("must run as root (it installs Debian packages and starts the SLURM daemons); "
                           "try: sudo python3 workflow/slurm/local_cluster.py up")


def missing_binaries() -> list[str]:
    return sorted({pkg for b, pkg in BINARIES.items() if which(b) is None})


def install(timeout: float):
    """apt-get update + install of the packages that are missing; no service started meanwhile."""
    missing = missing_binaries()
    if not missing:
        return
    if which("apt-get") is None or not Path("/etc/debian_version").exists():
        raise ClusterError(f"missing {' '.join(missing)} and this is not a Debian system with apt-get: install "
                           "slurmctld, slurmd, slurm-client and munge with your package manager")
    # keep the packages' maintainer scripts from starting munge/slurm services of their own
    policy = Path("/usr/sbin/policy-rc.d")
    made_policy = not policy.exists()
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    try:
        if made_policy:
            policy.write_text("#!/bin/sh\n# written by grainbreak local_cluster.py during apt-get install\nexit 101\n")
            policy.chmod(0o755)
        say(f"installing {' '.join(PACKAGES)} (apt-get update, apt-get install)")
        t0 = time.monotonic()
        for cmd in (["apt-get", "update", "-q"],
                    ["apt-get", "install", "-y", "-q", "--no-install-recommends", *PACKAGES]):
            try:
                r = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout)
            except subprocess.TimeoutExpired:
                raise ClusterError(f"{' '.join(cmd)} did not finish in {timeout:.0f} s") from None
            if r.returncode != 0:
                last = (r.stderr.strip() or r.stdout.strip()).splitlines()[-1:] or [""]
                raise ClusterError(f"{' '.join(cmd)} failed (exit {r.returncode}): {last[0]}")
        say(f"installed in {time.monotonic() - t0:.1f} s")
    finally:
        if made_policy and policy.exists():
            policy.unlink()
    still = missing_binaries()
    if still:
        raise ClusterError(f"after apt-get install, still missing: {' '.join(still)}")


# --- state directory -----------------------------------------------------------------------------

class State:
    def __init__(self, root: str):
        self.root = Path(root).resolve()
        self.conf = self.root / "slurm.conf"
        self.pids = self.root / "pids"
        self.logs = self.root / "log"
        self.ctld = self.root / "ctld"
        self.spool = self.root / "spool"
        self.run = self.root / "run"
        self.munge = self.root / "munge"
        self.info = self.root / "cluster.json"

    def pidfile(self, daemon: str) -> Path:
        return self.pids / f"{daemon}.pid"

    def log(self, daemon: str) -> Path:
        if daemon == "munged":  # written by the munge user, in its own directory
            return self.munge / "munged.log"
        return self.logs / f"{daemon}.log"

    @property
    def munge_socket(self) -> Path:
        return self.munge / "munge.socket"


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def host_resources() -> dict:
    """This host's name, CPUs and memory as slurmd sees them (`slurmd -C`), else from the OS."""
    name = socket.gethostname().split(".")[0]
    cpus = os.cpu_count() or 1
    mem = None
    try:
        out = subprocess.run([which("slurmd") or "slurmd", "-C"], capture_output=True, text=True, timeout=30).stdout
        fields = dict(kv.split("=", 1) for kv in out.split() if "=" in kv)
        name, cpus, mem = fields.get("NodeName", name), int(fields.get("CPUs", cpus)), int(fields["RealMemory"])
    except (OSError, subprocess.SubprocessError, KeyError, ValueError):
        pass
    if mem is None:
        with open("/proc/meminfo") as fh:
            kb = next(int(line.split()[1]) for line in fh if line.startswith("MemTotal:"))
        mem = kb // 1024
    return {"node": name, "cpus": cpus, "real_memory_mb": max(1, mem - 256)}  # leave some for the OS


def write_conf(st: State, min_job_age: int) -> dict:
    host = host_resources()
    ports = {"slurmctld": free_port(), "slurmd": free_port()}
    while ports["slurmd"] == ports["slurmctld"]:
        ports["slurmd"] = free_port()
    plugstack = st.root / "plugstack.conf"
    plugstack.write_text("")  # no SPANK plugins (not the system's /etc/slurm/plugstack.conf)
    conf = f"""# A one-node SLURM cluster for grainbreak (workflow/slurm/local_cluster.py); not for production.
ClusterName={CLUSTER}
SlurmctldHost={host['node']}(127.0.0.1)
SlurmctldPort={ports['slurmctld']}
SlurmdPort={ports['slurmd']}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={st.munge_socket}
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
# squeue (the profile's status command) reports a finished job for MinJobAge seconds
MinJobAge={min_job_age}
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=60
PlugStackConfig={plugstack}
StateSaveLocation={st.ctld}
SlurmdSpoolDir={st.spool}
SlurmctldPidFile={st.run}/slurmctld.pid
SlurmdPidFile={st.run}/slurmd.pid
SlurmctldLogFile={st.log('slurmctld')}
SlurmdLogFile={st.log('slurmd')}
SlurmctldDebug=info
SlurmdDebug=info
NodeName={host['node']} NodeAddr=127.0.0.1 NodeHostname={host['node']} CPUs={host['cpus']} RealMemory={host['real_memory_mb']} State=UNKNOWN
PartitionName={PARTITION} Nodes={host['node']} Default=YES MaxTime=INFINITE State=UP
"""
    st.conf.write_text(conf)
    info = {**host, "ports": ports, "partition": PARTITION, "min_job_age_s": min_job_age, "slurm_conf": str(st.conf)}
    st.info.write_text(json.dumps(info, indent=1, sort_keys=True) + "\n")
    return info


# --- processes -----------------------------------------------------------------------------------

def cmdline(pid: int) -> list[str]:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace").split("\0")
    except OSError:
        return []


def link_client_conf(st: State):
    """/run/slurm/conf/slurm.conf -> our slurm.conf, so that srun inside a job (no SLURM_CONF) finds it."""
    if ETC_CONF.exists():
        raise ClusterError(f"{ETC_CONF} exists (a SLURM of this machine): SLURM commands inside a job would use it, "
                           "not this cluster's (the Snakemake jobstep plugin drops SLURM_CONF); use that cluster")
    if RUN_CONF.is_symlink() or RUN_CONF.exists():
        target = Path(os.readlink(RUN_CONF)) if RUN_CONF.is_symlink() else None
        if target != st.conf and target is not None and target.exists() and target.name == "slurm.conf" \
                and running_pid(State(str(target.parent)), "slurmctld"):  # up, not a stale PID file
            raise ClusterError(f"another local cluster is up ({target.parent}): "
                               f"python3 workflow/slurm/local_cluster.py down --state-dir {target.parent}")
        if target is None:
            raise ClusterError(f"{RUN_CONF} exists (a configless SLURM node's config): this machine has a SLURM "
                               "of its own; use that cluster")
        RUN_CONF.unlink()  # ours, or left by a cluster that is gone
    RUN_CONF.parent.mkdir(parents=True, exist_ok=True)
    RUN_CONF.symlink_to(st.conf)


def unlink_client_conf(st: State):
    if RUN_CONF.is_symlink() and Path(os.readlink(RUN_CONF)) == st.conf:
        RUN_CONF.unlink()
        for d in (RUN_CONF.parent, RUN_CONF.parent.parent):  # /run/slurm/conf, /run/slurm if empty now
            try:
                d.rmdir()
            except OSError:
                break


def running_pid(st: State, daemon: str):
    """The recorded PID of `daemon` if that process is alive and is ours (its command line names our
    slurm.conf, or munged our socket); otherwise None, and a stale PID file is removed."""
    f = st.pidfile(daemon)
    if not f.exists():
        return None
    try:
        pid = int(f.read_text().split()[0])
    except (ValueError, IndexError, OSError):
        pid = None
    if pid:
        args = cmdline(pid)
        mark = f"--socket={st.munge_socket}" if daemon == "munged" else str(st.conf)
        if args and Path(args[0]).name == daemon and mark in args:
            return pid
    f.unlink(missing_ok=True)
    return None


def start(st: State, daemon: str, args: list[str], user: str | None = None) -> int:
    st.logs.mkdir(parents=True, exist_ok=True)
    out = open(st.logs / f"{daemon}.out", "ab")
    kw = {}
    if user:
        pw = pwd.getpwnam(user)
        kw = {"user": pw.pw_uid, "group": pw.pw_gid, "extra_groups": []}
    env = dict(os.environ, SLURM_CONF=str(st.conf))
    proc = subprocess.Popen([which(daemon), *args], stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT,
                            start_new_session=True, close_fds=True, env=env, cwd=str(st.root), **kw)
    out.close()
    st.pidfile(daemon).write_text(f"{proc.pid}\n")
    time.sleep(0.2)
    if proc.poll() is not None:
        st.pidfile(daemon).unlink(missing_ok=True)
        raise ClusterError(f"{daemon} exited at start (code {proc.returncode}); see {st.logs / (daemon + '.out')} "
                           f"and {st.log(daemon)}")
    return proc.pid


def slurm_env(st: State) -> dict:
    return dict(os.environ, SLURM_CONF=str(st.conf))


def sl(st: State, *cmd, timeout=20.0):
    try:
        return subprocess.run(list(cmd), env=slurm_env(st), capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return subprocess.CompletedProcess(cmd, 124, "", f"{cmd[0]}: timed out after {timeout} s")
    except OSError as exc:
        return subprocess.CompletedProcess(cmd, 127, "", str(exc))


def wait_idle(st: State, node: str, timeout: float):
    t_end = time.monotonic() + timeout
    last = ""
    while time.monotonic() < t_end:
        for d in DAEMONS:
            if running_pid(st, d) is None:
                raise ClusterError(f"{d} stopped during start-up; see {st.log(d)} and {st.logs / (d + '.out')}")
        r = sl(st, "sinfo", "-h", "-n", node, "-o", "%T", timeout=10)
        last = (r.stdout.strip() or r.stderr.strip())
        if r.returncode == 0 and last.rstrip("*") == "idle":
            return
        time.sleep(0.3)
    raise ClusterError(f"node {node} not idle after {timeout:.0f} s (sinfo: {last!r}); see {st.log('slurmctld')}")


def up(st: State, min_job_age: int, install_timeout: float, check_srun: bool, start_timeout: float) -> dict:
    check_can_run()
    if min_job_age < 120:
        raise ClusterError(f"--min-job-age {min_job_age}: must be >= 120 s (squeue, the profile's status command, "
                           "must still see finished jobs)")
    alive = {d: running_pid(st, d) for d in DAEMONS}
    if all(alive.values()) and st.info.exists():
        say(f"already up ({', '.join(f'{d} {p}' for d, p in alive.items())}); SLURM_CONF={st.conf}")
        return json.loads(st.info.read_text())
    if any(alive.values()):  # half up: start from nothing
        down(st, quiet=True)
    install(install_timeout)
    try:
        t0 = time.monotonic()
        st.root.mkdir(parents=True, exist_ok=True)
        st.root.chmod(0o755)  # munged (user munge) must reach its own directory below
        for d in (st.ctld, st.spool, st.run, st.munge):  # a fresh cluster: no jobs or node state of a previous one
            shutil.rmtree(d, ignore_errors=True)
        for d in (st.pids, st.logs, st.ctld, st.spool, st.run):
            d.mkdir(parents=True, exist_ok=True)
        for d in DAEMONS:
            st.log(d).unlink(missing_ok=True)
        info = write_conf(st, min_job_age)
        link_client_conf(st)

        # munge: a key and a socket of this cluster's own, the daemon as the munge user
        try:
            pw = pwd.getpwnam("munge")
        except KeyError:
            raise ClusterError("no user 'munge' (the Debian package munge creates it): apt-get install munge") from None
        st.munge.mkdir()
        st.munge.chmod(0o755)  # munged: the socket directory must be searchable by all (the key file is 0600)
        os.chown(st.munge, pw.pw_uid, pw.pw_gid)
        key = st.munge / "munge.key"
        fd = os.open(key, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        os.write(fd, os.urandom(1024))
        os.close(fd)
        os.chown(key, pw.pw_uid, pw.pw_gid)
        start(st, "munged", ["--foreground", f"--socket={st.munge_socket}", f"--key-file={key}",
                             f"--pid-file={st.munge / 'munged.pid'}", f"--log-file={st.log('munged')}",
                             f"--seed-file={st.munge / 'munged.seed'}"], user="munge")
        t_sock = time.monotonic() + 10
        while not st.munge_socket.exists():
            if running_pid(st, "munged") is None or time.monotonic() > t_sock:
                raise ClusterError(f"munged did not come up; see {st.log('munged')} and {st.logs / 'munged.out'}")
            time.sleep(0.1)
        start(st, "slurmctld", ["-D", "-c", "-f", str(st.conf)])
        start(st, "slurmd", ["-D", "-c", "-f", str(st.conf), "-N", info["node"]])
        wait_idle(st, info["node"], start_timeout)
        if check_srun:
            r = sl(st, "srun", "-N1", "-n1", "-t", "1", "hostname", timeout=start_timeout)
            if r.returncode != 0:
                raise ClusterError(f"srun hostname failed ({(r.stderr.strip() or r.stdout.strip())[:300]}); "
                                   f"see {st.log('slurmd')}")
    except BaseException:
        down(st, quiet=True)  # leave nothing half-started behind
        raise
    say(f"up in {time.monotonic() - t0:.1f} s: node {info['node']} ({info['cpus']} CPUs, {info['real_memory_mb']} MB), "
        f"partition {PARTITION}, slurmctld port {info['ports']['slurmctld']}, PIDs "
        + ", ".join(f"{d} {running_pid(st, d)}" for d in DAEMONS))
    say(f"export SLURM_CONF={st.conf}")
    return info


def stop_pid(pid: int, grace: float):
    try:
        os.kill(pid, signal.SIGTERM)
    except ProcessLookupError:
        return
    t_end = time.monotonic() + grace
    while time.monotonic() < t_end:
        try:
            if os.waitpid(pid, os.WNOHANG)[0] == pid:  # our own child (tests start it from this process)
                return
        except ChildProcessError:
            pass
        if not Path(f"/proc/{pid}").exists() or _zombie(pid):
            return
        time.sleep(0.1)
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def _zombie(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] == "Z"
    except (OSError, IndexError):
        return True


def down(st: State, quiet: bool = False, grace: float = 10.0) -> int:
    check_can_run()
    pids = {d: running_pid(st, d) for d in DAEMONS}
    if pids["slurmctld"] and st.conf.exists():
        # the cluster's jobs first: with proctrack/linuxproc they would outlive slurmd
        sl(st, "scancel", "--full", "--state=PENDING", timeout=10)
        jobs = sl(st, "squeue", "-h", "-o", "%i", timeout=10).stdout.split()
        if jobs:
            sl(st, "scancel", "--full", *jobs, timeout=10)
            t_end = time.monotonic() + grace
            while time.monotonic() < t_end and sl(st, "squeue", "-h", "-o", "%i", "-t", "R,CG,S", timeout=10).stdout.strip():
                time.sleep(0.3)
        if pids["slurmd"]:  # any job process left (a step slurmstepd no longer tracks): by its PID
            out = sl(st, "scontrol", "listpids", timeout=10).stdout.split("\n")[1:]
            for line in out:
                parts = line.split()
                if parts and parts[0].isdigit():
                    stop_pid(int(parts[0]), 2.0)
    stopped = []
    for d in reversed(DAEMONS):
        if pids[d]:
            stop_pid(pids[d], grace)
            stopped.append(f"{d} {pids[d]}")
        st.pidfile(d).unlink(missing_ok=True)
    for f in ("slurmctld.pid", "slurmd.pid"):
        (st.run / f).unlink(missing_ok=True)
    (st.munge / "munged.pid").unlink(missing_ok=True)
    unlink_client_conf(st)
    if not quiet:
        say(f"stopped {', '.join(stopped)}" if stopped else f"nothing was running (state directory {st.root})")
    return 0


def status(st: State) -> int:
    pids = {d: running_pid(st, d) for d in DAEMONS}
    for d, p in pids.items():
        print(f"{d}: {'running, PID ' + str(p) if p else 'not running'}")
    if pids["slurmctld"]:
        r = sl(st, "sinfo", "-h", "-o", "%P %a %D %T %c %m", timeout=10)
        print("sinfo:", (r.stdout.strip() or r.stderr.strip()))
    print(f"SLURM_CONF={st.conf}")
    return 0 if all(pids.values()) else 1


class Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit code 2 (not argparse's usage block)
        self.exit(2, f"local_cluster: {message} (see --help)\n")


def main(argv=None) -> int:
    ap = Parser(prog="local_cluster.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("action", choices=("up", "down", "status", "env", "install"))
    ap.add_argument("--state-dir", default=DEFAULT_STATE, help=f"private state directory (default {DEFAULT_STATE})")
    ap.add_argument("--min-job-age", type=int, default=300,
                    help="MinJobAge in s: how long squeue still lists a finished job (>= 120; default 300)")
    ap.add_argument("--install-timeout", type=float, default=600.0, help="bound on each apt-get command (s)")
    ap.add_argument("--start-timeout", type=float, default=60.0, help="bound on the start-up (s)")
    ap.add_argument("--no-srun-check", action="store_true", help="skip the `srun hostname` check after start-up")
    a = ap.parse_args(argv)
    st = State(a.state_dir)
    try:
        if a.action == "up":
            up(st, a.min_job_age, a.install_timeout, not a.no_srun_check, a.start_timeout)
            return 0
        if a.action == "down":
            return down(st)
        if a.action == "install":
            check_can_run()
            install(a.install_timeout)
            say("slurmctld, slurmd, slurm-client and munge are installed")
            return 0
        if a.action == "status":
            return status(st)
        print(f"export SLURM_CONF={st.conf}")
        return 0
    except ClusterError as exc:
        sys.stderr.write(f"local_cluster: {exc}\n")
        return 2
    except KeyboardInterrupt:
        sys.stderr.write("local_cluster: interrupted\n")
        return 130
    except BrokenPipeError:  # output piped into e.g. `head`, which has stopped reading
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141


if __name__ == "__main__":
    sys.exit(main())
