"""Rule sec3_data: every number Fig. 6 or Fig. 7 draws (solver + Sec. 3, no sympy)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json

from grainbreak import codegen
from grainbreak.figures import sec3_data

data = sec3_data(snakemake.config, snakemake.wildcards.fig,
                 codegen.load_module(snakemake.input.derived, "derived_cf"),
                 codegen.load_module(snakemake.input.printed, "printed_cf"))
with open(snakemake.output[0], "w") as fh:
    json.dump(data, fh, indent=1, sort_keys=True)
    fh.write("\n")
