"""Rule sec3_data: every number Fig. 6 or Fig. 7 draws (solver + Sec. 3, no sympy)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

from grainbreak.core.jsonio import write_json
from grainbreak.generated.loader import load_module
from grainbreak.outputs.figdata import sec3_data

data = sec3_data(cfg, snakemake.wildcards.fig, load_module(snakemake.input.derived),
                 load_module(snakemake.input.printed))
write_json(snakemake.output[0], data)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
