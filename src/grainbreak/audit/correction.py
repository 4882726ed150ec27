"""The correction search: the smallest edit of the printed expression tree that makes an item agree
with its reference, confirmed by the same comparison.

A correction is a list of edits of the printed tree (the format, and how to rebuild the corrected
expression from it: grainbreak.audit.edits).  Tried in this order, the first that agrees wins:

1. one edit (a dropped or extra term, a sign, a factor, a power, a swapped symbol or index), cheapest
   first;
2. one edit and one overall factor c * R^a * k^b ... (fitted from the ratio of the two sides);
3. an overall factor alone; one missing additive term; a missing term under a square root;
4. two edits (two unrelated errors), pruned by the numbers of pass 1: each single edit changes the
   values at the random points by a vector; the PAIR_CHECKS pairs whose two changes, added, come
   closest to the reference are tried first (the sum is exact for edits of different terms of a
   sum), then the pairs among the PAIR_POOL single edits that alone come closest to the reference.
   At most PAIR_CHECKS + PAIR_POOL (PAIR_POOL - 1) / 2 pairs are built and measured; then one of
   the PAIR_POOL closest single edits with the one missing term (one or two terms expanded) it leaves.

Every candidate is measured at the same random points (grainbreak.audit.compare.Probe: the
reference is evaluated once), so a search costs one numeric evaluation of each candidate tree.
"""

from __future__ import annotations

import itertools

import numpy as np
import sympy as sp

from .compare import Probe, prepare
from .context import Expected
from .edits import Candidate, Edit, apply_edits, compatible, replace_at, tree_paths
from .indices import INDEX_NAMES
from .numeric import ev, rand_values, rel_diff

__all__ = ["FACTORS", "PAIR_POOL", "PAIR_CHECKS", "AGREE", "search_correction", "single_edits", "tree_paths", "replace_at"]

FACTORS = (sp.Integer(2), sp.Rational(1, 2), sp.sqrt(3), 1 / sp.sqrt(3), sp.Integer(3), sp.Rational(1, 3),
           sp.Integer(4), sp.Rational(1, 4), sp.Integer(-1))
#: pass 4: how many of the best single edits are combined in pairs, and how many pairs ranked by the
#: additive prediction are tried besides
PAIR_POOL = 12
PAIR_CHECKS = 60
#: a candidate agrees when its largest relative difference from the reference is below this
AGREE = 1e-9


def _describe(node):
    s = sp.sstr(node)
    return s if len(s) < 60 else s[:57] + "..."


class _Desc:
    """A description made when it is read: the nodes are printed (sstr) only for the candidate that
    wins, not for the hundreds that are tried."""

    def __init__(self, fmt, *nodes):
        self.fmt, self.nodes = fmt, nodes

    def __str__(self):
        return self.fmt.format(*map(_describe, self.nodes))


def single_edits(expr, names_in_expr, indices):
    """Every single edit of the printed tree, as Candidates (cost, description, edits)."""
    for path, node in tree_paths(expr):
        if isinstance(node, sp.Add) and len(node.args) > 1:
            args = node.args
            for i, a in enumerate(args):
                p = path + (i,)
                yield Candidate(1, _Desc("drop the term {} of {}", a, node), (Edit("drop_term", p),))
                yield Candidate(1, _Desc("flip the sign of the term {}", a), (Edit("negate_term", p),))
                for c in FACTORS:
                    if c == -1:
                        continue
                    yield Candidate(1, _Desc("multiply the term {} by " + str(c), a),
                                    (Edit("multiply_term", p, (("factor", c),)),))
            if len(args) > 2:
                for i, j in itertools.combinations(range(len(args)), 2):
                    yield Candidate(1.4, _Desc("drop the terms {} and {} of {}", args[i], args[j], node),
                                    (Edit("drop_term", path + (i,)), Edit("drop_term", path + (j,))))
        if isinstance(node, sp.Mul):
            for i, a in enumerate(node.args):
                if a.is_Number:
                    continue
                yield Candidate(1, _Desc("drop the factor {}", a), (Edit("drop_factor", path + (i,)),))
        if isinstance(node, sp.Pow) and node.args[1].is_Number and node.args[1] not in (-1,):
            e = node.args[1]
            for ne in (e * 2, e / 2, -e, sp.Integer(1)):
                if ne != e:
                    yield Candidate(1, _Desc("change the power {} to exponent " + str(ne), node),
                                    (Edit("set_exponent", path, (("exponent", ne),)),))
        if (node.is_Symbol and not node.is_integer) or isinstance(node, (sp.sin, sp.cos, sp.Function)) and not isinstance(node, sp.Pow):
            if node.is_Symbol or isinstance(node, (sp.sin, sp.cos)):
                yield Candidate(1, _Desc("square {}", node), (Edit("square", path),))
        if node.is_Symbol and not node.is_integer:
            for other in names_in_expr:
                if other != node and other.is_positive == node.is_positive:
                    yield Candidate(1.6, f"replace {node} by {other} (once)",
                                    (Edit("replace_symbol", path, (("by", other),)),))
        if node.is_Symbol and node.is_integer and node.name in INDEX_NAMES:
            for other in indices:
                if other != node.name:
                    yield Candidate(1.2, f"replace the index {node} by {other} (once)",
                                    (Edit("replace_index", path, (("by", sp.Symbol(other, integer=True)),)),))
    # a whole-index rename (e.g. kappa_j -> kappa_i)
    for a, b in itertools.permutations(indices, 2):
        if sp.Symbol(a, integer=True) in expr.free_symbols:
            yield Candidate(1, f"rename the index {a} to {b} on the right-hand side",
                            (Edit("rename_index", (), (("from", a), ("to", b))),))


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
    y = np.log(np.abs(r))
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    if np.max(np.abs(A @ coef - y)) > 1e-6 or np.max(np.abs(2 * coef[1:] - np.round(2 * coef[1:])), initial=0) > 1e-6:
        return None  # not a monomial with half-integer exponents (the exact test below would fail)
    exps = [sp.Rational(round(2 * c), 2) for c in coef[1:]]
    factor = sp.nsimplify(float(np.sign(r[0]) * np.exp(coef[0])), [sp.sqrt(3)], tolerance=1e-8)
    guess = sp.Mul(factor, *[s_**e for s_, e in zip(pos, exps)])
    check = ev(guess, env) * np.ones(n)
    if rel_diff(check, r) > 1e-8 or guess == 1:
        return None
    return guess


