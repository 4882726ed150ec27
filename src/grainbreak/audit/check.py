"""The audit: every printed equation item checked against the derivation or against the
equations it claims to follow from.

For each item of paper/equations/*.yaml a reference ("expected") expression is built -- from the
derivation artefact (Sec. 2.4), from the contact laws and kinematics in code (Secs. 1-3), or from
other printed equations (steps of the paper's own argument).  The printed item is then compared
three ways: exact symbolic comparison (cancel of the difference), numeric spot checks at random
parameters, and a dimension check of both sides.  Where it differs, `search_correction` looks
for the smallest edit of the printed tree (a dropped or extra term, a sign, a factor, a power, a
swapped symbol or index) that makes it hold, and confirms the corrected form exactly.
"""

from __future__ import annotations

import sympy as sp

from ..paper import units
from ..symbolic.parsing import parse
from .compare import exact_equal, num_diff, prepare
from .context import Context
from .correction import search_correction
from .edits import to_dicts
from .entry import STATUSES, Entry
from .latex_view import corrected_views, printed_latex
from .numeric import N_POINTS, REL_TOL
from .references import REFERENCES, reads

__all__ = ["STATUSES", "check_item", "run", "dimension", "printed_tree"]


def dimension(item, ctx):
    """The dimension check of one item's sides over ctx.units: (text for the entry, problem or None), the
    problem 'lhs-rhs' where the two sides differ, or the DimensionError's message; index notation is not checked."""
    try:
        parts = []
        for side in ("lhs", "rhs", "expr", "condition"):
            e = getattr(item, side)
            if e is None or item.index_notation:
                continue
            parts.append(units.dims(e, ctx.units))
        if item.index_notation:
            return "not checked (index notation)", None
        if len(parts) >= 2 and any(p != parts[0] for p in parts[:2]):
            return f"left [{units.fmt(parts[0])}] != right [{units.fmt(parts[1])}]", "lhs-rhs"
        return f"[{units.fmt(parts[0])}]" if parts else "", None
    except units.DimensionError as exc:
        return f"inconsistent: {exc}", str(exc)


def printed_tree(item, ctx, zero_equation=False):
    """The printed right-hand side (or expr) parsed with evaluate=False: the tree the correction
    edits refer to (grainbreak.audit.edits); `lhs - rhs` for the balance equations."""
    def tree(key):
        return parse(str(item.raw[key]), ctx.names, index_notation=item.index_notation, evaluate=False)

    rhs = tree("rhs") if item.raw.get("rhs") is not None else tree("expr")
    if zero_equation:
        return sp.Add(tree("lhs"), sp.Mul(-1, rhs, evaluate=False), evaluate=False)
    return rhs


def check_item(eq, item, ctx) -> Entry:
    """The entry of one printed item.  Whatever the transcription holds, the result is an entry:
    an item the check cannot evaluate (e.g. a scalar where an index belongs) is `inconsistent`, with
    the reason in its evidence."""
    ctx.seed(eq.id, item.item)
    raw = item.raw
    printed_txt = (f"{raw['lhs']} = " if raw.get("lhs") is not None else "") + str(raw.get("rhs", raw.get("expr")))
    base = dict(id=eq.id, item=item.item, printed=printed_txt, printed_latex="", corrected=None,
                corrected_latex=None, dimension="", max_rel_diff=None, assumptions=[],
                transcription_notes=list(eq.transcription_notes), note=item.note, method=[],
                paper_latex=str(raw.get("latex", "")).strip())
    try:
        return _check(eq, item, ctx, base)
    except Exception as exc:  # noqa: BLE001  (a strange transcription is an entry, never a traceback)
        why = " ".join(str(exc).split()) or type(exc).__name__
        return Entry(status="inconsistent", evidence=f"the check cannot evaluate this item as transcribed "
                     f"({type(exc).__name__}: {why})", reference="", **base)


