"""The correction search: the smallest edit of the printed expression tree (a dropped or extra term,
a sign, a factor, a power, a swapped symbol or index, a missing term) that makes an item agree with
its reference, confirmed by the same comparison."""

from __future__ import annotations

import itertools

import numpy as np
import sympy as sp

from .compare import num_diff, prepare
from .context import Expected
from .indices import INDEX_NAMES
from .numeric import ev, rand_values, rel_diff

__all__ = ["FACTORS", "search_correction", "tree_paths", "replace_at"]


FACTORS = (sp.Integer(2), sp.Rational(1, 2), sp.sqrt(3), 1 / sp.sqrt(3), sp.Integer(3), sp.Rational(1, 3),
           sp.Integer(4), sp.Rational(1, 4), sp.Integer(-1))


def tree_paths(expr, path=()):
    yield path, expr
    for i, a in enumerate(expr.args):
        if isinstance(expr, (sp.Pow,)) and i == 1:
            continue
        yield from tree_paths(a, path + (i,))


def replace_at(expr, path, new):
    if not path:
        return new
    args = list(expr.args)
    args[path[0]] = replace_at(args[path[0]], path[1:], new)
    return expr.func(*args, evaluate=False) if isinstance(expr, (sp.Add, sp.Mul, sp.Pow)) else expr.func(*args)


def _describe(node):
    s = sp.sstr(node)
    return s if len(s) < 60 else s[:57] + "..."


def _edits(expr, names_in_expr, indices):
    """Single edits of the printed tree: (cost, description, new expression)."""
    for path, node in tree_paths(expr):
        if isinstance(node, sp.Add) and len(node.args) > 1:
            args = node.args
            for i, a in enumerate(args):
                rest = args[:i] + args[i + 1:]
                yield 1, f"drop the term {_describe(a)} of {_describe(node)}", replace_at(expr, path, sp.Add(*rest, evaluate=False) if len(rest) > 1 else rest[0])
                yield 1, f"flip the sign of the term {_describe(a)}", replace_at(expr, path, sp.Add(*(args[:i] + (sp.Mul(-1, a, evaluate=False),) + args[i + 1:]), evaluate=False))
                for c in FACTORS:
                    if c == -1:
                        continue
                    yield 1, f"multiply the term {_describe(a)} by {c}", replace_at(expr, path, sp.Add(*(args[:i] + (sp.Mul(c, a, evaluate=False),) + args[i + 1:]), evaluate=False))
            if len(args) > 2:
                for i, j in itertools.combinations(range(len(args)), 2):
                    rest = [a for k, a in enumerate(args) if k not in (i, j)]
                    yield 1.4, f"drop the terms {_describe(args[i])} and {_describe(args[j])} of {_describe(node)}", replace_at(expr, path, sp.Add(*rest, evaluate=False) if len(rest) > 1 else rest[0])
        if isinstance(node, sp.Mul):
            for i, a in enumerate(node.args):
                if a.is_Number:
                    continue
                rest = node.args[:i] + node.args[i + 1:]
                yield 1, f"drop the factor {_describe(a)}", replace_at(expr, path, sp.Mul(*rest, evaluate=False) if len(rest) > 1 else rest[0])
        if isinstance(node, sp.Pow) and node.args[1].is_Number and node.args[1] not in (-1,):
            b, e = node.args
            for ne in (e * 2, e / 2, -e, sp.Integer(1)):
                if ne != e:
                    yield 1, f"change the power {_describe(node)} to exponent {ne}", replace_at(expr, path, sp.Pow(b, ne, evaluate=False) if ne != 1 else b)
        if (node.is_Symbol and not node.is_integer) or isinstance(node, (sp.sin, sp.cos, sp.Function)) and not isinstance(node, sp.Pow):
            if node.is_Symbol or isinstance(node, (sp.sin, sp.cos)):
                yield 1, f"square {_describe(node)}", replace_at(expr, path, sp.Pow(node, 2, evaluate=False))
        if node.is_Symbol and not node.is_integer:
            for other in names_in_expr:
                if other != node and other.is_positive == node.is_positive:
                    yield 1.6, f"replace {node} by {other} (once)", replace_at(expr, path, other)
        if node.is_Symbol and node.is_integer and node.name in INDEX_NAMES:
            for other in indices:
                if other != node.name:
                    yield 1.2, f"replace the index {node} by {other} (once)", replace_at(expr, path, sp.Symbol(other, integer=True))
    # a whole-index rename (e.g. kappa_j -> kappa_i)
    for a, b in itertools.permutations(indices, 2):
        sa, sb = sp.Symbol(a, integer=True), sp.Symbol(b, integer=True)
        if sa in expr.free_symbols:
            yield 1, f"rename the index {a} to {b} on the right-hand side", expr.xreplace({sa: sb})


