"""Rule check_claims: the testable statements of Sec. 2.4 and Sec. 4, from the generated code."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

import os

from grainbreak.audit.claims import evaluate_claims, load_claims
from grainbreak.core.jsonio import write_json
from grainbreak.generated.loader import load_module

paper_dir = os.path.dirname(os.path.abspath(snakemake.input.claims))
res = evaluate_claims(load_claims(paper_dir), load_module(snakemake.input.derived),
                      load_module(snakemake.input.printed), cfg)
write_json(snakemake.output[0], res)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
