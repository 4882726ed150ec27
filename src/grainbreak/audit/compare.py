"""The comparison core of the audit: a printed item and its reference as components, with plastic
parts zeroed where the reference has none; numeric spot checks and the exact (sympy) comparison."""

from __future__ import annotations

import itertools
from typing import NamedTuple

import numpy as np
import sympy as sp

from ..symbolic.symbols import S
from .indices import ctx_2_3, ctx_sec3, expand_index
from .numeric import N_POINTS, ev, rand_values, rel_diff

__all__ = ["NUMERIC_FUNCTIONS", "components", "idx_ctx", "prepare", "printed_components", "reference_components",
           "num_diff", "exact_equal", "Probe", "Measure"]

#: the functions the numeric spot checks evaluate (anything else: exact comparison only)
NUMERIC_FUNCTIONS = (sp.sin, sp.cos, sp.asin, sp.Abs, sp.tan)


def components(expr, item, ctx, idx_ctx):
    """Printed item (index notation or not) as {free-index tuple: component}."""
    free = list(item.free)
    if not free and not item.index_notation:
        return {(): expr}, []
    comps, problems = {}, []
    for values in itertools.product((1, 2), repeat=len(free)):
        c, pr = expand_index(expr, dict(zip(free, values)), idx_ctx)
        comps[tuple(values)] = c
        problems += pr
    return comps, sorted(set(problems))


def idx_ctx(eid):
    """The index-notation context of equation `eid` (grainbreak.audit.indices): Sec. 2.3's n, t for
    (19)-(22), else Sec. 3's n = (-sin, cos), t = (cos, sin), with fields of (x1, x2) for (1)-(4)."""
    n = int(eid)
    if 19 <= n <= 22:
        return ctx_2_3(None)
    c = ctx_sec3()
    if n in (1, 2, 3, 4):
        c["fields"] = True
    return c


def _fixer(expected):
    """Phi made explicit; the plastic parts zeroed where the reference has none (zero_plastic)."""
    zero = {}
    if expected.zero_plastic:
        for nm in ("eps_p", "eps_pn", "eps_pt", "kappa_p"):
            for a in (1, 2):
                zero[sp.Symbol(f"{nm}{a}", real=True)] = 0
                for b in (1, 2):
                    zero[sp.Symbol(f"{nm}{a}{b}", real=True)] = 0
    m = {**zero, sp.Symbol("Phi", real=True): S("N") / (2 * sp.pi)}
    return lambda e: sp.sympify(e).xreplace(m)


def printed_components(expected, item, ctx, eid, printed_expr):
    """(printed comps, index-notation problems), prepared for the comparison with `expected`."""
    idx = idx_ctx(eid)
    pc, problems = components(printed_expr, item, ctx, idx)
    fix = _fixer(expected)
    pc = {k: fix(v) for k, v in pc.items()}
    subs = idx.get("subs", {})
    if subs:
        pc = {k: sp.sympify(v).xreplace(subs) for k, v in pc.items()}
    return pc, problems


def reference_components(expected, item, ctx, eid, keys):
    """The reference as components (keys: the printed item's free-index tuples)."""
    exp = expected.expr
    if isinstance(exp, tuple) and exp[0] == "printed":
        src = exp[1]
        ec, _ = components(src.rhs, src, ctx, idx_ctx(eid))
    elif isinstance(exp, dict):
        ec = exp
    else:
        ec = {k: exp for k in keys} if keys else {(): exp}
    fix = _fixer(expected)
    return {k: fix(v) for k, v in ec.items()}


def prepare(expected, item, ctx, eid, printed_expr):
    """Return (printed comps, expected comps, problems) with plastic parts zeroed where the reference
    has none and Phi made explicit."""
    pc, problems = printed_components(expected, item, ctx, eid, printed_expr)
    return pc, reference_components(expected, item, ctx, eid, list(pc)), problems


