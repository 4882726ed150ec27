"""The memo key of the impact job (workflow/scripts/errata_impact.py): what grainbreak.audit.impact
computes the impact of the errata from, so that an edit that changes none of it (a note, an evidence
text) rewrites results/errata/impact.json from the memo (grainbreak.core.memo) without loading sympy
or solving the model again.  Light: no sympy, nothing of the checking code."""

from __future__ import annotations

import json

from ..core.memo import digest, file_digest

__all__ = ["IMPACT_FIELDS", "impact_key"]

#: the fields of an entry the impact reads (which erratum, its status and correction; impact and
#: changes_figure are what it writes): its notes, evidence and forms do not enter
IMPACT_FIELDS = ("id", "item", "status", "corrected", "changes_figure", "impact")


def impact_key(entries, paths, config: str) -> str:
    """The key: the IMPACT_FIELDS of the entries of checks.json, in order; the bytes of every other
    input file (the generated modules, paper/'s parameters and symbols, the model entries, the job's
    code -- its import closure); and the job's config (its params string)."""
    fields = [{k: e.get(k) for k in IMPACT_FIELDS} for e in entries]
    return digest("impact", json.dumps(fields, sort_keys=True, default=str), config,
                  *[f"{p}:{file_digest(p)}" for p in sorted(map(str, paths))])
