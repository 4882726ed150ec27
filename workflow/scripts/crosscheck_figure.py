"""Rule crosscheck_figure: the LAMMPS cross-check on one figure."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

import json

from grainbreak.outputs.plots import plot_crosscheck

plot_crosscheck(json.load(open(snakemake.input[0])), snakemake.output.pdf, snakemake.output.png)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
