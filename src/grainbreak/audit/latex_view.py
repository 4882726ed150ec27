"""The printed and the corrected equation in the paper's notation and term order, the change marked.

A correction is a list of edits of the printed expression tree (grainbreak.audit.edits), applied
without simplification.  This module prints both trees with sympy's LaTeX printer in the order of the
tree (`order="none"`: terms and factors as printed, symbols by their printed LaTeX of
paper/symbols.yaml) and marks what the edits changed, found by walking the two trees side by side:

* a node whose corrected form keeps every argument of the printed one and adds some (an inserted
  factor, an added term) -> only the added arguments are marked;
* a node that lost arguments (a dropped term or factor) -> the dropped ones are shown struck out
  (`\\cancel`) in the marked form;
* nodes of the same kind with as many arguments -> compared argument by argument;
* anything else that differs -> the whole corrected node is marked.

Marks are `{\\color{#b00000}{...}}` (the colour switched inside a group, as in LaTeX; latex2mathml
renders \\color and \\cancel as MathML).  Three
strings per correction: `printed` (the printed tree), `corrected` (the corrected tree, unmarked: it
parses back to the corrected expression) and `marked` (the corrected tree with the marks and the
struck-out parts).  Limits: the marks come from the trees, not from the edits, so an edit that leaves
a node equal to the printed one marks nothing; the printed tree is the transcription of
paper/equations/, so its rendering is the transcription's, not the typesetting of the PDF (the report
shows the paper's own LaTeX beside it).
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.latex import LatexPrinter

from .edits import rebuild

__all__ = ["MARK_COLOR", "printed_latex", "corrected_views"]

MARK_COLOR = "#b00000"


class _Mark(sp.Function):
    """A changed node (display only)."""


class _Struck(sp.Function):
    """A dropped term or factor (display only)."""


class _Printer(LatexPrinter):
    def _print__Mark(self, expr):
        return r"{\color{%s}{%s}}" % (MARK_COLOR, self._print(expr.args[0]))

    def _print__Struck(self, expr):
        return r"{\color{%s}\cancel{%s}}" % (MARK_COLOR, self._print(expr.args[0]))

    def _print_Add(self, expr, order=None):
        # sympy's own, but a marked or struck-out term keeps its sign outside the mark: "- \cancel{k_2^s}"
        tex = ""
        for i, term in enumerate(self._as_ordered_terms(expr, order=order)):
            wrap = term.func if isinstance(term, (_Mark, _Struck)) else None
            inner = term.args[0] if wrap else term
            if i == 0:
                pass
            elif inner.could_extract_minus_sign():
                tex += " - "
                inner = -inner
            else:
                tex += " + "
            term_tex = self._print(wrap(inner) if wrap else inner)
            if self._needs_add_brackets(inner) and not wrap:
                term_tex = r"\left(%s\right)" % term_tex
            tex += term_tex
        return tex


def _printer(names):
    return _Printer({"symbol_names": names, "order": "none"})


def _same(a, b) -> bool:
    return a == b and sp.srepr(a) == sp.srepr(b)


def _kind(node):
    return node.func if node.args else None


def _keep_in_order(short, long, wrap):
    """long's arguments with those that are not `short`'s (in order) wrapped; None if short is not a
    shorter subsequence of long."""
    out, j = [], 0
    for x in long:
        if j < len(short) and _same(short[j], x):
            out.append(x)
            j += 1
        else:
            out.append(wrap(x))
    return out if j == len(short) and len(long) > len(short) else None


def _args(node, func):
    return list(node.args) if isinstance(node, func) else [node]


def _mark(printed, corrected):
    """The corrected tree with its changes marked (module docstring)."""
    if _same(printed, corrected):
        return corrected
    if isinstance(corrected, (sp.Add, sp.Mul)):  # an inserted term or factor
        kept = _keep_in_order(_args(printed, corrected.func), list(corrected.args), _Mark)
        if kept is not None:
            return rebuild(corrected, kept)
    if isinstance(printed, (sp.Add, sp.Mul)):  # a dropped term or factor, shown struck out
        kept = _keep_in_order(_args(corrected, printed.func), list(printed.args), _Struck)
        if kept is not None:
            return rebuild(printed, kept)
    if _kind(printed) is not None and _kind(printed) == _kind(corrected) and len(printed.args) == len(corrected.args):
        return rebuild(corrected, [_mark(p, c) for p, c in zip(printed.args, corrected.args)])
    return _Mark(corrected)


def _with_sides(lhs, body, zero_equation, printer):
    text = printer.doprint(body)
    if zero_equation:
        return text + " = 0"
    return (f"{printer.doprint(lhs)} = " if lhs is not None else "") + text


def printed_latex(lhs, tree, names, zero_equation=False) -> str:
    """The printed tree in its own order (lhs = rhs; `... = 0` for a balance equation)."""
    return _with_sides(lhs, tree, zero_equation, _printer(names))


def corrected_views(lhs, printed_tree, corrected_tree, names, zero_equation=False) -> dict:
    """{'printed', 'corrected', 'marked'}: LaTeX of the printed tree, of the corrected tree and of the
    corrected tree with its changes marked (module docstring)."""
    p = _printer(names)
    return {"printed": _with_sides(lhs, printed_tree, zero_equation, p),
            "corrected": _with_sides(lhs, corrected_tree, zero_equation, p),
            "marked": _with_sides(lhs, _mark(printed_tree, corrected_tree), zero_equation, p)}
