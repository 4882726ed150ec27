"""The SLURM profile against a real (one-node) SLURM cluster (issue #16).

`workflow/slurm/local_cluster.py up` brings up slurmctld, slurmd and munged on this machine (installing
Debian's packages when missing); the full default target, with one more study of several chunks, is
built from nothing in a copy of the repository through `--workflow-profile workflow/profiles/slurm`.
While it runs, one study-chunk job is cancelled with `scancel`.  Asserted:

* every job but the local `all` went through SLURM: each submission Snakemake reports is a SLURM job that
  `squeue --states=all` lists, named by the run's id, with the rule in its comment, COMPLETED (but the
  cancelled one), and its SLURM log is that job's own Snakemake run of the rule;
* the cancelled job is CANCELLED in SLURM, and Snakemake submits it again (profile `retries: 1`);
* the build's results/manifest.json is byte-identical to that of a local build of the same config
  (the session's clean build plus the extra study, built locally).

The cluster is torn down (daemons stopped by PID) even when the test fails; each subprocess has a
timeout, so a hang fails the test.  Needs root on Debian (apt-get) and the SLURM executor plugin
(environment-slurm.lock); skipped otherwise, with the reason (a missing plugin fails under .ci/run).
Deselect locally with `-m "not slurm"`.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from repo_copy import REPO, clone_build, copy_repo, env_for, snakemake

pytestmark = [pytest.mark.slurm, pytest.mark.slow]

SCRIPT = REPO / "workflow/slurm/local_cluster.py"
BUILD_TIMEOUT = 900  # s; the SLURM build takes 2-4 min on 2 cores
#: one more study, on the event-driven route, in 4 chunks (= 4 SLURM jobs), beside alpha_beta_map's 2
OVERLAY = """\
studies:
  slurm_chunks:
    base: fig5
    vary: {beta: {log: [0.5, 4.0, 40]}}
    route: events
    chunks: 4
"""
CANCEL_RULE, CANCEL_STUDY = "study_chunk", "slurm_chunks"


def _skip_reason():
    if importlib.util.find_spec("snakemake_executor_plugin_slurm") is None:
        reason = "the SLURM executor plugin is not installed: pip install -r environment-slurm.lock"
        if os.environ.get("GRAINBREAK_CI"):  # .ci/run installs it: missing there is a failure
            pytest.fail(reason)
        return reason
    if not sys.platform.startswith("linux"):
        return "a local SLURM cluster needs Linux"
    if os.geteuid() != 0:
        return "needs root (workflow/slurm/local_cluster.py installs Debian packages and starts SLURM daemons)"
    if not shutil.which("slurmctld") and not (shutil.which("apt-get") and Path("/etc/debian_version").exists()):
        return "SLURM is not installed and this is not Debian with apt-get"
    return None


def run(cmd, *, env=None, timeout=60, cwd=None):
    return subprocess.run(cmd, env=env, cwd=cwd, capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    reason = _skip_reason()
    if reason:
        pytest.skip(reason)
    state = Path(f"/run/grainbreak-slurm-test-{os.getpid()}")
    up = [sys.executable, str(SCRIPT), "up", "--state-dir", str(state), "--min-job-age", "3600"]
    down = [sys.executable, str(SCRIPT), "down", "--state-dir", str(state)]
    try:
        r = run(up, timeout=900)  # apt-get install on a fresh machine included
        assert r.returncode == 0, f"local cluster did not come up: {r.stdout}{r.stderr}"
        env = dict(os.environ, SLURM_CONF=str(state / "slurm.conf"))
        info = json.loads((state / "cluster.json").read_text())
        yield {"state": state, "env": env, "info": info, "up_output": r.stdout}
    finally:
        d = run(down, timeout=120)
        # keep the daemons' logs for a look after the test (pytest's tmp dir), then remove the state
        if (state / "log").is_dir():
            shutil.copytree(state / "log", tmp_path_factory.mktemp("slurm_logs"), dirs_exist_ok=True)
        shutil.rmtree(state, ignore_errors=True)
        assert d.returncode == 0, d.stdout + d.stderr


def write_overlay(work: Path) -> Path:
    path = work / "slurm_overlay.yaml"
    path.write_text(OVERLAY)
    return path


@pytest.fixture(scope="module")
def local_reference(clean_build, tmp_path_factory):
    """The same config built locally: a copy of the session's clean build, plus the extra study."""
    work = clone_build(clean_build[0], tmp_path_factory.mktemp("slurm_local_ref"))
    overlay = write_overlay(work)
    r = snakemake(work, "-j2", "--configfile", str(overlay), timeout=600)
    assert r.returncode == 0, r.output[-5000:]
    return work


