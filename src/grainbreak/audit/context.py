"""What a check needs: the derivation's expressions, the symbols with their units and LaTeX names,
the transcribed equations; and the reference a printed item is compared with."""

from __future__ import annotations

import copy
import zlib
from dataclasses import dataclass, field

import numpy as np

from ..paper import units
from ..symbolic.symbols import S
from .indices import FIELD_UNITS

__all__ = ["Expected", "Context", "sub", "SEED"]

SEED = 20150210


@dataclass
class Expected:
    expr: object = None  # reference for the printed rhs (or lhs - rhs in mode 'zero')
    reference: str = ""
    mode: str = "equal"  # equal | square (sign-free) | zero (X = 0 up to a constant factor) | exact
    assumptions: list = field(default_factory=list)
    status: str | None = None  # preset status (definitions, conventions)
    evidence: str = ""
    zero_plastic: bool = False  # the reference has no plastic parts: compare the elastic case


class Context:
    """What every check reads: the derivation's expressions (`d`), the symbols with their units and LaTeX
    names, the transcribed equations (`eqs`), and the random stream of the numeric spot checks (`rng`)."""

    def __init__(self, derived: dict, symbols: dict, equations: dict):
        self.d = derived
        self.symbols = symbols
        self.names = list(symbols)
        self.eqs = equations
        self.units = units.table_from_symbols(symbols)
        for f, u in FIELD_UNITS.items():
            if u is not None:
                self.units[f] = units.parse_unit(u)
        self.rng = np.random.default_rng(SEED)
        self.latex_names = {S(k): str(v.get("latex", k)) for k, v in symbols.items()}

    def view(self, eids):
        """This context with only the equations `eids` readable (a reference builder sees the
        printed equations it declares it reads, grainbreak.audit.references.reads, and no other)."""
        out = copy.copy(self)
        out.eqs = {e: self.eqs[e] for e in eids}
        return out

    def seed(self, eid, item):
        """Random points of one item's check drawn from its own stream (seeded by the equation id and
        item name): an item's entry does not depend on which items were checked before it, so it
        can be checked alone (grainbreak audit, the per-item cache) with the pipeline's result."""
        self.rng = np.random.default_rng([SEED, zlib.crc32(f"{eid}/{item}".encode())])


def sub(expr, mapping):
    """expr with the keys of `mapping` (symbol names or sympy objects) replaced by its values (xreplace)."""
    return expr.xreplace({S(k) if isinstance(k, str) else k: v for k, v in mapping.items()})
