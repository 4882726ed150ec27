"""Rule work_precision: run time against error (timings: not byte-reproducible, by design)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import csv
import json

from grainbreak import benchmark, codegen, params, precision

cfg = snakemake.config
bench = cfg.get("benchmarks") or {}
choices = params.resolve_choices(cfg)
derived = codegen.load_module(snakemake.input.derived, "derived_cf")
mp = precision.mp_module(snakemake.input.derivation, snakemake.input.mp_code)
p = params.resolve(cfg, "fig5")
ref, rows = benchmark.work_precision(p, choices, mp, derived, repeats=3)
order = benchmark.fixed_step_order(params.resolve(cfg, "fig7_beta0.6"), choices, "fig7_beta0.6")
thr = benchmark.throughput(derived, n=int(bench.get("throughput_n", 1_000_000)))
with open(snakemake.output.csv, "w", newline="") as fh:
    w = csv.DictWriter(fh, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
summary = {
    "reference": {k: (str(v) if k != "criterion" else v) for k, v in ref.items()},
    "rows": rows, "fixed_step_order": order, "throughput": thr,
    "targets": {"event_driven_time_s": 1e-3, "event_driven_rel_error": 1e-12, "throughput_sets_per_s": 1e7},
}
ev = next(r for r in rows if r["solver"] == "event-driven path")
summary["meets"] = {
    "event_driven_time": ev["time_s"] <= 1e-3,
    "event_driven_error": max(ev[k] for k in ("err_Delta_b", "err_F_b", "err_F_after", "err_curve")) <= 1e-12,
    "throughput": thr["sets_per_s"] >= 1e7,
}
with open(snakemake.output.json, "w") as fh:
    json.dump(summary, fh, indent=1, sort_keys=True)
    fh.write("\n")
