"""Rule fig5: draw Fig. 5 from results/data/fig5.json and the DEM run of its set."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

import json

from grainbreak.outputs.figures import plot_fig5

plot_fig5(json.load(open(snakemake.input.data)), json.load(open(snakemake.input.dem)), snakemake.output.pdf,
          snakemake.output.png)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
