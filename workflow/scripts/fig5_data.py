"""Rule fig5_data: every number that Fig. 5 draws, from the generated code (no sympy)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json

from grainbreak import codegen, params

cfg = snakemake.config
fig = cfg["figures"]["fig5"]
p = params.resolve(cfg, fig["parameter_set"])
choices = params.resolve_choices(cfg)
from grainbreak.figures import fig5_data

data = fig5_data(codegen.load_module(snakemake.input.derived, "derived_cf"),
                 codegen.load_module(snakemake.input.printed, "printed_cf"),
                 p, choices, fig.get("delta_max_over_delta_b", 1.25))
with open(snakemake.output[0], "w") as fh:
    json.dump(data, fh, indent=1, sort_keys=True)
    fh.write("\n")
