"""Rule check_claims: the testable statements of Sec. 2.4 and Sec. 4, from the generated code."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json
import os

from grainbreak import claims, codegen, params, transcription

cfg = snakemake.config
paper_dir = os.path.dirname(os.path.abspath(snakemake.input.claims))
res = claims.evaluate_claims(
    transcription.load_claims(paper_dir),
    codegen.load_module(snakemake.input.derived, "derived_cf"),
    codegen.load_module(snakemake.input.printed, "printed_cf"),
    params.resolve(cfg, "fig5"),
    params.resolve(cfg, "fig6_alpha3"),
    params.resolve_choices(cfg),
    cfg["choices"]["kL_over_k2s"],
    cfg.get("sec3"),
)
with open(snakemake.output[0], "w") as fh:
    json.dump(res, fh, indent=1, sort_keys=True)
    fh.write("\n")
