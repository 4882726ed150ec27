"""The files of paper/ read and checked without sympy: symbols, equations (1)-(57), parameters.

The shape of every file (keys, names, one item per name) and every formula's grammar
(grainbreak.symbolic.grammar) are checked here, with errors that name the file and the item, so
that the workflow validates the whole transcription when it is parsed, before any job and without
importing sympy.  `read_equation(path, names, parse_fn)` reads one equation file; the sympy forms of
the items come from grainbreak.paper.transcription, which passes the restricted sympy parser.
"""

from __future__ import annotations

import glob
import math
import os
from dataclasses import dataclass, field

from ..core.errors import ParseError, TranscriptionError
from ..core.paths import PAPER_DIR
from ..core.yamlio import read_yaml
from ..model.parameters import MODEL_PARAMETERS
from ..symbolic.grammar import check

__all__ = ["TranscriptionError", "PAPER_DIR", "EQUATIONS", "PRINTED_USED", "ITEM_KEYS", "Item", "Equation",
           "read_paper_yaml", "load_symbols", "read_equation", "equation_path", "equation_paths", "check_equation",
           "load_parameters", "validate_paper", "PARAMETER_NAMES"]

#: the numbered equations of the paper, one file each
EQUATIONS = 57
#: the equations the printed closed forms are built from (grainbreak.paper.printed; the DAG depends on
#: these files and nothing else)
PRINTED_USED = ("34", "35", "36", "37", "41", "43")
ITEM_KEYS = ("item", "lhs", "rhs", "expr", "condition", "free", "note", "latex")


def read_paper_yaml(path):
    """A YAML file of paper/ (TranscriptionError naming the file if it is missing or not YAML)."""
    return read_yaml(path, TranscriptionError, _rel(path))


def _rel(path):
    return os.path.relpath(path)


def load_symbols(paper_dir=PAPER_DIR) -> dict:
    """paper/symbols.yaml's symbols, checked: {name: {latex, unit, meaning}}; TranscriptionError naming the file
    and the symbol."""
    path = os.path.join(paper_dir, "symbols.yaml")
    data = read_paper_yaml(path)
    if not isinstance(data, dict) or not isinstance(data.get("symbols"), dict):
        raise TranscriptionError(f"{_rel(path)}: needs a mapping 'symbols' (name: {{latex, unit, meaning}})")
    for name, spec in data["symbols"].items():
        if not isinstance(name, str) or not name.isidentifier() or name.startswith("_"):
            raise TranscriptionError(f"{_rel(path)}: symbols.{name!r}: a symbol name must be a Python-style "
                                     "identifier (letters, digits, _; not starting with _)")
        if not isinstance(spec, dict) or not isinstance(spec.get("unit"), str):
            raise TranscriptionError(f"{_rel(path)}: symbols.{name}: must be a mapping with a 'unit' string "
                                     "(N, m, products and powers, or 1)")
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


def read_equation(path, names, parse_fn, data=None) -> Equation:
    """One equation file, its shape checked; each formula goes through parse_fn(text, names,
    index_notation=..., where=...) (the grammar check, or the sympy parser) and the items hold what it
    returns.  data: the file's YAML content, if already read.  TranscriptionError names the file, the
    equation and the item."""
    data = read_paper_yaml(path) if data is None else data
    where = os.path.relpath(path)
    if not isinstance(data, dict):
        raise TranscriptionError(f"{where}: must be a mapping")
    for key in ("id", "latex", "items"):
        if key not in data:
            raise TranscriptionError(f"{where}: missing key {key!r}")
    eid = str(data["id"])
    stem = os.path.splitext(os.path.basename(path))[0]
    if stem.startswith("eq") and stem[2:].isdigit() and eid != str(int(stem[2:])):
        raise TranscriptionError(f"{where}: id {eid!r} does not match the file name (allowed: {int(stem[2:])!r})")
    if not isinstance(data["items"], list) or not data["items"]:
        raise TranscriptionError(f"{where}: equation ({eid}): 'items' must be a non-empty list of items")
    items = {}
    for k, raw in enumerate(data["items"]):
        if not isinstance(raw, dict) or "item" not in raw:
            raise TranscriptionError(f"{where}: items[{k}] needs a name ('item')")
        unknown = set(raw) - set(ITEM_KEYS)
        if unknown:
            raise TranscriptionError(f"{where}: equation ({eid}) item {raw['item']!r}: unknown key(s) "
                                     f"{sorted(unknown)}; allowed: " + " ".join(ITEM_KEYS))
        it = Item(eid, str(raw["item"]), free=tuple(raw.get("free") or ()), note=str(raw.get("note", "")), raw=raw)
        idx = it.index_notation
        for key in ("lhs", "rhs", "expr", "condition"):
            if key in raw and raw[key] is not None:
                try:
                    setattr(it, key, parse_fn(str(raw[key]), names, index_notation=idx,
                                           where=f"{where}: equation ({eid}) item {it.item}.{key}"))
                except ParseError as exc:
                    raise TranscriptionError(str(exc)) from None
        if raw.get("rhs") is None and raw.get("expr") is None:
            raise TranscriptionError(f"{where}: equation ({eid}) item {it.item}: needs 'rhs' or 'expr'")
        if it.item in items:
            raise TranscriptionError(f"{where}: equation ({eid}): item {it.item!r} given twice")
        items[it.item] = it
    return Equation(eid, str(data.get("section", "")), str(data["latex"]), items,
                    list(data.get("transcription_notes") or []), path)


