"""Rule fig_work_precision: the work-precision plot from results/benchmarks/work_precision.json."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json

from grainbreak.figures import plot_work_precision

plot_work_precision(json.load(open(snakemake.input[0])), snakemake.output.pdf, snakemake.output.png)
