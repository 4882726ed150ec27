"""Rule fig6: draw Fig. 6 from results/data/fig6.json."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

import json

from grainbreak.outputs.figures import plot_sec3

plot_sec3(json.load(open(snakemake.input[0])), snakemake.output.pdf, snakemake.output.png)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
