"""Rule study_chunk: evaluate one chunk of a parameter study (no sympy)."""
import resource
import socket
import sys
import time

T0 = time.perf_counter()  # for the job's usage record (output usage, at the end)
sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json

from grainbreak import codegen, studies

cfg = snakemake.config
study = studies.check_study(snakemake.wildcards.study, cfg["studies"][snakemake.wildcards.study], cfg)
mod = codegen.load_module(snakemake.input.derived, "derived_cf")
rows, curves = [], []
for point in studies.chunk(study, int(snakemake.wildcards.chunk)):
    row, curve = studies.evaluate_point(cfg, study, point, mod)
    rows.append(row)
    curves.append(curve)
with open(snakemake.output[0], "w") as fh:
    json.dump({"rows": rows, "curves": curves}, fh, indent=1, sort_keys=True, default=float)
    fh.write("\n")
# this job's time and peak memory (results/benchmarks/studies/: a timing file, not reproducible)
ru = resource.getrusage(resource.RUSAGE_SELF)  # this process (the job's one), exact
with open(snakemake.output.usage, "w") as fh:
    json.dump({"points": len(rows), "wall_s": round(time.perf_counter() - T0, 3),
               "cpu_s": round(ru.ru_utime + ru.ru_stime, 3), "max_rss_mb": round(ru.ru_maxrss / 1024, 1),
               "host": socket.gethostname()}, fh, indent=1, sort_keys=True)
    fh.write("\n")