def _check(eq, item, ctx, base) -> Entry:
    builder = REFERENCES.get((eq.id, item.item))
    zero_equation = builder is not None and getattr(builder, "zero_equation", False)
    printed_expr = item.rhs if item.rhs is not None else item.expr
    if zero_equation:
        printed_expr = sp.Add(item.lhs, sp.Mul(-1, item.rhs, evaluate=False), evaluate=False)
    names = ctx.latex_names
    try:
        tree = printed_tree(item, ctx, zero_equation)
    except Exception:  # noqa: BLE001  (an item built past the parser: its parsed form is all there is)
        tree = printed_expr
    # the printed tree in its own order of terms and factors (grainbreak.audit.latex_view)
    base["printed_latex"] = printed_latex(item.lhs, tree, names, zero_equation)
    dim_text, dim_problem = dimension(item, ctx)
    base["dimension"] = dim_text
    if builder is None:
        return Entry(status="unverifiable", evidence="no reference is known for this item", reference="",
                     **base)
    exp = builder(ctx.view(reads(eq.id, item.item)))
    base["assumptions"] = exp.assumptions
    if exp.status:
        status = exp.status
        if dim_problem and status == "consistent":
            status = "unit"
        return Entry(status=status, evidence=exp.evidence + (f"; dimension: {dim_text}" if dim_text else ""),
                     reference=exp.reference, **{**base, "method": ["dimension"]})
    mode = exp.mode
    cmp_mode = "zero" if mode == "index-zero" else ("equal" if mode in ("index", "equal") else mode)
    pc, ec, problems = prepare(exp, item, ctx, eq.id, printed_expr)
    d = num_diff(pc, ec, ctx, "index-zero" if mode == "index-zero" else cmp_mode)
    exact = exact_equal(pc, ec, "index-zero" if mode == "index-zero" else cmp_mode, d)
    method = ["numeric spot check" if d is not None else "", "exact (sympy)", "dimension"]
    method = [m for m in method if m]
    base.update(max_rel_diff=d, method=method)
    agree = (exact is True) or (exact is None and d is not None and d < REL_TOL)
    if agree and not problems:
        status = "unit" if dim_problem else "consistent"
        ev_txt = f"agrees with {exp.reference}"
        if d is not None:
            ev_txt += f" (max rel. difference {d:.1e} at {N_POINTS} random points"
            ev_txt += "; exact: equal)" if exact else ")"
        if dim_problem:
            ev_txt += f"; dimension: {dim_text}"
        return Entry(status=status, evidence=ev_txt, reference=exp.reference, **base)
    search_mode = "index-zero" if mode == "index-zero" else cmp_mode
    found = search_correction(ec, item, ctx, eq.id, tree, search_mode,
                              zero_plastic=exp.zero_plastic)
    ev_txt = f"differs from {exp.reference}"
    if d is not None:
        ev_txt += f" (max rel. difference {d:.3g} at {N_POINTS} random points)"
    if problems:
        ev_txt += "; index notation: " + "; ".join(problems)
    entry = Entry(status="inconsistent", evidence=ev_txt, reference=exp.reference, **base)
    if found is not None:
        corrected = found.tree
        entry.status = "typo"
        entry.correction = found.desc
        entry.edits = to_dicts(found.edits)
        pc2, ec2, pr2 = prepare(exp, item, ctx, eq.id, corrected)
        d2 = num_diff(pc2, ec2, ctx, search_mode)
        ex2 = exact_equal(pc2, ec2, search_mode)
        # the corrected form in the printed order of terms and factors (order="none": the tree as
        # printed with the edits applied, not sympy's canonical order)
        lhs = item.lhs if not zero_equation else None
        entry.corrected = (f"{sp.sstr(lhs)} = " if lhs is not None else "") + sp.sstr(corrected, order="none") + \
            (" = 0" if zero_equation else "")
        views = corrected_views(item.lhs, tree, corrected, names, zero_equation)
        entry.corrected_latex, entry.corrected_latex_marked = views["corrected"], views["marked"]
        entry.evidence += (f"; smallest correction: {found.desc}; the corrected form agrees "
                           f"({'exactly' if ex2 else f'max rel. difference {d2:.1e}'})"
                           + ("" if not pr2 else "; index notation: " + "; ".join(pr2)))
    return entry


def run(equations: dict, derived: dict, symbols: dict, only=None) -> list:
    """The entries of every printed item of `equations` ({id: Equation}), in equation order, against the
    derivation's expressions `derived` and the units of `symbols`; only: the (id, item) pairs to check (None: all)."""
    ctx = Context(derived, symbols, equations)
    out = []
    for eid in sorted(equations, key=lambda s: int(s)):
        eq = equations[eid]
        for item in eq.items.values():
            if only and (eid, item.item) not in only:
                continue
            out.append(check_item(eq, item, ctx))
    return out