def _monomial_factor(cand_comps, ec, ctx):
    """If reference / candidate is c * prod(s^e) over the positive symbols (c from a small set,
    e half-integers), return that factor, else None."""
    syms = set()
    for v in list(cand_comps.values()) + list(ec.values()):
        syms |= sp.sympify(v).free_symbols
    pos = sorted((s for s in syms if s.is_positive), key=str)
    n = max(3 * (len(pos) + 1), 12)
    env = rand_values(syms, ctx.rng, n)
    ratios = []
    for k in ec:
        a = ev(sp.sympify(cand_comps.get(k, 0)), env) * np.ones(n)
        b = ev(sp.sympify(ec[k]), env) * np.ones(n)
        with np.errstate(all="ignore"):
            r = b / a
        if np.all(np.abs(b) < 1e-300) and np.all(np.abs(a) < 1e-300):
            continue
        if not np.all(np.isfinite(r)) or np.any(np.abs(r) < 1e-300) or np.max(np.abs(r.imag)) > 1e-9 * np.max(np.abs(r)):
            return None
        ratios.append(r.real)
    if not ratios:
        return None
    r = ratios[0]
    if any(np.max(np.abs(q - r)) > 1e-9 * np.max(np.abs(r)) for q in ratios[1:]):
        return None
    if np.any(np.sign(r) != np.sign(r[0])):
        return None
    A = np.column_stack([np.ones(n)] + [np.log(env[s_]) for s_ in pos])
    coef, *_ = np.linalg.lstsq(A, np.log(np.abs(r)), rcond=None)
    exps = [sp.Rational(round(2 * c), 2) for c in coef[1:]]
    factor = sp.nsimplify(float(np.sign(r[0]) * np.exp(coef[0])), [sp.sqrt(3)], tolerance=1e-8)
    guess = sp.Mul(factor, *[s_**e for s_, e in zip(pos, exps)])
    check = ev(guess, env) * np.ones(n)
    if rel_diff(check, r) > 1e-8 or guess == 1:
        return None
    return guess


def _sqrt_completion(printed_expr, gap):
    """(41)-style: printed = P sqrt(num/den); the missing term of num that closes a gap in printed^2."""
    roots = [node for _, node in tree_paths(printed_expr)
             if isinstance(node, sp.Pow) and node.args[1] == sp.Rational(1, 2) and node.free_symbols]
    if len(roots) != 1:
        return None, None
    root = roots[0]
    arg = root.args[0]
    P2 = sp.cancel(sp.expand(printed_expr**2) / arg)
    extra = sp.factor(gap / P2)
    # the numerator and denominator as printed (X / d), not as sympy would normalise them
    dens = [a.args[0] for a in (arg.args if isinstance(arg, sp.Mul) else ()) if isinstance(a, sp.Pow) and a.args[1] == -1]
    den = sp.Mul(*dens) if dens else sp.Integer(1)
    num = sp.Mul(*[a for a in arg.args if not (isinstance(a, sp.Pow) and a.args[1] == -1)], evaluate=False) \
        if dens else arg
    add_num = sp.factor(extra * den)
    new_arg = sp.Mul(sp.Add(num, add_num, evaluate=False), sp.Pow(den, -1, evaluate=False), evaluate=False)
    for path, node in tree_paths(printed_expr):
        if node is root or node == root:
            return add_num, replace_at(printed_expr, path, sp.Pow(new_arg, sp.Rational(1, 2), evaluate=False))
    return add_num, None


def search_correction(expected_comps, item, ctx, eid, printed_expr, mode, budget=6000, zero_plastic=False):
    """Smallest edit of the printed expression -- one edit, or one edit plus one overall factor
    c * R^a * k^b..., or one missing additive term -- that makes it agree with the reference.
    Returns (description, corrected expression or None)."""
    names_in_expr = sorted({s for s in printed_expr.free_symbols if not s.is_integer}, key=str)
    indices = sorted({s.name for s in printed_expr.free_symbols if s.is_integer} | set(item.free))
    ref = Expected(expected_comps, mode=mode, zero_plastic=zero_plastic)
    edits = sorted(_edits(printed_expr, names_in_expr, indices), key=lambda t: t[0])[:budget]
    prepared = []
    for cost, desc, cand in edits:  # pass 1: one edit alone
        try:
            pc, ec, _ = prepare(ref, item, ctx, eid, cand)
            d = num_diff(pc, ec, ctx, mode)
        except Exception:  # noqa: BLE001  (an edit that breaks the expression)
            continue
        if d is not None and d < 1e-9:
            return desc, cand
        prepared.append((desc, cand, pc, ec))
    if mode == "equal":  # pass 2: one edit and one overall factor c * R^a * k^b ...
        for desc, cand, pc, ec in prepared:
            f = _monomial_factor(pc, ec, ctx)
            if f is not None:
                return f"{desc}, and multiply by {sp.sstr(f)}", sp.Mul(f, cand)
    try:
        pc, ec, _ = prepare(ref, item, ctx, eid, printed_expr)
        f = _monomial_factor(pc, ec, ctx) if mode == "equal" else None
        if f is not None:
            return f"multiply the right-hand side by {sp.sstr(f)}", sp.Mul(f, printed_expr)
        if len(ec) == 1:
            (k, want), = ec.items()
            have = sp.sympify(pc[k])
            if mode == "square":
                have = have * have
            gap = sp.factor(sp.expand(want) - sp.expand(have))
            if gap != 0 and len(sp.Add.make_args(sp.expand(gap))) <= 2:
                if mode == "square":
                    term, corrected = _sqrt_completion(printed_expr, gap)
                    if term is not None:
                        return f"add the missing term {sp.sstr(term)} to the numerator under the square root", corrected
                return f"add the missing term {sp.sstr(gap)}", sp.Add(printed_expr, gap, evaluate=False)
    except Exception:  # noqa: BLE001
        pass
    return None, None
