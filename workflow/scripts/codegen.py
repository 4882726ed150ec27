"""Rule codegen: the derivation artefact -> the generated numerical modules (numpy, and mpmath: the
50-digit reference), stamped with the key of the sources that produced the artefact."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

from grainbreak.generated.keys import derivation_inputs, inputs_key
from grainbreak.symbolic import codegen

codegen.generate_both(snakemake.input.json, snakemake.output.code, snakemake.output.mp,
                      key=inputs_key(derivation_inputs()))
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
