"""Rule crosscheck_lammps: the cross-check of every paper set in one record (and its wall times)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

import json
import os

from grainbreak.core.jsonio import write_json
from grainbreak.verify.lammps.sets import merge, merge_timing


def by_set(paths):
    return {os.path.basename(p)[: -len(".json")]: json.load(open(p)) for p in paths}


write_json(snakemake.output.json, merge(by_set(snakemake.input.bases), by_set(snakemake.input.repeats)))
write_json(snakemake.output.timing, merge_timing(by_set(snakemake.input.timings)))
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
