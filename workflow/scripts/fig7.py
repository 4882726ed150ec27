"""Rule fig7: draw Fig. 7 from results/data/fig7.json."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json

from grainbreak.figures import plot_sec3

plot_sec3(json.load(open(snakemake.input[0])), snakemake.output.pdf, snakemake.output.png)
