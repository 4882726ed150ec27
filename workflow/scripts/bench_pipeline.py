"""Measure the pipeline in a temporary copy of this checkout and write results/benchmarks/pipeline.json.

    python workflow/scripts/bench_pipeline.py [--repeat N] [--out results/benchmarks/pipeline.json]

Each repeat takes a fresh copy (the files git knows, no results/, no .snakemake/) and times
  * cold: the full build `snakemake -j2` (the user's command, nothing added), with every job's wall
    time (from its process's start to its end) and CPU time (user + system of the job's process and
    its children), both recorded by grainbreak.core.jobs under GRAINBREAK_TRACE; the timeline (when
    each job ran, the core-seconds with no job on them); the critical path of the DAG (the longest
    chain of job wall times: the build time with unlimited cores); the CPU time summed over the jobs,
    that of the job server (grainbreak.core.jobserver: the imports it did once for the jobs it forked,
    which are listed; a forked job's CPU time is the fork's and that of the process that handed it
    over, without them) and that of the whole
    process tree (Snakemake and the server included).  Each rule's Snakemake benchmark: file
    (results/benchmarks/rules/) has its sampled figures too (of the waiting process alone, at its
    start, for a forked job: grainbreak.core.serverhooks.sparse_benchmark);
  * no-op: `snakemake -j2` with nothing to do (Snakemake's start-up is most of it, and it imports every
    installed executor plugin: the file records which are installed), also with Python's own exit
    (GRAINBREAK_QUICK_EXIT=0: grainbreak.core.quickexit off); and where its time goes, ours
    and the one-rule workflow's (below) side by side, by phase: importing Snakemake, its command line
    and plugins, reading the rule files (each file's time), building the DAG, the rest, and the
    interpreter's start and exit (workflow/scripts/snakemake_phases.py, which runs the same command);
  * edit one equation, twice: a `note:` of paper/equations/eq30.yaml changed (the issue's example),
    then a formula of it (a sign of its first item): the jobs that run again, the items the audit
    checks again (the others come from its per-item cache, grainbreak.audit.incremental), the time
    until the errata report is rewritten and the time of the whole run (the notebook, the page and
    the manifest follow the report);
  * edit one figure script: workflow/scripts/fig6.py changed, the jobs that run again;
  * the host at that minute, for comparing runs of different minutes: the no-op of a one-rule workflow
    (Snakemake's own start-up: the floor under our no-op), alternating with ours, and the CPU time a
    fresh interpreter takes to import numpy, sympy and matplotlib (a fixed workload: on this shared
    machine the same commit's cold build has taken 15.7-23.8 s, and its times move with this figure);
    and, during each cold build, where the machine's core-seconds went (/proc/stat): busy outside the
    build (other processes), idle, waiting for I/O, stolen by the hypervisor -- what makes a cold build
    take longer than its CPU time over the two cores.
The load average is recorded before each measurement: the machine is shared, and timings are only
comparable at low load.  Not a rule of the workflow (it runs the workflow); a timing file, so not
byte-reproducible (grainbreak.outputs.manifest.TIMINGS).
"""

import argparse
import importlib.metadata
import json
import os
import pkgutil
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "src"))

from grainbreak.core.jobserver import JOB_SERVER_DIR  # noqa: E402
from grainbreak.core.quickexit import ENV as QUICK_EXIT_ENV  # noqa: E402
from grainbreak.core.slurm import no_cluster_env  # noqa: E402
CORES = 2  # the README's command, `snakemake -j2`: the jobs it runs at once
TARGETS = {"cold_build_s": 15.0, "noop_s": 1.0, "edit_equation_report_s": 3.0}
EQUATION = "paper/equations/eq30.yaml"
#: the two edits of EQUATION: a note (the issue's example; not part of the check) and a formula (a
#: different reading of its first item, which the audit then judges a typo)
EDITS = {"edit_equation_note": ("note: '", "note: '(edited) "),
         "edit_equation_formula": ("3*u - sqrt(3)*v", "3*u + sqrt(3)*v")}
REPORT = "results/errata/errata.html"
MEMO_LAST_RUN = ".snakemake/grainbreak/last_run"  # grainbreak.core.memo: the audit's last run
#: a fixed workload whose CPU time tells how fast the host is at the minute of a measurement
REFERENCE = "import numpy, sympy, matplotlib.pyplot"
PHASES = ROOT / "workflow/scripts/snakemake_phases.py"
PHASE_KEYS = ("import_s", "command_line_s", "rule_files_s", "dag_s", "after_dag_s", "start_and_exit_s")
ONE_RULE = 'rule one:\n    output:\n        "one.txt",\n    shell:\n        "touch {output}"\n'


