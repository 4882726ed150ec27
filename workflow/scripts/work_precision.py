"""Rule work_precision: run time against error (timings: not byte-reproducible, by design), and its
log-log plot (one job: the plot is redrawn whenever the timings are taken again)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

import json

from grainbreak.core.jsonio import write_csv, write_json
from grainbreak.generated.loader import load_module
from grainbreak.model.parameters import resolve, resolve_choices
from grainbreak.outputs.plots import plot_work_precision
from grainbreak.verify import benchmark
from grainbreak.verify.stress_cases import constants_of

bench = cfg["benchmarks"]
choices = resolve_choices(cfg)
derived = load_module(snakemake.input.derived)
mp = load_module(snakemake.input.mp_code)
p = resolve(cfg, bench["work_precision_set"])
ref, rows = benchmark.work_precision(p, choices, mp, derived, repeats=3)
order_set = bench["fixed_step_order_set"]
order = benchmark.fixed_step_order(resolve(cfg, order_set), choices, order_set, derived)
thr = benchmark.throughput(derived, constants_of(cfg), n=bench["throughput_n"])
write_csv(snakemake.output.csv, rows, float_format=None)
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
write_json(snakemake.output.json, summary)
# the plot is drawn from the file as written (the same numbers a separate job would read)
plot_work_precision(json.load(open(snakemake.output.json)), snakemake.output.pdf, snakemake.output.png)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
