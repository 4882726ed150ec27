"""Index notation of the printed equations of Secs. 1-3: components for given free-index values,
Einstein summation over the dummy indices, the vectors n, t of each section."""

from __future__ import annotations

import itertools
from functools import lru_cache

import sympy as sp

from ..symbolic.symbols import S

__all__ = ["THC", "X1", "X2", "FIELD_UNITS", "INDEX_NAMES", "is_index", "substitute_components", "expand_index",
           "ctx_2_3", "ctx_sec3", "integrate_period"]

THC = S("theta_c")
X1, X2 = sp.symbols("x1 x2", real=True)

# dimensions of the index-notation fields (2-D: stress = force per length, couple stress = force)
FIELD_UNITS = {"n": "1", "t": "1", "u": "m", "u_a": "m", "u_b": "m", "du": "m", "eps": "1", "eps_p": "1",
               "eps_pn": "1", "eps_pt": "1", "kappa": "1/m", "kappa_p": "1/m", "sigma": "N/m", "mu": "N",
               "d_eps_p": "1", "d_kappa_p": "1/m", "delta": "1", "e3": "1", "Int": None, "D": None, "Diff": None}
INDEX_NAMES = ("i", "j", "k", "l")


def _wallis(a, b):
    """int_0^2pi sin^a cos^b for even a = 2m, b = 2n: 2 pi (2m)! (2n)! / (4^(m+n) m! n! (m+n)!)."""
    m, n = a // 2, b // 2
    f = sp.factorial
    return 2 * sp.pi * f(2 * m) * f(2 * n) / (4 ** (m + n) * f(m) * f(n) * f(m + n))


@lru_cache(maxsize=4096)
def integrate_period(expr, x=THC):
    """int_0^2pi expr dx, exactly.  A polynomial in sin(x), cos(x) with coefficients free of x (the
    integrals of Sec. 3) is integrated term by term with Wallis' formula -- the value sympy's
    integrate gives, without its general machinery; anything else goes to sympy's integrate.  Cached:
    the candidates of a correction search share most of their integrals."""
    expanded = sp.expand(expr)
    out = []
    for term in sp.Add.make_args(expanded):
        a = b = 0
        rest = []
        for f in sp.Mul.make_args(term):
            base, e = f.as_base_exp()
            if base == sp.sin(x) and e.is_Integer and e > 0:
                a += int(e)
            elif base == sp.cos(x) and e.is_Integer and e > 0:
                b += int(e)
            elif x in f.free_symbols:
                return sp.integrate(expanded, (x, 0, 2 * sp.pi))
            else:
                rest.append(f)
        if a % 2 == 0 and b % 2 == 0:
            out.append(sp.Mul(*rest) * _wallis(a, b))
    return sp.Add(*out)


def is_index(s):
    """Is s an index (i, j, k, l: an integer Symbol named in INDEX_NAMES)?"""
    return s.is_Symbol and s.name in INDEX_NAMES and s.is_integer


def substitute_components(expr, assign, ctx):
    """Replace indices by 1/2 and indexed objects by components (after assign)."""
    if is_index(expr):
        return sp.Integer(assign[expr.name])
    if not expr.args:
        return expr
    name = type(expr).__name__
    args = [substitute_components(a, assign, ctx) for a in expr.args]
    if name == "delta":
        return sp.Integer(1 if args[0] == args[1] else 0)
    if name == "e3":
        return sp.Integer({(1, 2): 1, (2, 1): -1}.get((int(args[0]), int(args[1])), 0))
    if name in ("n", "t"):
        return ctx["n" if name == "n" else "t"][int(args[0]) - 1]
    if name == "Int":
        return integrate_period(args[0])
    if name == "D":
        return sp.diff(args[0], (X1, X2)[int(args[1]) - 1])
    if name == "Diff":
        return sp.Function("Diff")(*args)
    if name in FIELD_UNITS:
        comp = "".join(str(int(a)) for a in args)
        if ctx.get("fields"):
            return sp.Function(f"{name}{comp}", real=True)(X1, X2)
        return sp.Symbol(f"{name}{comp}", real=True)
    return expr.func(*args)


def expand_index(expr, free: dict, ctx):
    """Component of an index-notation expression for the free-index values `free`, summing each
    monomial over the dummy indices it contains (Einstein convention).  Returns (value, problems)."""
    expanded = sp.expand(expr)
    problems = []
    total = 0
    for term in sp.Add.make_args(expanded):
        counts = {}

        def count(e):
            if is_index(e):
                counts[e.name] = counts.get(e.name, 0) + 1
            for a in e.args:
                count(a)

        count(term)
        dummies = [k for k in counts if k not in free]
        for k in dummies:
            if counts[k] != 2:
                problems.append(f"index {k} appears {counts[k]} time(s) in a term and is not free")
        for k in free:
            if counts.get(k, 0) != 1:
                problems.append(f"free index {k} appears {counts.get(k, 0)} time(s) in a term")
        for values in itertools.product((1, 2), repeat=len(dummies)):
            assign = {**free, **dict(zip(dummies, values))}
            total += substitute_components(term, assign, ctx)
    return total, sorted(set(problems))


def ctx_2_3(ctx):
    """The context of Sec. 2.3's index notation ((19)-(22)): n = (n_x, n_y), t = (n_y, -n_x), and the
    components of u_a, u_b, du renamed ua_x, ..., du_y.  The argument is not used."""
    subs = {S("t_x"): S("n_y"), S("t_y"): -S("n_x")}
    for fld, name in (("u_a", "ua"), ("u_b", "ub"), ("du", "du")):
        for k, axis in ((1, "x"), (2, "y")):
            subs[sp.Symbol(f"{fld}{k}", real=True)] = S(f"{name}_{axis}" if fld != "du" else f"du_{axis}")
    return {"n": (S("n_x"), S("n_y")), "t": (S("n_y"), -S("n_x")), "subs": subs}


def ctx_sec3():
    """The context of Sec. 3's index notation: n = (-sin theta_c, cos theta_c), t = (cos theta_c, sin theta_c)."""
    return {"n": (-sp.sin(THC), sp.cos(THC)), "t": (sp.cos(THC), sp.sin(THC))}
