"""One audit entry per checked item, and the statuses (no sympy here: the report, the site and the
figures import these without the symbolic layer)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

__all__ = ["STATUSES", "ERRATA", "Entry", "make_entry"]

STATUSES = ("consistent", "typo", "inconsistent", "missing", "duplicate", "unit", "ambiguous", "unverifiable")
#: the statuses that are errata (the report lists them first)
ERRATA = ("typo", "inconsistent", "missing", "duplicate", "unit", "ambiguous")


@dataclass
class Entry:
    id: str
    item: str
    status: str
    printed: str
    printed_latex: str
    corrected: str | None
    corrected_latex: str | None
    evidence: str
    reference: str
    method: list
    dimension: str
    max_rel_diff: float | None
    assumptions: list
    transcription_notes: list
    note: str = ""
    correction: str | None = None
    #: the corrected form with the change marked (\color, \cancel: grainbreak.audit.latex_view)
    corrected_latex_marked: str | None = None
    #: the item in the paper's own LaTeX, where it is printed apart from its equation's display (the
    #: item's `latex:` in paper/equations/; else the equation's `latex:` shows it)
    paper_latex: str = ""
    #: the correction as edits of the printed tree (grainbreak.audit.edits: ops, paths, sstr arguments)
    edits: list | None = None
    changes_figure: list = field(default_factory=list)
    impact: dict | None = None

    def to_dict(self):
        return asdict(self)


def make_entry(id, item, status, printed, evidence, corrected=None, reference="", note="", **kw):
    """An entry that is not one printed equation item (conventions, parameters, Sec. 3 choices)."""
    return Entry(id=id, item=item, status=status, printed=printed, printed_latex="", corrected=corrected,
                 corrected_latex=None, evidence=evidence, reference=reference, method=kw.pop("method", ["analysis"]),
                 dimension=kw.pop("dimension", ""), max_rel_diff=None, assumptions=kw.pop("assumptions", []),
                 transcription_notes=[], note=note, **kw)
