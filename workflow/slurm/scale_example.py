#!/usr/bin/env python3
"""The scale example (issue #16): a study of >= 10^5 points on the event-driven route, in >= 8 chunks,
run once serially and once through SLURM, in a fresh copy of this checkout.  Writes
results/benchmarks/studies/scale_example.json (a timing file, a named exception of the manifest):
the wall time of each run, each chunk's wall time, CPU time and max RSS (Snakemake's `benchmark:` of
rule study_chunk), each SLURM job's run time as squeue reports it, and the speed-up.

    python3 workflow/slurm/local_cluster.py up && eval "$(python3 workflow/slurm/local_cluster.py env)"
    python workflow/slurm/scale_example.py                 # config/scale_example.yaml; ~5 min on 2 cores

Run it with the venv's python (snakemake and the SLURM plugin from environment-slurm.lock) where `sinfo` reaches
a cluster.  On a real cluster, give --workdir on the shared file system (the default is a temporary
directory) and set the partition in workflow/profiles/slurm/config.yaml.  The serial run is the local
executor with --cores 1: the same jobs, one at a time, on one core.  Bad input or no cluster: one line,
exit code 2.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import importlib.util
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]
REPORT = "results/benchmarks/studies/scale_example.json"


class Refused(Exception):
    pass


def say(msg):
    print(f"scale_example: {msg}", flush=True)


def copy_checkout(dest: Path):
    """The tracked and untracked-not-ignored files of this checkout (no results/, no .snakemake/)."""
    out = subprocess.run(["git", "-C", str(REPO), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                         capture_output=True, timeout=60)
    if out.returncode != 0:
        raise Refused(f"{REPO} is not a git checkout (git ls-files failed)")
    for rel in sorted({f.decode() for f in out.stdout.split(b"\0") if f}):
        src = REPO / rel
        if rel.startswith("results/") or not (src.exists() or src.is_symlink()):
            continue
        (dest / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(src, dest / rel, follow_symlinks=False)


def smk(work: Path, args: list[str], timeout: float, log: Path):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(work / "src"), env.get("PYTHONPATH")]))
    t0 = time.monotonic()
    try:
        r = subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=work, env=env, capture_output=True,
                           text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        raise Refused(f"snakemake {' '.join(args)} did not finish in {timeout:.0f} s") from None
    wall = time.monotonic() - t0
    log.write_text(r.stdout + r.stderr)
    if r.returncode != 0:
        raise Refused(f"snakemake {' '.join(args)} failed (exit {r.returncode}); its output: {log}")
    return wall, r.stdout + r.stderr


def usage(work: Path, study: str, n: int) -> tuple[list[dict], dict]:
    """The usage records the study's jobs write (results/benchmarks/studies/<study>/chunk_<i>.json and
    merge.json: the job process's wall time from its start, CPU time and peak RSS from getrusage)."""
    base = work / f"results/benchmarks/studies/{study}"
    chunks = [{"chunk": i, **json.loads((base / f"chunk_{i}.json").read_text())} for i in range(n)]
    return chunks, json.loads((base / "merge.json").read_text())


def digest(work: Path, study: str) -> dict:
    return {f: hashlib.sha256((work / f"results/studies/{study}/{f}").read_bytes()).hexdigest()
            for f in ("data.csv", "summary.json")}


def squeue_times(job_ids: list[str]) -> dict[str, dict]:
    """Each SLURM job's comment and run time as squeue reports it (no accounting needed; the job must be
    younger than MinJobAge)."""
    r = subprocess.run(["squeue", "--states=all", "-h", "-o", "%i|%T|%k|%M|%S|%e", "-j", ",".join(job_ids)],
                       capture_output=True, text=True, timeout=60)
    out = {}
    for line in r.stdout.splitlines():
        jid, state, comment, used, start, end = line.split("|")
        out[jid.strip()] = {"state": state, "rule": comment, "run_time": used, "start": start, "end": end}
    return out


def hms(s: str) -> float | None:
    """squeue's %M ([days-]hours:minutes:seconds or minutes:seconds) -> s"""
    try:
        days, _, rest = s.rpartition("-")
        parts = [int(p) for p in rest.split(":")]
        while len(parts) < 3:
            parts.insert(0, 0)
        return (int(days) if days else 0) * 86400 + parts[0] * 3600 + parts[1] * 60 + parts[2]
    except ValueError:
        return None


def summary(rows, key):
    vals = [r[key] for r in rows if r.get(key) is not None]  # squeue forgets a job after MinJobAge
    if not vals:
        return None
    return {"min": min(vals), "mean": round(sum(vals) / len(vals), 3), "max": max(vals)}


