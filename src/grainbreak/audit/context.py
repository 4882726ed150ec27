"""What a check needs: the derivation's expressions, the symbols with their units and LaTeX names,
the transcribed equations; and the reference a printed item is compared with."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..paper import units
from ..symbolic.symbols import S
from .indices import FIELD_UNITS

__all__ = ["Expected", "Context", "sub"]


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
    def __init__(self, derived: dict, symbols: dict, equations: dict):
        self.d = derived
        self.symbols = symbols
        self.names = list(symbols)
        self.eqs = equations
        self.units = units.table_from_symbols(symbols)
        for f, u in FIELD_UNITS.items():
            if u is not None:
                self.units[f] = units.parse_unit(u)
        self.rng = np.random.default_rng(20150210)
        self.latex_names = {S(k): str(v.get("latex", k)) for k, v in symbols.items()}

    def printed(self, eid, item, side="rhs"):
        it = self.eqs[eid].items[item]
        return getattr(it, side) if getattr(it, side) is not None else it.expr


def sub(expr, mapping):
    return expr.xreplace({S(k) if isinstance(k, str) else k: v for k, v in mapping.items()})
