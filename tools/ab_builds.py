"""Two commits' builds measured in alternating pairs on one host: how much a change took off.

    python tools/ab_builds.py REV_A:VENV_A REV_B:VENV_B [--repeat N] [--out FILE.json]

For each repeat, and for A then B, this clones the checkout it is run from into a fresh temporary
folder at that revision and, with that venv's ``bin/`` first on ``PATH``, measures

* the reference workload of ``bench_pipeline.py`` (``import numpy, sympy, matplotlib.pyplot`` in a
  fresh interpreter, its CPU time): how fast the shared host was in those minutes;
* a cold ``snakemake -j2`` (wall time, and the user and system CPU time of its whole process tree,
  from ``os.wait4``), the job count it reports, and the sha256 of ``results/manifest.json``;
* three no-op runs (wall time, the interpreter's exit included);
* a run after the note edit of ``bench_pipeline.py`` (its ``EQUATION``, ``EDITS["edit_equation_note"]``;
  the reference workload is its ``REFERENCE`` too) (wall time).

Each revision needs a venv of its own lock file (``pip install -r environment.lock`` and the package,
editable, from any checkout: a job imports its own checkout's ``src/``). Alternating the two holds the
host still, which a bench of one revision on one afternoon against one of another afternoon cannot:
on this shared machine the same build has taken 2-4 times as long from one hour to the next.

Limits: it measures whole ``snakemake`` runs, not the per-job breakdown of ``bench_pipeline.py``; a
revision whose build fails is reported with its exit code and not timed further. It prints one line per
build and writes the JSON to ``--out`` if given.
"""

from __future__ import annotations

import argparse
import hashlib
import importlib.util
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def _bench():
    """workflow/scripts/bench_pipeline.py as a module: the reference workload and the equation edit
    are its facts, read here, not typed again."""
    spec = importlib.util.spec_from_file_location("bench_pipeline", REPO / "workflow/scripts/bench_pipeline.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _run(cmd: list[str], cwd: Path, env: dict) -> tuple[int, float, float, float, str]:
    """Exit code, wall, user CPU and system CPU (the whole process tree) and stderr of one command."""
    t = time.perf_counter()
    with tempfile.TemporaryFile() as err:
        p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=err)
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t
        p.returncode = os.waitstatus_to_exitcode(status)  # reaped here: Popen must not wait for it again
        err.seek(0)
        text = err.read().decode(errors="replace")
    return p.returncode, wall, usage.ru_utime, usage.ru_stime, text


def measure(rev: str, venv: Path, label: str, bench) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH")}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    with tempfile.TemporaryDirectory(prefix=f"ab-{label}-") as tmp:
        work = Path(tmp) / "repo"
        subprocess.run(["git", "clone", "-q", str(REPO), str(work)], check=True)
        subprocess.run(["git", "-c", "advice.detachedHead=false", "checkout", "-q", rev], cwd=work, check=True)
        sha = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=work, check=True,
                             capture_output=True, text=True).stdout.strip()
        out: dict = {"label": label, "rev": sha, "venv": str(venv)}
        _, _, ref_user, ref_sys, _ = _run([str(venv / "bin" / "python"), "-c", bench.REFERENCE], work, env)
        out["reference_cpu_s"] = round(ref_user + ref_sys, 3)
        rc, wall, user, system, err = _run(["snakemake", "-j2"], work, env)
        out["cold"] = {"rc": rc, "wall_s": round(wall, 3), "user_s": round(user, 3), "sys_s": round(system, 3)}
        if rc != 0:
            out["cold"]["stderr_tail"] = err.splitlines()[-5:]
            return out
        steps = re.findall(r"(\d+) of (\d+) steps", err)
        out["jobs"] = int(steps[-1][1]) if steps else None
        out["manifest_sha256"] = hashlib.sha256((work / "results" / "manifest.json").read_bytes()).hexdigest()
        out["noop_s"] = [round(_run(["snakemake", "-j2"], work, env)[1], 3) for _ in range(3)]
        old, new = bench.EDITS["edit_equation_note"]
        eq = work / bench.EQUATION
        text = eq.read_text()
        if old not in text:
            out["note_edit_run"] = {"rc": None, "skipped": f"{bench.EQUATION} of {sha} has no {old!r}"}
            return out
        eq.write_text(text.replace(old, new, 1))
        rc, wall, *_ = _run(["snakemake", "-j2"], work, env)
        out["note_edit_run"] = {"rc": rc, "wall_s": round(wall, 3)}
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("pairs", nargs=2, metavar="REV:VENV", help="a revision and the venv to build it with")
    ap.add_argument("--repeat", type=int, default=2, help="alternating pairs (default 2)")
    ap.add_argument("--out", type=Path, help="write the measurements as JSON here")
    args = ap.parse_args(argv)
    sides = []
    for spec in args.pairs:
        rev, sep, venv = spec.partition(":")
        if not sep or not (Path(venv) / "bin" / "snakemake").exists():
            print(f"ab_builds.py: {spec!r}: expected REV:VENV with VENV/bin/snakemake", file=sys.stderr)
            return 2
        sides.append((rev, Path(venv).resolve()))
    bench, runs = _bench(), []
    for i in range(args.repeat):
        for label, (rev, venv) in zip("AB", sides):
            r = measure(rev, venv, f"{label}{i + 1}", bench)
            runs.append(r)
            c = r["cold"]
            print(f"{r['label']} {r['rev']}: reference {r['reference_cpu_s']} s; cold rc {c['rc']} {c['wall_s']} s "
                  f"(user {c['user_s']} s, sys {c['sys_s']} s, {r.get('jobs')} jobs); no-op {r.get('noop_s')} s; "
                  f"note edit {r.get('note_edit_run', {}).get('wall_s')} s; manifest {r.get('manifest_sha256', '')[:8]}",
                  flush=True)
    if args.out:
        args.out.write_text(json.dumps({"runs": runs}, indent=1, sort_keys=True) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
