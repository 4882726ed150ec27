"""Rule fig6: draw Fig. 6 from results/data/fig6.json."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json

from grainbreak.figures import plot_sec3

plot_sec3(json.load(open(snakemake.input[0])), snakemake.output.pdf, snakemake.output.png)
