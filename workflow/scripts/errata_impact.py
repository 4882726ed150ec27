"""Rule errata_impact: Sec. 4 parameter entries, and the impact of every erratum in per cent; the
entries of rule model_entries appended.  Memoized (grainbreak.audit.impact_memo): an edit that
changes no field the impact reads (a note, an evidence text) rewrites impact.json from the memo,
without loading sympy or solving the model again."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

import json
import os

from grainbreak.audit.impact_memo import impact_key
from grainbreak.core.jsonio import write_json
from grainbreak.core.memo import WORKFLOW_MEMO, Memo

checks = json.load(open(snakemake.input.checks))
others = [f for k, f in snakemake.input.items() if k not in ("checks", "code")] + list(snakemake.input.code)
key = impact_key(checks["entries"], others, snakemake.params.config)
memo = Memo(WORKFLOW_MEMO)
out = memo.get("impact", key)
if out is None:
    from grainbreak.audit.entry import Entry
    from grainbreak.audit.impact import impacts
    from grainbreak.audit.parameters import parameter_entries
    from grainbreak.generated.loader import load_module
    from grainbreak.model.parameters import resolve_choices
    from grainbreak.paper.transcription import load_parameters, load_symbols

    entries = [Entry(**e) for e in checks["entries"]]
    paper_dir = os.path.dirname(os.path.abspath(snakemake.input.parameters))
    printed_params = load_parameters(paper_dir)
    extra = parameter_entries(printed_params, cfg)
    derived_mod, printed_mod = load_module(snakemake.input.derived), load_module(snakemake.input.printed)
    summary = impacts(entries + extra, derived_mod, printed_mod, cfg, resolve_choices(cfg), printed_params,
                      load_symbols(paper_dir))
    out = {
        "impact": {f"{e.id}/{e.item}": e.impact for e in entries if e.impact},
        "changes_figure": {f"{e.id}/{e.item}": e.changes_figure for e in entries if e.changes_figure},
        "extra_entries": [e.to_dict() for e in extra] + json.load(open(snakemake.input.model))["entries"],
        "summary": summary,
    }
    out = json.loads(json.dumps(out))  # what the memo gives back (JSON types)
    memo.put("impact", key, out)
memo.keep_only("impact", {key})
write_json(snakemake.output[0], out)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