def files():
    out = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                         check=True, capture_output=True).stdout
    return sorted({f.decode() for f in out.split(b"\0") if f})


def fresh_copy(tmp):
    work = Path(tmp) / "repo"
    for rel in files():
        src = ROOT / rel
        if src.exists() and not rel.startswith("results/"):
            (work / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, work / rel)
    return work


def _mtime(path):
    """A file's mtime (ns), None while it does not exist (Snakemake removes a job's outputs before it runs)."""
    try:
        return path.stat().st_mtime_ns
    except FileNotFoundError:
        return None


def snakemake(cwd, *args, trace=None, watch=None, extra_env=None):
    """Run `snakemake -j2 ARGS` in cwd: (wall s, CPU s of the process tree, jobs run, s until `watch`
    (a file) was rewritten or None)."""
    env = {**os.environ, **(extra_env or {})}
    if trace:
        env["GRAINBREAK_TRACE"] = str(trace)
    before = _mtime(cwd / watch) if watch else None
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    log = tempfile.TemporaryFile(mode="w+")  # not a pipe: a full pipe would block snakemake
    p = subprocess.Popen([sys.executable, "-m", "snakemake", f"-j{CORES}", *args], cwd=cwd,
                         env=env, stdout=log, stderr=subprocess.STDOUT, text=True)
    seen = None
    while p.poll() is None:
        if watch and seen is None and _mtime(cwd / watch) not in (None, before):
            seen = time.perf_counter() - t
        time.sleep(0.01)
    dt = time.perf_counter() - t
    log.seek(0)
    out = log.read()
    log.close()
    if p.returncode != 0:
        raise SystemExit(f"snakemake {' '.join(args)} failed:\n{out[-3000:]}")
    ru2 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (ru2.ru_utime - ru.ru_utime) + (ru2.ru_stime - ru.ru_stime)
    jobs = sorted(r["job"] for r in _records(trace)) if trace else []
    if watch and seen is None and _mtime(cwd / watch) not in (None, before):
        seen = dt
    return dt, cpu, jobs, seen


def reference_cpu(n=5):
    """Median CPU time (s, user + system) of a fresh interpreter running REFERENCE, over n runs."""
    times = []
    for _ in range(n):
        t = os.times()
        subprocess.run([sys.executable, "-c", REFERENCE], check=True)
        u = os.times()
        times.append(u.children_user - t.children_user + u.children_system - t.children_system)
    return round(statistics.median(times), 3)


#: the kinds of core time in the first line of /proc/stat, in its order
CPU_KINDS = ("user", "nice", "system", "idle", "iowait", "irq", "softirq", "steal")


def cpu_accounts():
    """The machine's core-seconds since boot by kind (CPU_KINDS, from /proc/stat); None without /proc."""
    try:
        with open("/proc/stat") as fh:
            fields = fh.readline().split()
    except OSError:
        return None
    tick = os.sysconf("SC_CLK_TCK")
    return {k: int(v) / tick for k, v in zip(CPU_KINDS, fields[1:1 + len(CPU_KINDS)])}


def host_during(before, after, own_cpu_s):
    """Where the machine's core-seconds went between two cpu_accounts(): busy (user, nice, system, irq,
    softirq), the part of it not spent by the measured process tree (own_cpu_s: other processes of the
    shared machine), idle, waiting for I/O, and stolen by the hypervisor (a virtual machine's cores
    running someone else's work) -- so that a run whose wall time exceeds its CPU time over the cores can
    be told apart: the cores idle (waiting), busy elsewhere, or taken away.  None without /proc."""
    if before is None or after is None:
        return None
    d = {k: after[k] - before[k] for k in CPU_KINDS}
    busy = d["user"] + d["nice"] + d["system"] + d["irq"] + d["softirq"]
    return {"busy_core_s": round(busy, 2), "busy_outside_core_s": round(max(busy - own_cpu_s, 0.0), 2),
            "idle_core_s": round(d["idle"], 2), "iowait_core_s": round(d["iowait"], 2),
            "steal_core_s": round(d["steal"], 2)}


def one_rule_workflow(tmp):
    """A built one-rule workflow (its no-op is Snakemake's own start-up and nothing of ours)."""
    one = Path(tmp) / "one-rule"
    one.mkdir()
    (one / "Snakefile").write_text(ONE_RULE)
    snakemake(one)
    return one


