"""paper/claims.yaml read and checked (no numpy, no sympy: the workflow checks it when it is
parsed): every claim names one of the evaluations grainbreak.audit.claims knows (TESTS)."""

from __future__ import annotations

import os

from ..core.errors import TranscriptionError
from ..paper.files import read_paper_yaml

__all__ = ["TESTS", "load_claims"]

#: the evaluations this module knows (the `test` of each claim of paper/claims.yaml)
TESTS = ("no_rotation", "tension_2_3", "compression_4_3", "fig5_drop", "alpha_peak", "alpha_drop",
         "alpha_strain", "alpha_contraction", "beta_peak", "beta_drop", "beta_contraction")


def load_claims(paper_dir) -> list:
    """paper/claims.yaml, checked: every claim names one of TESTS (TranscriptionError naming the file)."""
    path = os.path.join(paper_dir, "claims.yaml")
    where = os.path.relpath(path)
    data = read_paper_yaml(path)
    if not isinstance(data, dict) or not isinstance(data.get("claims"), list) or not data["claims"]:
        raise TranscriptionError(f"{where}: needs a non-empty list 'claims'")
    seen = set()
    for k, c in enumerate(data["claims"]):
        if not isinstance(c, dict):
            raise TranscriptionError(f"{where}: claims[{k}]: must be a mapping (id section printed reading test)")
        missing = [f for f in ("id", "section", "printed", "reading", "test") if not isinstance(c.get(f), str)]
        if missing:
            raise TranscriptionError(f"{where}: claims[{k}] ({c.get('id')}): missing or not text: {', '.join(missing)}")
        if c["test"] not in TESTS:
            raise TranscriptionError(f"{where}: claim {c['id']}: test = {c['test']!r}: must be one of {' '.join(TESTS)}")
        if c["id"] in seen:
            raise TranscriptionError(f"{where}: claim {c['id']}: id given twice")
        seen.add(c["id"])
    return data["claims"]


