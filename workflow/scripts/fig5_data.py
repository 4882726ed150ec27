"""Rule fig5_data: every number that Fig. 5 draws, from the generated code (no sympy)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

from grainbreak.core.jsonio import write_json
from grainbreak.generated.loader import load_module
from grainbreak.model.parameters import resolve, resolve_choices
from grainbreak.outputs.figdata import fig5_data

fig = cfg["figures"]["fig5"]
data = fig5_data(load_module(snakemake.input.derived), load_module(snakemake.input.printed),
                 resolve(cfg, fig["parameter_set"]), resolve_choices(cfg), fig["delta_max_over_delta_b"],
                 rotations=cfg["solver"]["rotations"], breakage_release=cfg["solver"]["breakage_release"],
                 release_substeps=cfg["solver"]["release_substeps"])
write_json(snakemake.output[0], data)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