class Build:
    """`snakemake --workflow-profile workflow/profiles/slurm ...` in the background, its output kept."""

    def __init__(self, work: Path, env: dict, *args):
        self.lines: list[str] = []
        full_env = {**env_for(work), "SLURM_CONF": env["SLURM_CONF"]}
        self.proc = subprocess.Popen([sys.executable, "-m", "snakemake", *args], cwd=work, env=full_env,
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     start_new_session=True)
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.proc.stdout:
            self.lines.append(line)

    def wait(self, timeout):
        try:
            rc = self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, 9)  # the build's own process group, started above
            self.proc.wait(30)
            raise AssertionError(f"the SLURM build did not finish in {timeout} s:\n{self.output[-5000:]}")
        self.reader.join(10)
        return rc

    @property
    def output(self):
        return "".join(self.lines)


def squeue_all(env) -> dict[str, dict]:
    """SLURM's own record of the jobs (MinJobAge of the test cluster: 1 h): id -> name, state, comment."""
    r = run(["squeue", "--states=all", "-h", "-o", "%i|%j|%T|%k"], env=env, timeout=30)
    assert r.returncode == 0, r.stderr
    jobs = {}
    for line in r.stdout.splitlines():
        jid, name, state, comment = line.split("|", 3)
        jobs[jid.strip()] = {"name": name.strip(), "state": state.strip(), "comment": comment.strip()}
    return jobs


def cancel_one_running_chunk(env, work: Path, build: Build, result: dict, timeout=600):
    """scancel a job of CANCEL_RULE for CANCEL_STUDY once its own Snakemake has started the rule (its
    SLURM log says so), i.e. while the chunk is being computed."""
    t_end = time.monotonic() + timeout
    while time.monotonic() < t_end and build.proc.poll() is None:
        for jid, job in squeue_all(env).items():
            if job["state"] == "RUNNING" and job["comment"].startswith(f"rule_{CANCEL_RULE}_wildcards_") \
                    and CANCEL_STUDY in job["comment"]:
                logs = list((work / ".snakemake/slurm_logs").glob(f"rule_{CANCEL_RULE}/*/{jid}.log"))
                if logs and f"rule {CANCEL_RULE}:" in logs[0].read_text(errors="replace"):
                    r = run(["scancel", jid], env=env, timeout=30)
                    result.update(jobid=jid, comment=job["comment"], rc=r.returncode, err=r.stderr,
                                  at=time.monotonic())
                    return
        time.sleep(0.2)


@pytest.fixture(scope="module")
def slurm_build(cluster, tmp_path_factory):
    work = copy_repo(tmp_path_factory.mktemp("slurm_build"))
    overlay = write_overlay(work)
    t0 = time.monotonic()
    build = Build(work, cluster["env"], "--workflow-profile", "workflow/profiles/slurm", "--configfile", str(overlay),
                  "--slurm-keep-successful-logs")  # the profile as it is, but keep every job's SLURM log
    cancelled: dict = {}
    canceller = threading.Thread(target=cancel_one_running_chunk, args=(cluster["env"], work, build, cancelled),
                                 daemon=True)
    canceller.start()
    rc = build.wait(BUILD_TIMEOUT)
    canceller.join(30)
    wall = time.monotonic() - t0
    return {"work": work, "rc": rc, "output": build.output, "cancelled": cancelled, "wall_s": wall,
            "squeue": squeue_all(cluster["env"])}


def submissions(output: str) -> list[tuple[str, str]]:
    """(rule, SLURM job id) of each submission Snakemake reports."""
    return re.findall(r"has been submitted with SLURM jobid (\d+) \(log: \S*/slurm_logs/rule_(\w+)/", output)


def job_stats(output: str) -> dict[str, int]:
    lines = output.splitlines()
    i = next(n for n, line in enumerate(lines) if line.strip() == "Job stats:")
    stats = {}
    for line in lines[i + 3:]:
        parts = line.split()
        if len(parts) != 2 or not parts[1].isdigit() or parts[0] == "total":
            break
        stats[parts[0]] = int(parts[1])
    return stats


def test_the_cluster_is_up(cluster):
    r = run(["sinfo", "-h", "-o", "%P %a %T %c"], env=cluster["env"], timeout=30)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split()[:2] == [f"{cluster['info']['partition']}*", "up"], r.stdout
    r = run(["srun", "-N1", "-n1", "-t", "1", "hostname"], env=cluster["env"], timeout=60)
    assert r.returncode == 0 and r.stdout.strip(), r.stdout + r.stderr
    profile = (REPO / "workflow/profiles/slurm/config.yaml").read_text()
    assert f'slurm_partition: "{cluster["info"]["partition"]}"' in profile


