"""Measure the pipeline: cold full build, no-op rerun, and the rebuild after touching one figure's
script -- in a temporary copy of this checkout -- and write results/benchmarks/pipeline.json.

    python workflow/scripts/bench_pipeline.py [--out results/benchmarks/pipeline.json]

Not a rule of the workflow (it runs the workflow); a timing, so not byte-reproducible.
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TARGETS = {"cold_build_s": 20.0, "noop_s": 2.0}


def files():
    out = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                         check=True, capture_output=True).stdout
    return sorted({f.decode() for f in out.split(b"\0") if f})


def run(cwd, *args):
    t = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "snakemake", "-j2", *args], cwd=cwd, capture_output=True, text=True)
    dt = time.perf_counter() - t
    if r.returncode != 0:
        raise SystemExit(f"snakemake {' '.join(args)} failed:\n{r.stderr[-3000:]}")
    jobs = sorted(set(re.findall(r"^\s*(?:local)?rule (\w+):\s*$", r.stdout + r.stderr, re.M)) - {"all"})
    return dt, jobs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=str(ROOT / "results/benchmarks/pipeline.json"))
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp) / "repo"
        for rel in files():
            src = ROOT / rel
            if src.exists():
                (work / rel).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(src, work / rel)
        cold, cold_jobs = run(work)
        noop, noop_jobs = run(work)
        script = work / "workflow/scripts/fig6.py"
        script.write_text(script.read_text() + "\n# edited\n")
        edit, edit_jobs = run(work)
    out = {"cold_build_s": round(cold, 3), "cold_jobs": cold_jobs, "noop_s": round(noop, 3), "noop_jobs": noop_jobs,
           "edit_fig6_script_s": round(edit, 3), "edit_fig6_script_jobs": edit_jobs, "targets": TARGETS,
           "meets": {"cold_build": cold <= TARGETS["cold_build_s"], "noop": noop <= TARGETS["noop_s"],
                     "edit_runs_only_fig6_and_its_readers": set(edit_jobs) == {"fig6", "notebook", "site"}},
           "cores": os.cpu_count(), "python": sys.version.split()[0]}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
    print(json.dumps(out, indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
