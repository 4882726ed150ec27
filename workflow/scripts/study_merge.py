"""Rule study_merge: a study's chunks -> data.csv, summary.json, figure.{pdf,png}."""
import sys
import time

T0 = time.perf_counter()  # for the job's usage record (output usage, at the end)
sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start, usage

cfg = start(snakemake)  # the rule's log, its part of the config

import json

from grainbreak.core.jsonio import write_csv, write_json
from grainbreak.generated.loader import load_module
from grainbreak.outputs import studies
from grainbreak.outputs.plots import plot_study

name = snakemake.wildcards.study
study = cfg["studies"][name]
rows, curves = [], []
if snakemake.input.chunks:
    for path in snakemake.input.chunks:
        part = json.load(open(path))
        rows += part["rows"]
        curves += part["curves"]
else:  # a study of one chunk: evaluate it here
    mod = load_module(snakemake.input.derived)
    for point in studies.points(study):
        row, curve = studies.evaluate_point(cfg, study, point, mod)
        rows.append(row)
        curves.append(curve)
write_csv(snakemake.output.csv, rows)
write_json(snakemake.output.summary, studies.summarize(name, study, rows), default=float)
plot_study(name, study, rows, curves, snakemake.output.pdf, snakemake.output.png)
# this job's time and peak memory (results/benchmarks/studies/: a timing file, not reproducible)
write_json(snakemake.output.usage, usage(T0, points=len(rows)))
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
