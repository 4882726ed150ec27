"""Rule robustness_chunk: every verdict at the points of one chunk of the robustness sample."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

import os

from grainbreak.audit import robustness
from grainbreak.audit.claims import load_claims
from grainbreak.core.jsonio import write_json
from grainbreak.generated.loader import load_module

rob = cfg["robustness"]
claims = load_claims(os.path.dirname(os.path.abspath(snakemake.input.claims)))
derived, printed = load_module(snakemake.input.derived), load_module(snakemake.input.printed)
points = robustness.chunk(robustness.sample(rob), int(snakemake.wildcards.chunk), rob["chunks"])
rows = [robustness.evaluate_point(cfg, p, claims, derived, printed) for p in points]
write_json(snakemake.output[0], {"rows": rows})
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
