"""The comparison core of the audit: a printed item and its reference as components, with plastic
parts zeroed where the reference has none; numeric spot checks and the exact (sympy) comparison."""

from __future__ import annotations

import itertools

import numpy as np
import sympy as sp

from ..symbolic.symbols import S
from .indices import ctx_2_3, ctx_sec3, expand_index
from .numeric import N_POINTS, ev, rand_values, rel_diff

__all__ = ["components", "idx_ctx", "prepare", "num_diff", "exact_equal"]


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
    n = int(eid)
    if 19 <= n <= 22:
        return ctx_2_3(None)
    c = ctx_sec3()
    if n in (1, 2, 3, 4):
        c["fields"] = True
    return c


def prepare(expected, item, ctx, eid, printed_expr):
    """Return (printed comps, expected comps, problems) with plastic parts zeroed where the reference
    has none and Phi made explicit."""
    idx = idx_ctx(eid)
    pc, problems = components(printed_expr, item, ctx, idx)
    exp = expected.expr
    if isinstance(exp, tuple) and exp[0] == "printed":
        src = exp[1]
        ec, _ = components(src.rhs, src, ctx, idx)
    elif isinstance(exp, dict):
        ec = exp
    else:
        ec = {k: exp for k in pc} if pc else {(): exp}
    zero = {}
    for nm in ("eps_p", "eps_pn", "eps_pt", "kappa_p"):
        for a in (1, 2):
            zero[sp.Symbol(f"{nm}{a}", real=True)] = 0
            for b in (1, 2):
                zero[sp.Symbol(f"{nm}{a}{b}", real=True)] = 0
    Phi = sp.Symbol("Phi", real=True)
    fix = lambda e: sp.sympify(e).xreplace({**zero, Phi: S("N") / (2 * sp.pi)})  # noqa: E731
    if not expected.zero_plastic:
        zero = {}
    pc = {k: fix(v) for k, v in pc.items()}
    ec = {k: fix(v) for k, v in ec.items()}
    subs = idx.get("subs", {})
    if subs:
        pc = {k: sp.sympify(v).xreplace(subs) for k, v in pc.items()}
    return pc, ec, problems


def num_diff(pc, ec, ctx, mode):
    syms = set()
    for d in (pc, ec):
        for v in d.values():
            syms |= sp.sympify(v).free_symbols
    if any(isinstance(v, sp.Basic) and v.atoms(sp.Function) - v.atoms(sp.sin, sp.cos, sp.asin, sp.Abs, sp.tan)
           for v in list(pc.values()) + list(ec.values())):
        return None  # fields: exact comparison only
    env = rand_values(syms, ctx.rng)
    worst = 0.0
    ratios = []
    for k in ec:
        a = ev(sp.sympify(pc.get(k, 0)), env) * np.ones(N_POINTS)
        b = ev(sp.sympify(ec[k]), env) * np.ones(N_POINTS)
        if mode == "square":
            a, b = a * a, b
        if mode in ("zero", "index-zero"):
            ratios.append((a, b))
            continue
        worst = max(worst, rel_diff(a, b))
    if ratios:  # X = 0 equations: equal up to one constant factor
        a = np.concatenate([r[0] for r in ratios])
        b = np.concatenate([r[1] for r in ratios])
        mask = np.abs(b) > 1e-300
        if not mask.any():
            return 0.0 if np.all(np.abs(a) < 1e-300) else 1.0
        c = (a[mask] / b[mask])[0]
        worst = rel_diff(a, c * b)
    return worst


def exact_equal(pc, ec, mode):
    try:
        for k in ec:
            a = sp.sympify(pc.get(k, 0))
            b = sp.sympify(ec[k])
            if mode == "square":
                a = a * a
            d = sp.simplify(sp.expand(sp.cancel(sp.expand(a) - sp.expand(b)))) if mode not in ("zero", "index-zero") else None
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
