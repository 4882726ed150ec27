"""Rule study_chunk: evaluate one chunk of a parameter study (no sympy)."""
import sys
import time

T0 = time.perf_counter()  # for the job's usage record (output usage, at the end)
sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start, usage

cfg = start(snakemake)  # the rule's log, its part of the config

from grainbreak.core.jsonio import write_json
from grainbreak.generated.loader import load_module
from grainbreak.outputs import studies

study = cfg["studies"][snakemake.wildcards.study]
mod = load_module(snakemake.input.derived)
rows, curves = [], []
for point in studies.chunk(study, int(snakemake.wildcards.chunk)):
    row, curve = studies.evaluate_point(cfg, study, point, mod)
    rows.append(row)
    curves.append(curve)
write_json(snakemake.output[0], {"rows": rows, "curves": curves}, default=float)
# this job's time and peak memory (results/benchmarks/studies/: a timing file, not reproducible)
write_json(snakemake.output.usage, usage(T0, points=len(rows)))
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
