"""Rule crosscheck_repeats: the quasi-static and geometric checks of one set's DEM base run."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

import json

from grainbreak.core.jsonio import write_json
from grainbreak.model.parameters import resolve
from grainbreak.verify.lammps.runs import repeats

base = json.load(open(snakemake.input.base))
write_json(snakemake.output[0], repeats(resolve(cfg, snakemake.wildcards.pset), cfg["crosscheck"], base))
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
