"""The impact of the errata (grainbreak.audit.impact) as results/errata/impact.json holds it, memoized:
the memo key (`impact_key`) hashes what the impact is computed from, so that an edit that changes
none of it -- a note, an evidence text, the report's own code -- rewrites impact.json from the memo
(grainbreak.core.memo) without loading sympy or solving the model again.  The errata report's job
(workflow/scripts/errata_report.py) calls `impact_json`; it is the impact's one reader."""

from __future__ import annotations

import json

from ..core.jsonio import dumps
from ..core.memo import Memo, digest, file_digest
from ..generated.keys import code_files, inputs_key

__all__ = ["IMPACT_FIELDS", "IMPACT_INPUTS", "impact_key", "impact_json"]

#: the fields of an entry the impact reads (which erratum, its status and correction; impact and
#: changes_figure are what it writes): its notes, evidence and forms do not enter
IMPACT_FIELDS = ("id", "item", "status", "corrected", "changes_figure", "impact")
#: the files it reads besides checks.json (names of the job's inputs): paper/'s parameters and symbols,
#: the generated modules (derived and printed), the entries of rule model_entries
IMPACT_INPUTS = ("parameters", "symbols", "derived", "printed", "model")


def impact_key(entries, files: dict, config: str) -> str:
    """The key: the IMPACT_FIELDS of the entries of checks.json, in order; the bytes of the input files
    `files` ({name: path}, IMPACT_INPUTS) and of every source file of this module's import closure (the
    impact's code, the lazy imports of `impact_json` included; inputs_key: base names and bytes); and the
    job's config (its params string).  Nothing in it depends on where the checkout is."""
    fields = [{k: e.get(k) for k in IMPACT_FIELDS} for e in entries]
    return digest("impact", json.dumps(fields, sort_keys=True, default=str), config,
                  inputs_key(code_files([__name__])), *[f"{k}:{file_digest(files[k])}" for k in sorted(files)])


def impact_json(checks: dict, inputs, cfg: dict, config: str, memo: Memo | None) -> dict:
    """impact.json's content for checks.json `checks`: the impact of every erratum, the Sec. 4
    parameter entries and the model entries after them, the summary at the paper's sets.  inputs: the
    job's named input files (IMPACT_INPUTS); cfg: the job's config and `config` its params string.
    JSON types, keys sorted (as impact.json holds it), from the memo when the key is there (memo None:
    always computed); the memo keeps the current key."""
    key = impact_key(checks["entries"], {k: getattr(inputs, k) for k in IMPACT_INPUTS}, config)
    out = memo.get("impact", key) if memo is not None else None
    if out is None:
        out = json.loads(dumps(_compute(checks, inputs, cfg)))  # as the file and the memo hold it (sorted keys)
        if memo is not None:
            memo.put("impact", key, out)
    if memo is not None:
        memo.keep_only("impact", {key})
    return out


def _compute(checks, inputs, cfg):
    """The impact computed (sympy and the solver: imported here, where they are needed)."""
    import os

    from ..generated.loader import load_module
    from ..model.parameters import resolve_choices
    from ..paper.transcription import load_parameters, load_symbols
    from .entry import Entry
    from .impact import impacts
    from .parameters import parameter_entries

    entries = [Entry(**e) for e in checks["entries"]]
    paper_dir = os.path.dirname(os.path.abspath(inputs.parameters))
    printed_params = load_parameters(paper_dir)
    extra = parameter_entries(printed_params, cfg)
    summary = impacts(entries + extra, load_module(inputs.derived), load_module(inputs.printed), cfg,
                      resolve_choices(cfg), printed_params, load_symbols(paper_dir))
    with open(inputs.model, encoding="utf-8") as fh:
        model = json.load(fh)["entries"]
    return {
        "impact": {f"{e.id}/{e.item}": e.impact for e in entries if e.impact},
        "changes_figure": {f"{e.id}/{e.item}": e.changes_figure for e in entries if e.changes_figure},
        "extra_entries": [e.to_dict() for e in extra] + model,
        "summary": summary,
    }
