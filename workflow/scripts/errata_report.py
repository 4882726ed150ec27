"""Rule errata_report: results/errata/errata.{json,md,html}."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json

from grainbreak import report

checks = json.load(open(snakemake.input.checks))
impact = json.load(open(snakemake.input.impact))
for e in checks["entries"]:
    key = f"{e['id']}/{e['item']}"
    e["impact"] = impact["impact"].get(key)
    e["changes_figure"] = impact["changes_figure"].get(key, [])
sec3_figs = {f: json.load(open(getattr(snakemake.input, f))) for f in ("fig6", "fig7")}
# the report shows the accuracy only; the timings stay in results/benchmarks/ (report.accuracy_view)
bench = {"work_precision": json.load(open(snakemake.input.work_precision)),
         "stress_test": json.load(open(snakemake.input.stress_test))}
rep = report.build(checks, json.load(open(snakemake.input.claims)), impact, json.load(open(snakemake.input.fig5)),
                   checks["equations_latex"], sec3_figs, bench)
with open(snakemake.output.json, "w") as fh:
    json.dump(rep, fh, indent=1, sort_keys=True)
    fh.write("\n")
with open(snakemake.output.md, "w") as fh:
    fh.write(report.to_markdown(rep))
with open(snakemake.output.html, "w") as fh:
    fh.write(report.to_html(rep))
