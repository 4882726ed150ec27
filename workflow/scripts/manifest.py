"""Rule manifest: results/manifest.json (grainbreak.manifest)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import os

from grainbreak import manifest

manifest.write(os.path.dirname(snakemake.output[0]), snakemake.output[0])