def _fields(v):
    """Does v contain functions the numeric check cannot evaluate (fields of (1)-(7))?"""
    return isinstance(v, sp.Basic) and bool(v.atoms(sp.Function) - v.atoms(*NUMERIC_FUNCTIONS))


def _worst(A, B, mode):
    """Largest relative difference of candidate values A and reference values B (lists of arrays,
    one per component); X = 0 equations ('zero' modes) up to one constant factor."""
    if mode == "square":
        A = [a * a for a in A]
    if mode not in ("zero", "index-zero"):
        return max((rel_diff(a, b) for a, b in zip(A, B)), default=0.0)
    a, b = np.concatenate(A), np.concatenate(B)
    mask = np.abs(b) > 1e-300
    if not mask.any():
        return 0.0 if np.all(np.abs(a) < 1e-300) else 1.0
    c = (a[mask] / b[mask])[0]
    return rel_diff(a, c * b)


def num_diff(pc, ec, ctx, mode):
    """Numeric spot check of the printed components `pc` against the reference components `ec` at random
    points (ctx.rng): the largest relative difference (mode as in _worst), None where a field occurs."""
    syms = set()
    for d in (pc, ec):
        for v in d.values():
            syms |= sp.sympify(v).free_symbols
    if any(_fields(v) for v in list(pc.values()) + list(ec.values())):
        return None  # fields: exact comparison only
    env = rand_values(syms, ctx.rng)
    A = [ev(sp.sympify(pc.get(k, 0)), env) * np.ones(N_POINTS) for k in ec]
    B = [ev(sp.sympify(ec[k]), env) * np.ones(N_POINTS) for k in ec]
    return _worst(A, B, mode)


class _Points(dict):
    """Random values of the symbols, drawn on first use (in a deterministic order)."""

    def __init__(self, rng):
        super().__init__()
        self.rng = rng

    def __missing__(self, s):
        self[s] = v = rand_values([s], self.rng)[s]
        return v


class Measure(NamedTuple):
    """A candidate tree measured against the reference: largest relative difference, normalised
    distance ||a - b|| / ||b|| (None, None where it cannot be evaluated numerically), its components,
    its values at the probe's points (all components, concatenated)."""
    d: float | None
    resid: float | None
    pc: dict
    values: object


class Probe:
    """One item's reference prepared once and evaluated once at fixed random points, for the many
    candidate trees of the correction search: `measure(tree)` gives a Measure."""

    def __init__(self, expected, item, ctx, eid, mode, printed_expr):
        self.expected, self.item, self.ctx, self.eid, self.mode = expected, item, ctx, eid, mode
        pc, _ = printed_components(expected, item, ctx, eid, printed_expr)
        self.ec = reference_components(expected, item, ctx, eid, list(pc))
        syms = set()
        for v in list(pc.values()) + list(self.ec.values()):
            syms |= sp.sympify(v).free_symbols
        self.numeric = not any(_fields(v) for v in self.ec.values())
        self.env = _Points(ctx.rng)
        self.env.update(rand_values(syms, ctx.rng))
        self.ref = ([ev(sp.sympify(v), self.env) * np.ones(N_POINTS) for v in self.ec.values()]
                    if self.numeric else None)

    def measure(self, tree):
        pc, _ = printed_components(self.expected, self.item, self.ctx, self.eid, tree)
        if not self.numeric:
            return Measure(None, None, pc, None)
        try:
            A = [ev(sp.sympify(pc.get(k, 0)), self.env, NUMERIC_FUNCTIONS) * np.ones(N_POINTS) for k in self.ec]
        except TypeError:  # a field, or a function the numbers do not cover
            return Measure(None, None, pc, None)
        d = _worst(A, self.ref, self.mode)
        a, b = np.concatenate(A), np.concatenate(self.ref)
        if self.mode in ("zero", "index-zero"):
            return Measure(d, d, pc, a)
        resid = float(np.linalg.norm((a * a if self.mode == "square" else a) - b) / max(np.linalg.norm(b), 1e-300))
        return Measure(d, resid if np.isfinite(resid) else np.inf, pc, a)