def test_every_job_went_through_slurm(slurm_build):
    b = slurm_build
    assert b["rc"] == 0, b["output"][-6000:]
    out = b["output"]
    stats = job_stats(out)
    expected = {rule: n for rule, n in stats.items() if rule != "all"}
    assert stats.get("study_chunk") == 6, stats  # alpha_beta_map: 2 chunks, slurm_chunks: 4
    # the only job Snakemake ran itself is the target rule `all` (it runs nothing)
    assert set(re.findall(r"^\s*localrule (\w+):", out, re.M)) == {"all"}, out[-3000:]
    subs = submissions(out)
    per_rule: dict[str, int] = {}
    for _, rule in subs:
        per_rule[rule] = per_rule.get(rule, 0) + 1
    retried = dict(expected, **{CANCEL_RULE: expected[CANCEL_RULE] + 1})
    assert per_rule == retried, (per_rule, expected)
    run_id = re.search(r"SLURM run ID: (\S+)", out).group(1)
    squeue = b["squeue"]
    cancelled = b["cancelled"].get("jobid")
    for jid, rule in subs:
        job = squeue.get(jid)
        assert job is not None, f"SLURM has no job {jid} ({rule})"
        assert job["name"] == run_id, job
        assert job["comment"] == f"rule_{rule}" or job["comment"].startswith(f"rule_{rule}_wildcards_"), job
        assert job["state"] == ("CANCELLED" if jid == cancelled else "COMPLETED"), (jid, rule, job)
        log = next((b["work"] / ".snakemake/slurm_logs").glob(f"rule_{rule}/**/{jid}.log")).read_text(errors="replace")
        # SLURM's log of the job: the rule as submitted (`rule X:`), then as run inside the allocation by
        # the Snakemake that srun started there with the slurm-jobstep executor (`localrule X:`; the
        # cancelled job: srun's step, terminated)
        inside = "srun:" in log if jid == cancelled else re.search(rf"^localrule {rule}:", log, re.M)
        assert re.search(rf"^rule {rule}:", log, re.M) and inside, (jid, rule, log[-2000:])
    assert len({jid for jid, _ in subs}) == len(subs)
    print(f"\nSLURM build: {len(subs)} SLURM jobs for {sum(expected.values())} Snakemake jobs (+1 retry of the cancelled "
          f"one) in {b['wall_s']:.0f} s wall; squeue states: "
          f"{sorted({j['state'] for jid, j in squeue.items() if j['name'] == run_id})}")


def test_a_cancelled_job_is_retried(slurm_build):
    b = slurm_build
    c = b["cancelled"]
    assert c.get("jobid"), "no running study-chunk job was caught to cancel"
    assert c["rc"] == 0, c
    jid = c["jobid"]
    assert b["squeue"][jid]["state"] == "CANCELLED", b["squeue"][jid]
    out = b["output"]
    assert re.search(rf"SLURM-job '{jid}' failed, SLURM status is: 'CANCELLED'", out), out[-5000:]
    assert "Trying to restart job" in out, out[-5000:]
    # the same chunk ran again as a new SLURM job, which completed
    again = [j for j, job in b["squeue"].items() if job["comment"] == c["comment"] and j != jid]
    assert len(again) == 1 and b["squeue"][again[0]]["state"] == "COMPLETED", (c, again)
    assert b["rc"] == 0
    print(f"\ncancelled SLURM job {jid} ({c['comment']}) while it ran; retried as job {again[0]}, COMPLETED")


def test_slurm_build_equals_the_local_build(slurm_build, local_reference):
    b = slurm_build
    assert b["rc"] == 0, b["output"][-5000:]
    got = json.loads((b["work"] / "results/manifest.json").read_text())
    want = json.loads((local_reference / "results/manifest.json").read_text())
    assert "studies/slurm_chunks/chunks/3.json" in got["artefacts"]
    assert got["artefacts"] == want["artefacts"]
    assert got["not_reproducible"] == want["not_reproducible"]
    assert (b["work"] / "results/manifest.json").read_bytes() == (local_reference / "results/manifest.json").read_bytes()
    # and the SLURM build is complete: nothing left to do for a local run of the same config
    r = snakemake(b["work"], "-j2", "-n", "--configfile", str(b["work"] / "slurm_overlay.yaml"), timeout=300)
    assert r.returncode == 0 and "Nothing to be done" in r.output, r.output[-3000:]
    print(f"\nmanifest of the SLURM build = manifest of the local build: {len(got['artefacts'])} artefacts "
          f"byte-identical, {len(got['not_reproducible'])} timing files listed without hash")
