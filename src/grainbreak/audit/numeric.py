"""Numeric spot checks of the audit: random points and the evaluation of (possibly unevaluated)
sympy trees on numpy arrays, in complex arithmetic so that roots of negative numbers stay finite."""

from __future__ import annotations

import numpy as np
import sympy as sp

__all__ = ["N_POINTS", "REL_TOL", "rand_values", "ev", "rel_diff"]

N_POINTS = 7
REL_TOL = 1e-9


def rand_values(syms, rng, n=N_POINTS):
    """n random values of each symbol from rng, drawn in the order of the names: uniform on [0.5, 2] for a
    positive symbol, of random sign and magnitude in [0.2, 1] otherwise.  {symbol: array}."""
    vals = {}
    for s in sorted(syms, key=str):
        if s.is_positive:
            vals[s] = rng.uniform(0.5, 2.0, n)
        else:
            vals[s] = rng.uniform(0.2, 1.0, n) * rng.choice([-1.0, 1.0], n)
    return vals


_FUNCS = {"sin": np.sin, "cos": np.cos, "tan": np.tan, "asin": np.arcsin, "acos": np.arccos,
          "atan": np.arctan, "Abs": np.abs, "exp": np.exp, "log": np.log}


def _number(x):
    """A sympy number as a Python complex: integers and rationals by exact integer division (what
    complex(x) gives, without sympy's evalf), anything else through sympy."""
    if x.is_Integer:
        return complex(int(x))
    if x.is_Rational:
        return complex(int(x.p) / int(x.q))
    return complex(x)


def ev(expr, env, funcs=None):
    """Evaluate a (possibly unevaluated) sympy tree on numpy arrays (complex, so roots of
    negative numbers stay finite).  funcs: if given, the only functions allowed (TypeError else)."""
    if expr.is_Symbol:
        return env[expr]
    if expr.is_Number or expr in (sp.pi, sp.E):
        return _number(expr)
    if isinstance(expr, sp.Add):
        out = 0
        for a in expr.args:
            out = out + ev(a, env, funcs)
        return out
    if isinstance(expr, sp.Mul):
        out = 1
        for a in expr.args:
            out = out * ev(a, env, funcs)
        return out
    if isinstance(expr, sp.Pow):
        b, e = ev(expr.args[0], env, funcs), ev(expr.args[1], env, funcs)
        with np.errstate(all="ignore"):
            return np.power(np.asarray(b, dtype=complex), e)
    name = type(expr).__name__
    if name in _FUNCS and (funcs is None or isinstance(expr, funcs)):
        with np.errstate(all="ignore"):
            return _FUNCS[name](np.asarray(ev(expr.args[0], env, funcs), dtype=complex))
    raise TypeError(f"cannot evaluate {name}")


def rel_diff(a, b):
    """Largest relative difference |a - b| / max(|a|, |b|) over the points (complex); a point where both are 0
    counts 0."""
    a, b = np.asarray(a, dtype=complex), np.asarray(b, dtype=complex)
    scale = np.maximum(np.maximum(np.abs(a), np.abs(b)), 1e-300)
    d = np.abs(a - b) / scale
    both_zero = (np.abs(a) < 1e-300) & (np.abs(b) < 1e-300)
    return float(np.max(np.where(both_zero, 0.0, d)))
