"""Dimensional analysis of sympy expressions over the units of paper/symbols.yaml.

A dimension is a dict of exponents over the base units N and m (the paper's 3-D reading:
forces in N, lengths in m).  `dims(expr)` walks the tree and raises DimensionError where a sum
adds unlike quantities or a function gets a dimensioned argument.
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

import sympy as sp

from ..core.errors import DimensionError
from ..symbolic.parsing import parse

__all__ = ["BASE", "DimensionError", "parse_unit", "fmt", "dims", "table_from_symbols"]

BASE = ("N", "m")


@lru_cache(maxsize=None)
def parse_unit(text: str) -> tuple:
    """'N/m' -> (1, -1); '1' -> (0, 0); products, quotients and integer powers of N and m.  Each text
    is parsed once per process (the result is immutable: a tuple of Fractions): paper/symbols.yaml's 106
    units are 8 texts."""
    if text in ("1", "", None):
        return (Fraction(0), Fraction(0))
    expr = parse(str(text), BASE)
    d = {str(k): v for k, v in sp.powsimp(sp.expand_power_base(expr, force=True)).as_powers_dict().items()}
    if set(d) - set(BASE) - {"1"}:
        raise DimensionError(f"unit {text!r}: only products and powers of N and m are allowed")
    return tuple(Fraction(str(d.get(b, 0))) for b in BASE)


def fmt(d) -> str:
    """A dimension (exponents of N, m) as text: 'N·m^-1', or '1' for none."""
    parts = [f"{b}^{e}" if e != 1 else b for b, e in zip(BASE, d) if e != 0]
    return "·".join(parts) or "1"


def dims(expr, table: dict):
    """Dimension of expr; table maps symbol names (and function names of fields) to dimensions."""
    zero = (Fraction(0), Fraction(0))
    if expr.is_Number or expr in (sp.pi, sp.E):
        return zero
    if expr.is_Symbol:
        if expr.name not in table:
            raise DimensionError(f"no unit for symbol {expr.name}")
        return table[expr.name]
    if isinstance(expr, sp.Add):
        ds = [dims(a, table) for a in expr.args]
        for a, d in zip(expr.args, ds):
            if d != ds[0]:
                raise DimensionError(f"adds [{fmt(ds[0])}] ({expr.args[0]}) and [{fmt(d)}] ({a})")
        return ds[0]
    if isinstance(expr, sp.Mul):
        tot = [Fraction(0), Fraction(0)]
        for a in expr.args:
            d = dims(a, table)
            tot = [x + y for x, y in zip(tot, d)]
        return tuple(tot)
    if isinstance(expr, sp.Pow):
        b, e = expr.args
        if dims(e, table) != zero or not e.is_Number:
            if dims(b, table) == zero and dims(e, table) == zero:
                return zero
            raise DimensionError(f"exponent {e} of a dimensioned base")
        return tuple(x * Fraction(str(e)) for x in dims(b, table))
    if isinstance(expr, sp.Abs):
        return dims(expr.args[0], table)
    if isinstance(expr, sp.Function):
        name = type(expr).__name__
        if name in table:  # an indexed field or named function with a unit
            return table[name]
        for a in expr.args:
            if dims(a, table) != zero:
                raise DimensionError(f"{name} of a dimensioned argument [{fmt(dims(a, table))}]")
        return zero
    if isinstance(expr, sp.core.relational.Relational):
        l, r = dims(expr.lhs, table), dims(expr.rhs, table)
        if l != r:
            raise DimensionError(f"compares [{fmt(l)}] with [{fmt(r)}]")
        return l
    raise DimensionError(f"cannot take the dimension of {type(expr).__name__}")


def table_from_symbols(symbols: dict) -> dict:
    """{name: dimension} of the symbols' units (a symbol without a unit: dimensionless)."""
    return {name: parse_unit(str(spec.get("unit", "1"))) for name, spec in symbols.items()}
