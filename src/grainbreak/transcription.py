"""Load and validate the transcription in paper/: symbols, equations (1)-(57), parameters, claims.

Every string goes through grainbreak.parsing (no eval).  Errors name the file and the item.
"""

from __future__ import annotations

import glob
import os
from dataclasses import dataclass, field

from .parsing import ParseError, parse
from .yamlio import read_yaml

PAPER_DIR = os.path.join(os.path.dirname(__file__), "..", "..", "paper")


class TranscriptionError(ValueError):
    pass


def _load_yaml(path):
    return read_yaml(path, TranscriptionError)


def load_symbols(paper_dir=PAPER_DIR) -> dict:
    data = _load_yaml(os.path.join(paper_dir, "symbols.yaml"))
    if not isinstance(data, dict) or not isinstance(data.get("symbols"), dict):
        raise TranscriptionError(f"{paper_dir}/symbols.yaml: needs a mapping 'symbols'")
    return data["symbols"]


@dataclass
class Item:
    eq: str
    item: str
    lhs: object = None
    rhs: object = None
    expr: object = None
    condition: object = None
    free: tuple = ()
    note: str = ""
    raw: dict = field(default_factory=dict)

    @property
    def index_notation(self):
        return bool(self.free) or any("(i" in str(self.raw.get(k, "")) or "(j" in str(self.raw.get(k, ""))
                                      for k in ("lhs", "rhs", "expr"))


@dataclass
class Equation:
    id: str
    section: str
    latex: str
    items: dict
    transcription_notes: list
    path: str


def load_equation(path, names) -> Equation:
    data = _load_yaml(path)
    where = os.path.relpath(path)
    if not isinstance(data, dict):
        raise TranscriptionError(f"{where}: must be a mapping")
    for key in ("id", "latex", "items"):
        if key not in data:
            raise TranscriptionError(f"{where}: missing key {key!r}")
    eid = str(data["id"])
    items = {}
    for k, raw in enumerate(data["items"] or []):
        if not isinstance(raw, dict) or "item" not in raw:
            raise TranscriptionError(f"{where}: items[{k}] needs a name ('item')")
        unknown = set(raw) - {"item", "lhs", "rhs", "expr", "condition", "free", "note"}
        if unknown:
            raise TranscriptionError(f"{where}: item {raw['item']!r}: unknown key(s) {sorted(unknown)}")
        it = Item(eid, str(raw["item"]), free=tuple(raw.get("free") or ()), note=str(raw.get("note", "")), raw=raw)
        idx = it.index_notation
        for key in ("lhs", "rhs", "expr", "condition"):
            if key in raw and raw[key] is not None:
                try:
                    setattr(it, key, parse(str(raw[key]), names, index_notation=idx,
                                           where=f"{where}: equation ({eid}) item {it.item}.{key}"))
                except ParseError as exc:
                    raise TranscriptionError(str(exc)) from None
        if it.rhs is None and it.expr is None:
            raise TranscriptionError(f"{where}: equation ({eid}) item {it.item}: needs 'rhs' or 'expr'")
        if it.item in items:
            raise TranscriptionError(f"{where}: equation ({eid}): item {it.item!r} given twice")
        items[it.item] = it
    return Equation(eid, str(data.get("section", "")), str(data["latex"]), items,
                    list(data.get("transcription_notes") or []), path)


def equation_path(eid: str, paper_dir=PAPER_DIR) -> str:
    return os.path.join(paper_dir, "equations", f"eq{int(eid):02d}.yaml")


def load_equations(paper_dir=PAPER_DIR, ids=None) -> dict:
    names = set(load_symbols(paper_dir))
    paths = [equation_path(i, paper_dir) for i in ids] if ids else sorted(
        glob.glob(os.path.join(paper_dir, "equations", "eq*.yaml")))
    out = {}
    for path in paths:
        eq = load_equation(path, names)
        if eq.id in out:
            raise TranscriptionError(f"{path}: equation ({eq.id}) transcribed twice")
        out[eq.id] = eq
    return out


def load_parameters(paper_dir=PAPER_DIR) -> dict:
    return _load_yaml(os.path.join(paper_dir, "parameters.yaml"))


def load_claims(paper_dir=PAPER_DIR) -> list:
    data = _load_yaml(os.path.join(paper_dir, "claims.yaml"))
    return data["claims"]
