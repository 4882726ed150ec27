"""Rule mp_reference: the derived functions as mpmath code (the 50-digit reference)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import start

start(snakemake)  # the rule's log

from grainbreak.generated.keys import derivation_inputs, inputs_key
from grainbreak.symbolic.codegen import generate_mp

generate_mp(snakemake.input[0], snakemake.output[0], key=inputs_key(derivation_inputs()))
