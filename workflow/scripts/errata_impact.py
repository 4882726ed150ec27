"""Rule errata_impact: Sec. 4 parameter entries, and the impact of every erratum in per cent."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json
import os

from grainbreak import audit, codegen, params, transcription
from grainbreak.eqcheck import Entry

cfg = snakemake.config
checks = json.load(open(snakemake.input.checks))
entries = [Entry(**e) for e in checks["entries"]]
paper_dir = os.path.dirname(os.path.abspath(snakemake.input.parameters))
extra = audit.parameter_entries(transcription.load_parameters(paper_dir), cfg)
summary = audit.impacts(
    entries + extra,
    codegen.load_module(snakemake.input.derived, "derived_cf"),
    codegen.load_module(snakemake.input.printed, "printed_cf"),
    cfg,
    params.resolve_choices(cfg),
)
derived_mod = codegen.load_module(snakemake.input.derived, "derived_cf2")
sec3 = audit.sec3_entries(derived_mod, cfg, params.resolve_choices(cfg))
out = {
    "impact": {f"{e.id}/{e.item}": e.impact for e in entries if e.impact},
    "changes_figure": {f"{e.id}/{e.item}": e.changes_figure for e in entries if e.changes_figure},
    "extra_entries": [e.to_dict() for e in extra + sec3],
    "summary": summary,
}
with open(snakemake.output[0], "w") as fh:
    json.dump(out, fh, indent=1, sort_keys=True)
    fh.write("\n")