def _plain_rational(d):
    """A rational function of its symbols with rational coefficients (no roots of numbers, no
    functions): after cancel it is 0 exactly when it vanishes identically, so simplify can be skipped."""
    return d.is_rational_function() and not any(p.base.is_number and not p.exp.is_Integer
                                                 for p in d.atoms(sp.Pow))


def _algebraic_zero(d):
    """Is d identically 0?  Decided without simplify for a rational function of symbols, of sin and
    cos of symbols (angles) and of one square root of an integer: sin, cos of each angle become s, c,
    the root becomes r, and the numerator is reduced modulo s^2 + c^2 - 1 and r^2 - n (a Groebner
    basis: the remainder is canonical, 0 exactly when d vanishes identically).  None if d is not of
    that form (then simplify decides)."""
    e = sp.expand_trig(d)
    fns = e.atoms(sp.Function)
    if any(not isinstance(f, (sp.sin, sp.cos)) or not f.args[0].is_Symbol for f in fns):
        return None
    roots = {p.base for p in e.atoms(sp.Pow) if p.base.is_number and not p.exp.is_Integer}
    if len(roots) > 1 or any(not (b.is_Integer and b > 0) for b in roots) or any(
            p.exp.q != 2 for p in e.atoms(sp.Pow) if p.base in roots):
        return None
    reps, relations = {}, []
    for th in sorted({f.args[0] for f in fns}, key=str):
        s_, c_ = sp.Dummy("s"), sp.Dummy("c")
        reps.update({sp.sin(th): s_, sp.cos(th): c_})
        relations.append((c_, c_**2 + s_**2 - 1))
    for n in roots:
        r = sp.Dummy("r")
        reps.update({p: r ** (2 * p.exp) for p in e.atoms(sp.Pow) if p.base == n})
        relations.append((r, r**2 - n))
    e = e.xreplace(reps)
    if not _plain_rational(e):
        return None
    num = sp.numer(sp.cancel(e))
    for var, rel in relations:
        num = sp.rem(sp.expand(num), rel, var)
    return sp.expand(num) == 0


def _branch_free(e):
    """Only rational operations, sin, cos, tan and roots of numbers: an expression whose values at
    the random points are its values (no branch of a root or an inverse function to choose)."""
    e = sp.sympify(e)
    return (not any(not isinstance(f, (sp.sin, sp.cos, sp.tan)) for f in e.atoms(sp.Function))
            and all(p.exp.is_Integer or p.base.is_number for p in e.atoms(sp.Pow)))


#: numeric difference beyond which two branch-free expressions are not equal (no exact test needed)
CLEARLY_DIFFERENT = 1e-3


def exact_equal(pc, ec, mode, d=None):
    """Exact comparison of the components (True, False, or None where sympy gives up).  d: the numeric
    difference, if known: when it is large and both sides are branch-free, False without sympy."""
    if (d is not None and d > CLEARLY_DIFFERENT and mode not in ("zero", "index-zero")
            and all(_branch_free(v) for v in list(pc.values()) + list(ec.values()))):
        return False
    try:
        for k in ec:
            a = sp.sympify(pc.get(k, 0))
            b = sp.sympify(ec[k])
            if mode == "square":
                a = a * a
            d = None
            if mode not in ("zero", "index-zero"):
                d = sp.cancel(sp.expand(a) - sp.expand(b))
                if d == 0:
                    continue
                if _plain_rational(d):
                    return False  # canonical (cancelled) and not 0: not identically 0
                zero = _algebraic_zero(d)
                if zero is not None:
                    if zero:
                        continue
                    return False
                d = sp.simplify(sp.expand(d))
            if d is None:
                r = sp.simplify(a / b) if b != 0 else (0 if sp.simplify(a) == 0 else 1)
                if not (r.is_number and r != 0):
                    return False
            elif d != 0:
                if sp.simplify(sp.expand_trig(d)) != 0:
                    return False
        return True
    except Exception:  # noqa: BLE001  (sympy gives up: the numeric check stands)
        return None