def _sqrt_completion(printed_expr, gap):
    """(41)-style: printed = P sqrt(num/den); the missing term of num that closes a gap in printed^2.
    Returns (the term, the complete_root edit) or (None, None)."""
    roots = [(path, node) for path, node in tree_paths(printed_expr)
             if isinstance(node, sp.Pow) and node.args[1] == sp.Rational(1, 2) and node.free_symbols]
    if len(roots) != 1:
        return None, None
    path, root = roots[0]
    arg = root.args[0]
    P2 = sp.cancel(sp.expand(printed_expr**2) / arg)
    extra = sp.factor(gap / P2)
    # the denominator as printed (X / d), not as sympy would normalise it
    dens = [a.args[0] for a in (arg.args if isinstance(arg, sp.Mul) else ()) if isinstance(a, sp.Pow) and a.args[1] == -1]
    den = sp.Mul(*dens) if dens else sp.Integer(1)
    add_num = sp.factor(extra * den)
    return add_num, Edit("complete_root", path, (("term", add_num),))


def _pair_order(singles, base, probe):
    """The pairs of single edits to try, most promising first: in 'equal' mode by the distance that the
    two changes, added, would leave (||a0 + (a_i - a0) + (a_j - a0) - b||, exact when the edits act on
    different terms of a sum), PAIR_CHECKS of them; then the pairs among the PAIR_POOL single edits that
    come closest to the reference alone.  Incompatible pairs (one node edited twice) are left out."""
    usable = [k for k, (_, m) in enumerate(singles) if m.resid is not None and m.values is not None]
    order = []
    if probe.mode == "equal" and base.values is not None and len(usable) > 1:
        ref = np.concatenate(probe.ref)
        W = np.array([singles[k][1].values for k in usable]) - (ref + base.values) / 2
        n2 = np.sum(np.abs(W) ** 2, axis=1)
        score = n2[:, None] + n2[None, :] + 2 * np.real(W @ W.conj().T)
        iu = np.triu_indices(len(usable), 1)
        best = np.argsort(score[iu], kind="stable")
        for t in best[:4 * PAIR_CHECKS]:
            order.append((usable[iu[0][t]], usable[iu[1][t]]))
    closer = sorted((singles[k][1].resid, k) for k in usable if base.resid is None or singles[k][1].resid < base.resid)
    pool = [k for _, k in closer[:PAIR_POOL]]
    seen, out = set(), []
    for a, b in order + sorted(itertools.combinations(pool, 2), key=lambda ab: singles[ab[0]][0].cost + singles[ab[1]][0].cost):
        key = (min(a, b), max(a, b))
        if key in seen or not compatible(singles[a][0].edits + singles[b][0].edits):
            continue
        seen.add(key)
        out.append((singles[a][0], singles[b][0]))
        if len(out) >= PAIR_CHECKS + PAIR_POOL * (PAIR_POOL - 1) // 2:
            break
    return out