def equation_path(eid: str, paper_dir=PAPER_DIR) -> str:
    """The file of equation `eid`: paper/equations/eqNN.yaml."""
    return os.path.join(paper_dir, "equations", f"eq{int(eid):02d}.yaml")


def equation_paths(paper_dir=PAPER_DIR, ids=None) -> list:
    """The equation files: of the given ids, or every paper/equations/eq*.yaml (sorted)."""
    if ids:
        return [equation_path(i, paper_dir) for i in ids]
    return sorted(glob.glob(os.path.join(paper_dir, "equations", "eq*.yaml")))


def check_equation(path, names, data=None) -> Equation:
    """One equation file checked without sympy (its items hold None for every formula); data: its YAML
    content, if already read."""
    return read_equation(path, names, check, data)


PARAMETER_NAMES = MODEL_PARAMETERS


def load_parameters(paper_dir=PAPER_DIR) -> dict:
    """paper/parameters.yaml, checked: every printed value a finite number, every relation a
    restricted expression over the parameter names and alpha, beta."""

    path = os.path.join(paper_dir, "parameters.yaml")
    where = _rel(path)
    data = read_paper_yaml(path)
    if not isinstance(data, dict):
        raise TranscriptionError(f"{where}: must be a mapping (printed, figure_sets, listed_parameters, not_printed)")
    for key in ("printed", "listed_parameters"):
        if not isinstance(data.get(key), list):
            raise TranscriptionError(f"{where}: {key}: missing or not a list")
    bad = [x for x in data["listed_parameters"] + list(data.get("not_printed") or []) if x not in PARAMETER_NAMES]
    if bad:
        raise TranscriptionError(f"{where}: listed_parameters: unknown {bad!r}; allowed: {' '.join(PARAMETER_NAMES)}")
    for k, row in enumerate(data["printed"]):
        if not isinstance(row, dict) or row.get("symbol") not in PARAMETER_NAMES:
            sym = row.get("symbol") if isinstance(row, dict) else row
            raise TranscriptionError(f"{where}: printed[{k}].symbol = {sym!r}: must be one of {' '.join(PARAMETER_NAMES)}")
        if "value" in row:
            v = row["value"]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise TranscriptionError(f"{where}: printed[{k}] ({row['symbol']}).value = {v!r}: must be a finite number")
            if not isinstance(row.get("unit"), str):
                raise TranscriptionError(f"{where}: printed[{k}] ({row['symbol']}).unit: missing (a string, '' if none)")
        elif "relation" in row:
            try:
                check(str(row["relation"]), PARAMETER_NAMES + ("alpha", "beta"),
                      where=f"{where}: printed[{k}] ({row['symbol']}).relation")
            except ParseError as exc:
                raise TranscriptionError(str(exc)) from None
        else:
            raise TranscriptionError(f"{where}: printed[{k}] ({row['symbol']}): needs 'value' or 'relation'")
    for name, spec in (data.get("figure_sets") or {}).items():
        if not isinstance(spec, dict):
            raise TranscriptionError(f"{where}: figure_sets.{name}: must be a mapping")
        for sym, v in spec.items():
            if isinstance(v, dict):
                x = v.get("value")
                xs = x if isinstance(x, list) and x else [x]
                if any(isinstance(y, bool) or not isinstance(y, (int, float)) or not math.isfinite(y) or y <= 0
                       for y in xs):
                    raise TranscriptionError(f"{where}: figure_sets.{name}.{sym}.value = {x!r}: must be a finite "
                                             "number > 0 (or a list of them)")
    return data


def validate_paper(paper_dir=PAPER_DIR) -> None:
    """The transcription, checked before any job and without sympy: the symbols, the shape of every
    equation file and the grammar of every formula (the restricted parser accepts exactly what this
    accepts), the parameters (the claims file is checked by grainbreak.audit.claims_file).
    TranscriptionError names the file and the item (equation id, key)."""
    missing = [equation_path(str(i), paper_dir) for i in range(1, EQUATIONS + 1)
               if not os.path.exists(equation_path(str(i), paper_dir))]
    if missing:
        raise TranscriptionError(f"{_rel(missing[0])}: file not found (equations (1)-({EQUATIONS}) each have a file "
                                 "paper/equations/eqNN.yaml)")
    names = set(load_symbols(paper_dir))
    seen = {}
    for path in equation_paths(paper_dir):
        eq = check_equation(path, names)
        if eq.id in seen:
            raise TranscriptionError(f"{path}: equation ({eq.id}) transcribed twice")
        seen[eq.id] = path
    load_parameters(paper_dir)
