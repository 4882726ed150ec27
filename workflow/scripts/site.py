"""Rule site: results/report.html, one offline page for the whole build."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import os

from grainbreak import report

studies = {os.path.basename(os.path.dirname(png)): (png, summ)
           for png, summ in zip(snakemake.input.study_png, snakemake.input.study_summary)}
page = report.site_html("results", snakemake.input.figures, studies,
                        notebook=snakemake.input.get("notebook"), errata_json=snakemake.input.errata,
                        work_precision=snakemake.input.work_precision)
with open(snakemake.output[0], "w") as fh:
    fh.write(page)