def noop_phases(cwd, tmp):
    """One no-op `snakemake -j2` in cwd through workflow/scripts/snakemake_phases.py: its phases (s),
    and the interpreter's start and exit (the command's wall time from outside less the phases)."""
    out = Path(tmp) / "phases.json"
    env = {**os.environ, "GRAINBREAK_PHASES": str(out)}
    t = time.perf_counter()
    r = subprocess.run([sys.executable, str(PHASES), f"-j{CORES}"], cwd=cwd, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t
    if r.returncode != 0:
        raise SystemExit(f"{PHASES.name} in {cwd} failed:\n{(r.stdout + r.stderr)[-3000:]}")
    ph = json.loads(out.read_text())
    ph["outside_s"] = round(wall, 4)
    ph["start_and_exit_s"] = round(wall - ph["total_s"], 4)
    return ph


def phase_medians(runs):
    """Median of each phase (and of each rule file's time) over runs of noop_phases."""
    med = {k: round(statistics.median(r[k] for r in runs), 3) for k in PHASE_KEYS + ("outside_s",)}
    files = sorted({f for r in runs for f in r["rule_files"]})
    med["rule_files"] = {f: round(statistics.median(r["rule_files"].get(f, 0.0) for r in runs), 3) for f in files}
    return med


def job_name(rule, wildcards):
    return rule + "".join(f"[{k}={v}]" for k, v in sorted(wildcards.items()))


def dry_run_jobs(output):
    """The jobs a dry run lists: [{rule, wildcards, input, output, priority}] (Snakemake names a job's
    priority when it is not 0)."""
    jobs, cur = [], None
    for line in output.splitlines():
        head = re.match(r"^(?:local)?rule (\w+):\s*$", line)
        if head:
            cur = {"rule": head.group(1), "input": [], "output": [], "wildcards": {}, "priority": 0}
            jobs.append(cur)
        elif cur is not None and line.startswith("    "):
            key, _, value = line.strip().partition(": ")
            if key in ("input", "output"):
                cur[key] = [f.strip() for f in value.split(",")]
            elif key == "wildcards":
                cur["wildcards"] = dict(w.strip().split("=", 1) for w in value.split(","))
            elif key == "priority":
                cur["priority"] = int(value)
    return jobs


def dependencies(jobs):
    """{job: [jobs it needs]} of the jobs of a dry run (dry_run_jobs): a job needs the jobs that make its
    input files."""
    made_by = {f: job_name(j["rule"], j["wildcards"]) for j in jobs for f in j["output"]}
    return {job_name(j["rule"], j["wildcards"]): sorted({made_by[f] for f in j["input"] if f in made_by})
            for j in jobs}


def dag(cwd):
    """The jobs of a full build and their dependencies: {job: [jobs it needs]}, from the jobs a dry run
    of everything lists (rule, wildcards, input and output files)."""
    r = subprocess.run([sys.executable, "-m", "snakemake", "--forceall", "-n"], cwd=cwd, capture_output=True,
                       text=True, check=True)
    return dependencies(dry_run_jobs(r.stdout))


def critical_path(needs, wall):
    memo = {}

    def longest(job):
        if job not in memo:
            best = max((longest(d) for d in needs.get(job, [])), key=lambda x: x[0], default=(0.0, []))
            memo[job] = (best[0] + wall.get(job, 0.0), best[1] + [job])
        return memo[job]

    total, path = max((longest(j) for j in needs), key=lambda x: x[0])
    return {"s": round(total, 3), "jobs": [j for j in path if j in wall],
            "job_s": {j: round(wall[j], 3) for j in path if j in wall}}


def _records(trace):
    """The trace records of the jobs of one run (grainbreak.core.jobs), each file read once."""
    return [json.loads(f.read_text()) for f in Path(trace).glob("*.json")]


def traces(trace):
    return {r["job"]: r.get("cpu_s") for r in _records(trace)}


def job_servers(trace):
    """The records of the run's job servers (grainbreak.core.jobserver): CPU (their imports), forks."""
    return [json.loads(f.read_text()) for f in sorted((Path(trace) / JOB_SERVER_DIR).glob("*.json"))]


def timeline(trace, t0, total, cores=CORES):
    """When each job's process ran (s after the build started at epoch t0), and what the job-less time
    costs: the cores idle while fewer than `cores` job processes ran (Snakemake's own start-up, the gaps
    between a job's end and the next one's start, the tail of the DAG)."""
    spans = {r["job"]: (round(r["started"] - t0, 3), round(r["ended"] - t0, 3))
             for r in _records(trace) if r.get("started") is not None}
    edges = sorted([(a, 1) for a, _ in spans.values()] + [(b, -1) for _, b in spans.values()])
    idle, running, last = 0.0, 0, 0.0
    for t, step in edges:
        idle += max(0, cores - running) * (t - last)
        running, last = running + step, t
    idle += cores * max(0.0, total - last)
    return {"jobs": dict(sorted(spans.items(), key=lambda kv: kv[1])), "idle_core_s": round(idle, 3),
            "first_job_s": min((a for a, _ in spans.values()), default=None),
            "after_last_job_s": round(total - max((b for _, b in spans.values()), default=0.0), 3)}


def spread(values):
    v = sorted(values)
    return {"runs_s": [round(x, 3) for x in values], "min_s": round(v[0], 3), "median_s": round(statistics.median(v), 3),
            "max_s": round(v[-1], 3)}


def one_repeat(tmp, k):
    work = fresh_copy(tmp)
    needs = dag(work)
    rec = {"load_before": {}, "reference_cpu_s": [reference_cpu()]}
    rec["load_before"]["cold"] = os.getloadavg()
    t0, accounts = time.time(), cpu_accounts()
    cold, cold_cpu, cold_jobs, _ = snakemake(work, trace=Path(tmp) / f"trace-cold-{k}")
    host = host_during(accounts, cpu_accounts(), cold_cpu)
    cpu = traces(Path(tmp) / f"trace-cold-{k}")
    servers = job_servers(Path(tmp) / f"trace-cold-{k}")
    forked = sorted(r["job"] for r in _records(Path(tmp) / f"trace-cold-{k}") if r.get("forked"))
    spans = timeline(Path(tmp) / f"trace-cold-{k}", t0, cold)
    wall = {j: b - a for j, (a, b) in spans["jobs"].items()}
    rec["cold"] = {"s": cold, "jobs": cold_jobs, "process_tree_cpu_s": round(cold_cpu, 3),
                   "jobs_cpu_s": round(sum(v for v in cpu.values() if v), 3),
                   "job_server": {"cpu_s": round(sum(r["cpu_s"] for r in servers), 3),
                                  "forks": sum(r["forks"] for r in servers), "forked_jobs": forked},
                   "per_job": {j: {"wall_s": round(wall.get(j, 0.0), 3), "cpu_s": cpu.get(j)} for j in sorted(cpu)},
                   "critical_path": critical_path(needs, wall),
                   "timeline": spans, "host": host}
    noops, floor, python_exit = [], [], []
    one = one_rule_workflow(tmp)
    for i in range(3):  # alternating with the one-rule workflow's: the same minutes
        rec["load_before"][f"noop{i}"] = os.getloadavg()
        noops.append(snakemake(work)[0])
        floor.append(snakemake(one)[0])
        python_exit.append(snakemake(work, extra_env={QUICK_EXIT_ENV: "0"})[0])
    rec["noop"], rec["one_rule_noop"], rec["noop_python_exit"] = noops, floor, python_exit
    rec["noop_phases"], rec["one_rule_phases"] = [], []
    for i in range(3):  # where the time goes, alternating as well
        rec["noop_phases"].append(noop_phases(work, tmp))
        rec["one_rule_phases"].append(noop_phases(one, tmp))
    eq = work / EQUATION
    for kind, (old, new) in EDITS.items():
        text = eq.read_text()
        assert old in text, f"{EQUATION}: {old!r} not found"
        eq.write_text(text.replace(old, new, 1))
        rec["load_before"][kind] = os.getloadavg()
        t, _, jobs, report = snakemake(work, trace=Path(tmp) / f"trace-{kind}-{k}", watch=REPORT)
        last = {}
        for f in (work / MEMO_LAST_RUN).rglob("*.json"):
            last = json.loads(f.read_text())
        rec[kind] = {"s": t, "report_s": report, "jobs": jobs, "items_checked": last.get("checked"),
                     "items_from_cache": last.get("from_cache")}
    script = work / "workflow/scripts/fig6.py"
    script.write_text(script.read_text() + "\n# edited\n")
    rec["load_before"]["edit_fig6"] = os.getloadavg()
    t, _, jobs, _ = snakemake(work, trace=Path(tmp) / f"trace-fig6-{k}")
    rec["edit_fig6_script"] = {"s": t, "jobs": jobs}
    rec["reference_cpu_s"].append(reference_cpu())
    return rec


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=str(ROOT / "results/benchmarks/pipeline.json"))
    ap.add_argument("--repeat", type=int, default=2, help="fresh copies to measure (default 2)")
    args = ap.parse_args()
    # SLURM installed but unconfigured: every snakemake command would wait ~9 s (grainbreak.core.slurm)
    slurm = no_cluster_env(tempfile.mkdtemp(prefix="grainbreak-slurm-"))
    os.environ.update(slurm)
    reps = []
    for k in range(args.repeat):
        with tempfile.TemporaryDirectory() as tmp:
            reps.append(one_repeat(tmp, k))
    last = reps[-1]
    cold = spread([r["cold"]["s"] for r in reps])
    noop = spread([x for r in reps for x in r["noop"]])
    floor = spread([x for r in reps for x in r["one_rule_noop"]])
    python_exit = spread([x for r in reps for x in r["noop_python_exit"]])
    edits = {}
    for kind in EDITS:
        edits[kind] = {"file": EQUATION, "edit": EDITS[kind], "report_rebuilt": spread([r[kind]["report_s"] for r in reps]),
                       "whole_run": spread([r[kind]["s"] for r in reps]), "jobs": last[kind]["jobs"],
                       "items_checked": last[kind]["items_checked"], "items_from_cache": last[kind]["items_from_cache"]}
    fig6 = spread([r["edit_fig6_script"]["s"] for r in reps])
    ours = phase_medians([x for r in reps for x in r["noop_phases"]])
    base = phase_medians([x for r in reps for x in r["one_rule_phases"]])
    per_job = last["cold"]["per_job"]
    out = {
        "about": __doc__.split("\n\n")[0],
        "targets": TARGETS,
        "cold_build": {**cold, "jobs": last["cold"]["jobs"], "critical_path": last["cold"]["critical_path"],
                       "timeline": last["cold"]["timeline"],
                       "idle_core_s": [r["cold"]["timeline"]["idle_core_s"] for r in reps],
                       "cpu_s": {"jobs_sum": [r["cold"]["jobs_cpu_s"] for r in reps],
                                 "job_server": [r["cold"]["job_server"]["cpu_s"] for r in reps],
                                 "process_tree": [r["cold"]["process_tree_cpu_s"] for r in reps]},
                       "forked_jobs": last["cold"]["job_server"]["forked_jobs"],
                       "per_job": dict(sorted(per_job.items(), key=lambda kv: -(kv[1]["cpu_s"] or 0)))},
        "noop": {**noop, "one_rule_workflow": floor,
                 # the same no-op with Python's own exit (the interpreter torn down): GRAINBREAK_QUICK_EXIT=0
                 "python_exit": python_exit,
                 "above_one_rule_s": round(noop["median_s"] - floor["median_s"], 3),
                 "phases": {"ours": ours, "one_rule_workflow": base,
                            "above_one_rule_s": {k: round(ours[k] - base[k], 3) for k in PHASE_KEYS},
                            "about": "medians of runs through workflow/scripts/snakemake_phases.py (its docstring "
                                     "defines the phases), alternating with the one-rule workflow's"}},
        "host": {"reference": REFERENCE,
                 "reference_cpu_s": [x for r in reps for x in r["reference_cpu_s"]],
                 "during_cold_build": [r["cold"]["host"] for r in reps],
                 "about": "CPU time of a fresh interpreter running `reference`, before and after each repeat: "
                          "how fast the shared host was in those minutes; during each cold build, where the "
                          "machine's core-seconds went (/proc/stat): busy, busy outside the build, idle, "
                          "waiting for I/O, stolen by the hypervisor"},
        **edits,
        "edit_fig6_script": {**fig6, "jobs": last["edit_fig6_script"]["jobs"]},
        "meets": {"cold_build": cold["median_s"] <= TARGETS["cold_build_s"], "noop": noop["median_s"] <= TARGETS["noop_s"],
                  **{f"{kind}_report": edits[kind]["report_rebuilt"]["median_s"] <= TARGETS["edit_equation_report_s"]
                     for kind in EDITS},
                  "edit_fig6_runs_only_fig6_and_its_readers":
                      set(last["edit_fig6_script"]["jobs"]) == {"fig6", "notebook", "site", "manifest"}},
        "load_average_before": [r["load_before"] for r in reps],
        "cores": os.cpu_count(), "python": sys.version.split()[0],
        # Snakemake imports every installed executor plugin at each start: the no-op depends on them
        # (environment.lock has none; environment-slurm.lock adds the SLURM ones, about 0.25 s)
        "snakemake": importlib.metadata.version("snakemake"),
        "executor_plugins": sorted(m.name for m in pkgutil.iter_modules() if m.name.startswith("snakemake_executor_plugin_")),
        "slurm_conf": ("SLURM installed but unconfigured: SLURM_CONF set to a refusing cluster (grainbreak.core.slurm)"
                       if slurm else "left as it is"),
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
    print(json.dumps(out, indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
