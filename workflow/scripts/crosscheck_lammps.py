"""Rule crosscheck_lammps: LAMMPS against the solver on the crosscheck parameter set."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json
import os

from grainbreak import crosscheck

rec = crosscheck.crosscheck(dict(snakemake.params.model), dict(snakemake.params.settings))
tmp = snakemake.output[0] + ".tmp"
with open(tmp, "w") as fh:
    json.dump(rec, fh, indent=1, sort_keys=True)
    fh.write("\n")
os.replace(tmp, snakemake.output[0])
