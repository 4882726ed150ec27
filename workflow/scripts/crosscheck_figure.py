"""Rule crosscheck_figure: the LAMMPS cross-check on one figure."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json

from grainbreak.figures import plot_crosscheck

with open(snakemake.input[0]) as fh:
    rec = json.load(fh)
plot_crosscheck(rec, snakemake.output.pdf, snakemake.output.png)
