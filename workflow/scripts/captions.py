"""Rule captions: the captions of Snakemake's report and results/report.html, in words, with the
numbers of this build (the RST templates of workflow/report/ rendered by grainbreak.outputs.captions)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

import json
import os

from grainbreak.core.jsonio import write_json, write_text
from grainbreak.outputs import captions as C

inp, out = snakemake.input, snakemake.output


def load(path):
    return json.load(open(path))


TEMPLATES = {os.path.basename(p)[: -len(".rst")]: p for p in inp.templates}


def template(name):
    return open(TEMPLATES[name]).read()


write_text(out.fig5, C.render(template("fig5"), C.fig5_context(load(inp.fig5), load(inp.dem))))
for fig in ("fig6", "fig7"):
    write_text(out[fig], C.render(template("sec3"), C.sec3_context(load(inp[fig]))))
write_text(out.errata, C.render(template("errata"), C.errata_context(load(inp.errata))))
write_text(out.work_precision, C.render(template("work_precision"), {}))
studies = {}
for path in inp.study_summaries:
    summary = load(path)
    studies[summary["study"]] = C.render(template("study"), C.study_context(summary))
write_text(out.studies, C.per_study(studies))
write_json(out.study_texts, studies)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