def _missing_term(want, have):
    """The gap want - have if it is one or two terms once expanded (a missing additive term), else None."""
    gap = sp.expand(want) - sp.expand(have)
    if gap == 0 or len(sp.Add.make_args(gap)) > 2:
        return None
    return sp.factor(gap)


def _pairs(printed_expr, singles, probe):
    """Pass 4: two edits (module docstring)."""
    base = probe.measure(printed_expr)
    for a, b in _pair_order(singles, base, probe):
        try:
            tree = apply_edits(printed_expr, a.edits + b.edits)
            d = probe.measure(tree).d
        except Exception:  # noqa: BLE001  (a combination that breaks the expression)
            continue
        if d is not None and d < AGREE:
            return Candidate(a.cost + b.cost, f"{a.desc}; and {b.desc}", a.edits + b.edits, tree)
    if probe.mode != "equal" or len(probe.ec) != 1:
        return None
    # one edit and one missing term: the single edits that come closest, each with the gap it leaves
    (want,) = probe.ec.values()
    closer = sorted((m.resid, k) for k, (_, m) in enumerate(singles)
                    if m.resid is not None and (base.resid is None or m.resid < base.resid))
    for _, k in closer[:PAIR_POOL]:
        cand, m = singles[k]
        try:
            gap = _missing_term(want, sp.sympify(next(iter(m.pc.values()))))
        except Exception:  # noqa: BLE001
            continue
        if gap is not None:
            edits = cand.edits + (Edit("add_term", (), (("term", gap),)),)
            return Candidate(cand.cost + 1, f"{cand.desc}; and add the missing term {sp.sstr(gap)}", edits,
                             apply_edits(printed_expr, edits))
    return None


def search_correction(expected_comps, item, ctx, eid, printed_expr, mode, budget=6000, zero_plastic=False):
    """Smallest edit of the printed tree that makes it agree with the reference (module docstring).
    Returns a Candidate (description, edits, corrected tree) or None."""
    names_in_expr = sorted({s for s in printed_expr.free_symbols if not s.is_integer}, key=str)
    indices = sorted({s.name for s in printed_expr.free_symbols if s.is_integer} | set(item.free))
    ref = Expected(expected_comps, mode=mode, zero_plastic=zero_plastic)
    probe = Probe(ref, item, ctx, eid, mode, printed_expr)
    singles = []
    for cand in sorted(single_edits(printed_expr, names_in_expr, indices), key=lambda c: c.cost)[:budget]:
        try:  # pass 1: one edit alone
            cand.tree = apply_edits(printed_expr, cand.edits)
            m = probe.measure(cand.tree)
        except Exception:  # noqa: BLE001  (an edit that breaks the expression)
            continue
        if m.d is not None and m.d < AGREE:
            cand.desc = str(cand.desc)
            return cand
        singles.append((cand, m))
    if mode == "equal":  # pass 2: one edit and one overall factor c * R^a * k^b ...
        for cand, m in singles:
            f = _monomial_factor(m.pc, probe.ec, ctx)
            if f is not None:
                edits = cand.edits + (Edit("multiply", (), (("factor", f),)),)
                return Candidate(cand.cost + 1, f"{cand.desc}, and multiply by {sp.sstr(f)}", edits,
                                 apply_edits(printed_expr, edits))
    try:  # pass 3: an overall factor, a missing term
        pc, ec, _ = prepare(ref, item, ctx, eid, printed_expr)
        f = _monomial_factor(pc, ec, ctx) if mode == "equal" else None
        if f is not None:
            edits = (Edit("multiply", (), (("factor", f),)),)
            return Candidate(1, f"multiply the right-hand side by {sp.sstr(f)}", edits, apply_edits(printed_expr, edits))
        if len(ec) == 1:
            (k, want), = ec.items()
            have = sp.sympify(pc[k])
            if mode == "square":
                have = have * have
            gap = sp.factor(sp.expand(want) - sp.expand(have))
            if gap != 0 and len(sp.Add.make_args(sp.expand(gap))) <= 2:
                if mode == "square":
                    term, edit = _sqrt_completion(printed_expr, gap)
                    if term is not None:
                        return Candidate(1, f"add the missing term {sp.sstr(term)} to the numerator under the "
                                         "square root", (edit,), apply_edits(printed_expr, (edit,)))
                edits = (Edit("add_term", (), (("term", gap),)),)
                return Candidate(1, f"add the missing term {sp.sstr(gap)}", edits, apply_edits(printed_expr, edits))
    except Exception:  # noqa: BLE001
        pass
    return _pairs(printed_expr, singles, probe)  # pass 4: two edits