def main(argv=None) -> int:
    class Parser(argparse.ArgumentParser):
        def error(self, message):
            self.exit(2, f"scale_example: {message} (see --help)\n")

    ap = Parser(prog="scale_example.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("--configfile", default="config/scale_example.yaml",
                    help="a config overlay with one study (default config/scale_example.yaml)")
    ap.add_argument("--workdir", help="where to copy the checkout and build (default: a temporary directory)")
    ap.add_argument("--keep", action="store_true", help="keep the working copy")
    ap.add_argument("--timeout", type=float, default=3600.0, help="bound on each snakemake run (s)")
    ap.add_argument("--report", default=str(REPO / REPORT), help=f"the report (default {REPORT})")
    a = ap.parse_args(argv)
    try:
        cfg_path = (REPO / a.configfile) if not Path(a.configfile).is_absolute() else Path(a.configfile)
        try:
            overlay = yaml.safe_load(cfg_path.read_text())
        except (OSError, yaml.YAMLError) as exc:
            raise Refused(f"--configfile {a.configfile}: cannot read it as YAML ({type(exc).__name__})") from None
        studies = (overlay or {}).get("studies") if isinstance(overlay, dict) else None
        if not isinstance(studies, dict) or len(studies) != 1:
            raise Refused(f"--configfile {a.configfile}: must define exactly one study under studies:")
        (study, spec), = studies.items()
        chunks = spec.get("chunks", 1) if isinstance(spec, dict) else None
        if not isinstance(chunks, int) or isinstance(chunks, bool) or chunks < 2:
            raise Refused(f"--configfile {a.configfile}: studies.{study}.chunks must be a whole number >= 2")
        if importlib.util.find_spec("snakemake_executor_plugin_slurm") is None:
            raise Refused("the SLURM executor plugin is not installed in this Python "
                          f"({sys.executable}): pip install -r environment-slurm.lock")
        try:
            si = subprocess.run(["sinfo", "-h", "-o", "%P|%c|%m|%D|%T"], capture_output=True, text=True, timeout=30)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise Refused(f"no SLURM cluster reachable (sinfo: {exc}); start the local one: "
                          "python3 workflow/slurm/local_cluster.py up") from None
        if si.returncode != 0:
            raise Refused(f"no SLURM cluster reachable (sinfo: {si.stderr.strip()[:200]}); start the local one: "
                          "python3 workflow/slurm/local_cluster.py up and export SLURM_CONF")
        cluster = [dict(zip(("partition", "cpus", "memory_mb", "nodes", "state"), line.split("|")))
                   for line in si.stdout.splitlines()]

        work = Path(a.workdir) if a.workdir else Path(tempfile.mkdtemp(prefix="grainbreak-scale."))
        if a.workdir:
            if work.exists() and any(work.iterdir()):
                raise Refused(f"--workdir {work}: must be empty or new")
            work.mkdir(parents=True, exist_ok=True)
        logs = work / "scale_logs"
        try:
            copy_checkout(work)
            shutil.copy2(cfg_path, work / "scale_overlay.yaml")
            logs.mkdir()
            targets = [f"results/studies/{study}/summary.json", f"results/studies/{study}/figure.pdf"]
            over = ["--configfile", "scale_overlay.yaml"]  # after the targets (it takes several values)
            say(f"working copy {work}; study {study}: {chunks} chunks")
            setup_s, _ = smk(work, ["--cores", "2", "results/derivation/closed_form.py"], a.timeout,
                             logs / "setup.log")
            say(f"derivation built ({setup_s:.0f} s, not counted)")
            serial_cmd = [*targets, "--cores", "1", *over]
            load = {"before_serial": os.getloadavg()}
            serial_s, _ = smk(work, serial_cmd, a.timeout, logs / "serial.log")
            load["after_serial"] = os.getloadavg()
            serial_chunks, serial_merge = usage(work, study, chunks)
            serial_digest = digest(work, study)
            say(f"serial (one job at a time, one core): {serial_s:.1f} s")
            points = sum(1 for _ in open(work / f"results/studies/{study}/data.csv")) - 1
            # targets first: --forcerun and --configfile take several values each
            slurm_cmd = [*targets, "--workflow-profile", "workflow/profiles/slurm", "--forcerun", "study_chunk", *over]
            slurm_s, out = smk(work, slurm_cmd, a.timeout, logs / "slurm.log")
            load["after_slurm"] = os.getloadavg()
            slurm_chunks, slurm_merge = usage(work, study, chunks)
            same = digest(work, study) == serial_digest
            subs = re.findall(r"has been submitted with SLURM jobid (\d+) \(log: \S*/slurm_logs/rule_(\w+)/", out)
            jobs = squeue_times([j for j, _ in subs]) if subs else {}
            say(f"through SLURM: {slurm_s:.1f} s, {len(subs)} SLURM jobs")
        finally:
            if not a.keep:
                shutil.rmtree(work, ignore_errors=True)

        per_rule = {}
        for jid, rule in subs:
            per_rule.setdefault(rule, []).append(jid)
        if set(per_rule) != {"study_chunk", "study_merge"} or len(per_rule["study_chunk"]) != chunks \
                or len(per_rule["study_merge"]) != 1:
            raise Refused(f"expected {chunks} study_chunk jobs and 1 study_merge job through SLURM, got {per_rule}")
        slurm_jobs = [{"slurm_job": jid, "rule": rule, **{k: jobs.get(jid, {}).get(k) for k in ("state", "run_time")},
                       "run_time_s": hms(jobs.get(jid, {}).get("run_time", ""))} for jid, rule in subs]
        cpu_total = sum(r["cpu_s"] for r in slurm_chunks)
        ncpu = sum(int(c["cpus"]) for c in cluster if c["cpus"].isdigit())
        report = {
            "about": "Scale example of issue #16: one study, serially (local executor, --cores 1) and through SLURM "
                     "(workflow/profiles/slurm), in a fresh copy; timings of this machine (noisy when other "
                     "processes run: see load_average, 1/5/15-min). Per job (chunks, merge): the usage record "
                     "the job writes (wall s from the script's start, CPU s and peak RSS of its process, "
                     "getrusage). SLURM jobs: squeue's run time (1 s resolution), which includes the two "
                     "Snakemake start-ups of a SLURM job (batch step, srun step).",
            "commands": {"script": "python workflow/slurm/scale_example.py" + (f" --configfile {a.configfile}"
                                                                                if a.configfile != "config/scale_example.yaml" else ""),
                         "serial": "snakemake " + " ".join(serial_cmd),
                         "slurm": "snakemake " + " ".join(slurm_cmd)},
            "study": {"name": study, "spec": spec, "points": points, "chunks": chunks,
                      "points_per_chunk": -(-points // chunks)},
            "machine": {"host": platform.node(), "cpus": os.cpu_count(), "python": platform.python_version()},
            "cluster": cluster,
            "load_average": load,
            "serial": {"wall_s": round(serial_s, 2), "chunks": serial_chunks, "merge": serial_merge},
            "slurm": {"wall_s": round(slurm_s, 2), "chunks": slurm_chunks, "merge": slurm_merge, "jobs": slurm_jobs},
            "per_chunk_on_slurm": {k: summary(slurm_chunks, k) for k in ("wall_s", "cpu_s", "max_rss_mb")},
            "slurm_job_run_time_s": {"study_chunk": summary([j for j in slurm_jobs if j["rule"] == "study_chunk"],
                                                            "run_time_s"),
                                     "study_merge": summary([j for j in slurm_jobs if j["rule"] == "study_merge"],
                                                            "run_time_s")},
            "cpu_ms_per_point": round(1e3 * cpu_total / points, 3),
            "speedup_over_serial": round(serial_s / slurm_s, 3),
            "slurm_cpus": ncpu,
            "results_identical": same,
        }
        dest = Path(a.report)
        dest.parent.mkdir(parents=True, exist_ok=True)
        dest.write_text(json.dumps(report, indent=1, sort_keys=True) + "\n")
        pc = report["per_chunk_on_slurm"]
        say(f"{points} points in {chunks} chunks: serial {serial_s:.1f} s, SLURM ({ncpu} CPUs) {slurm_s:.1f} s, "
            f"speed-up {serial_s / slurm_s:.2f}; per chunk (SLURM) CPU {pc['cpu_s']['mean']:.1f} s "
            f"({pc['cpu_s']['min']:.1f}-{pc['cpu_s']['max']:.1f}), peak RSS {pc['max_rss_mb']['max']:.0f} MB; merge "
            f"CPU {slurm_merge['cpu_s']:.1f} s, peak RSS {slurm_merge['max_rss_mb']:.0f} MB; results identical: {same}")
        say(f"report: {dest}")
        if not same:
            raise Refused("the SLURM run's data.csv/summary.json differ from the serial run's")
        return 0
    except Refused as exc:
        sys.stderr.write(f"scale_example: {exc}\n")
        return 2
    except KeyboardInterrupt:
        sys.stderr.write("scale_example: interrupted\n")
        return 130
    except BrokenPipeError:  # output piped into e.g. `head`, which has stopped reading
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141


if __name__ == "__main__":
    sys.exit(main())
