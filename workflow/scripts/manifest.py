"""Rule manifest: results/manifest.json (grainbreak.outputs.manifest)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

import os

from grainbreak.outputs import manifest

manifest.write(os.path.dirname(snakemake.output[0]), snakemake.output[0])
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
