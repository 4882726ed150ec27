"""Rule fig_work_precision: the work-precision plot from results/benchmarks/work_precision.json."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import start

start(snakemake)  # the rule's log

import json

from grainbreak.outputs.plots import plot_work_precision

plot_work_precision(json.load(open(snakemake.input[0])), snakemake.output.pdf, snakemake.output.png)
