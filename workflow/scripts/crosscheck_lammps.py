"""Rule crosscheck_lammps: LAMMPS against the solver on the crosscheck parameter set."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

from grainbreak.core.jsonio import write_json
from grainbreak.model.parameters import resolve
from grainbreak.verify.lammps.compare import crosscheck

settings = cfg["crosscheck"]
write_json(snakemake.output[0], crosscheck(resolve(cfg, settings["parameter_set"]), settings))
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
