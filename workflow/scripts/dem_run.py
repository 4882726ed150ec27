"""Rule dem_run: our DEM (LAMMPS) at one parameter set beside the solver (the base run)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

from grainbreak.core.jsonio import write_json
from grainbreak.model.parameters import resolve
from grainbreak.verify.lammps.runs import base_run

rec, timing = base_run(resolve(cfg, snakemake.wildcards.pset), cfg["crosscheck"], cfg["sec3"])
write_json(snakemake.output.json, rec)
write_json(snakemake.output.timing, timing)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
