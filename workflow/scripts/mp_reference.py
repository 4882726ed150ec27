"""Rule mp_reference: the derived functions as mpmath code (the 50-digit reference)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

from grainbreak import precision

precision.generate_mp(snakemake.input[0], snakemake.output[0])
