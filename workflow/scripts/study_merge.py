"""Rule study_merge: a study's chunks -> data.csv, summary.json, figure.{pdf,png}."""
import resource
import socket
import sys
import time

T0 = time.perf_counter()  # for the job's usage record (output usage, at the end)
sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import csv
import json

from grainbreak import studies
from grainbreak.figures import plot_study

cfg = snakemake.config
name = snakemake.wildcards.study
study = studies.check_study(name, cfg["studies"][name], cfg)
rows, curves = [], []
if snakemake.input.chunks:
    for path in snakemake.input.chunks:
        part = json.load(open(path))
        rows += part["rows"]
        curves += part["curves"]
else:  # a study of one chunk: evaluate it here
    from grainbreak import codegen

    mod = codegen.load_module(snakemake.input.derived, "derived_cf")
    for point in studies.points(study):
        row, curve = studies.evaluate_point(cfg, study, point, mod)
        rows.append(row)
        curves.append(curve)
cols = list(rows[0])
with open(snakemake.output.csv, "w", newline="") as fh:
    w = csv.DictWriter(fh, fieldnames=cols)
    w.writeheader()
    for r in rows:
        w.writerow({k: (f"{v:.17g}" if isinstance(v, float) else v) for k, v in r.items()})
summary = studies.summarize(name, study, rows)
with open(snakemake.output.summary, "w") as fh:
    json.dump(summary, fh, indent=1, sort_keys=True, default=float)
    fh.write("\n")
plot_study(name, study, rows, curves, snakemake.output.pdf, snakemake.output.png)
# this job's time and peak memory (results/benchmarks/studies/: a timing file, not reproducible)
ru = resource.getrusage(resource.RUSAGE_SELF)  # this process (the job's one), exact
with open(snakemake.output.usage, "w") as fh:
    json.dump({"points": len(rows), "wall_s": round(time.perf_counter() - T0, 3),
               "cpu_s": round(ru.ru_utime + ru.ru_stime, 3), "max_rss_mb": round(ru.ru_maxrss / 1024, 1),
               "host": socket.gethostname()}, fh, indent=1, sort_keys=True)
    fh.write("\n")
