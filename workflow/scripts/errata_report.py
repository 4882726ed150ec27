"""Rule errata_report: results/errata/errata.{json,md,html}, and results/errata/impact.json -- the
impact of every erratum, its one reader being this report -- memoized (grainbreak.audit.impact_memo):
an edit that changes nothing the impact reads (a note, the report's code, a figure's data) re-uses it;
and the HTML page's MathML, formula by formula (grainbreak.outputs.report_html.MathMemo)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, the impact's part of the config

import json

from grainbreak.audit.impact_memo import impact_json
from grainbreak.core.jsonio import dumps, write_json, write_text
from grainbreak.core.memo import WORKFLOW_MEMO, Memo
from grainbreak.outputs import report
from grainbreak.outputs.report_html import to_html
from grainbreak.outputs.report_md import to_markdown

checks = json.load(open(snakemake.input.checks))
memo = Memo(WORKFLOW_MEMO)
impact = impact_json(checks, snakemake.input, cfg, snakemake.params.config, memo)
write_text(snakemake.output.impact, dumps(impact))
for e in checks["entries"]:
    key = f"{e['id']}/{e['item']}"
    e["impact"] = impact["impact"].get(key)
    e["changes_figure"] = impact["changes_figure"].get(key, [])
sec3_figs = {f: json.load(open(getattr(snakemake.input, f))) for f in ("fig6", "fig7")}
# the report shows the accuracy only; the timings stay in results/benchmarks/ (report.accuracy_view)
bench = {"work_precision": json.load(open(snakemake.input.work_precision)),
         "stress_test": json.load(open(snakemake.input.stress_test))}
rep = report.build(checks, json.load(open(snakemake.input.claims)), impact, json.load(open(snakemake.input.fig5)),
                   checks["equations_latex"], sec3_figs, bench,
                   json.load(open(snakemake.input.robustness[0])) if snakemake.input.robustness else None)
write_json(snakemake.output.json, rep)
write_text(snakemake.output.md, to_markdown(rep))
write_text(snakemake.output.html, to_html(rep, memo))  # its MathML kept in the memo
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
