"""Rule site: results/report.html, one offline page for the whole build."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

import json
import os

from grainbreak.core.jsonio import write_text
from grainbreak.outputs.site import site_html

studies = {os.path.basename(os.path.dirname(png)): (png, summ)
           for png, summ in zip(snakemake.input.study_png, snakemake.input.study_summary)}
captions = {os.path.splitext(os.path.basename(p))[0]: open(p).read() for p in snakemake.input.captions}
extras = [(png, "Every verdict of the errata report over the box of what the paper leaves open: shares of the "
            "box, first-order indices, the Fig. 5 numbers (results/robustness/).", png[:-4] + ".json")
          for png in snakemake.input.robustness]
extras += [(png, f"Curve fit {os.path.basename(os.path.dirname(png))}: data, fitted event path, residuals "
            "(config fits, grainbreak fit).", png[:-4] + ".json") for png in snakemake.input.fits]
page = site_html("results", snakemake.input.figures, studies, notebook=snakemake.input.get("notebook"),
                 errata_json=snakemake.input.errata, work_precision=snakemake.input.work_precision,
                 captions=captions, study_captions=json.load(open(snakemake.input.study_captions)), extras=extras)
write_text(snakemake.output[0], page)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
