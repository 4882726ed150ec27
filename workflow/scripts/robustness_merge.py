"""Rule robustness_merge: the robustness study's verdicts over the box -> robustness.{json,csv,pdf,png}."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

import json
import os

from grainbreak.audit import robustness
from grainbreak.audit.claims import load_claims
from grainbreak.audit.robustness_summary import summarize
from grainbreak.core.jsonio import write_csv, write_json
from grainbreak.generated.loader import load_module
from grainbreak.outputs.robustness_plot import plot_robustness

rob = cfg["robustness"]
claims = load_claims(os.path.dirname(os.path.abspath(snakemake.input.claims)))
derived, printed = load_module(snakemake.input.derived), load_module(snakemake.input.printed)
if snakemake.input.chunks:
    rows = [r for path in snakemake.input.chunks for r in json.load(open(path))["rows"]]
else:  # one chunk: evaluate it here
    rows = [robustness.evaluate_point(cfg, p, claims, derived, printed) for p in robustness.sample(rob)]
ours = robustness.evaluate_point(cfg, robustness.ours(cfg), claims, derived, printed)
oat = [(k, robustness.evaluate_point(cfg, p, claims, derived, printed)) for k, p in robustness.oat_points(cfg)]
summary = summarize(rows, ours, oat, rob)
dims = robustness.dimensions(rob["box"])
write_json(snakemake.output.json, {
    "what": "every verdict of the errata report over the box of what the paper leaves open (grainbreak.audit.robustness)",
    "box": rob["box"], "design": rob["design"], "seed": rob["seed"], "n": rob["n"], "ours": robustness.ours(cfg),
    "command": "snakemake -j2 results/robustness/robustness.json", **summary,
    "one_at_a_time": [{"unknown": k, "point": {d: r[d] for d, _ in dims}, "status": r["status"]} for k, r in oat],
})
fields = [d for d, _ in dims] + ["status"] + sorted({k for r in rows for k in r} - {d for d, _ in dims} - {"status"})
write_csv(snakemake.output.csv, rows, fields)
plot_robustness(summary, [d for d, _ in dims], snakemake.output.pdf, snakemake.output.png)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
