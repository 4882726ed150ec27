"""sympy's gcd_terms remembered while the derivation and the code generation run.

sympy's ``together`` (which ``factor`` calls first) and ``factor_terms`` (the "basic" optimization of
``cse``) both call ``sympy.core.exprtools.gcd_terms`` on every sum they meet on the way down an
expression, and neither remembers what it found.  The derivation's expressions share their factors:
a coefficient of the energy balance (41) after u = K1e Delta, v = K2e Delta is a sum over copies of
K1e and K2e, and the canonical forms of (35)-(43) share the irreducible polynomials of their
denominators.  So most calls repeat one made before: measured on the derivation (2026-12-24, before
grainbreak.symbolic.derivation.at), 200 calls of which 28 distinct, the repeats 1.25 of the
derivation's 6.2 s of CPU; in the code generation 110 calls, 34 distinct, 0.86 of 5.5 s.

``shared_gcd_terms()`` is a context in which gcd_terms returns what it returned before for the same
arguments (the same terms in the same order, the same flags).  gcd_terms is a function of its
arguments alone (it builds its result from the terms; the Dummy symbols it masks non-commutative parts
with are replaced back before it returns, and only terms that are all commutative are remembered), so
everything computed in the context is what it is without it: tests/test_fast_sympy.py compares
the derivation's artefact and both generated modules byte for byte with and without.

Limits: it rebinds the name ``gcd_terms`` in the sympy modules that imported it (exprtools,
rationaltools, radsimp, fu, ..., and any imported during the context), for the context only, in one
thread; nested contexts share the outer one's memo.  The memo is dropped when the outermost context
ends.
"""

from __future__ import annotations

import contextlib
import sys

from sympy import Basic
from sympy.core import exprtools

__all__ = ["shared_gcd_terms"]

_ORIGINAL = exprtools.gcd_terms
_active: dict | None = None


def _key(terms):
    if isinstance(terms, Basic):
        return terms if terms.is_commutative else None
    if isinstance(terms, (list, tuple)) and all(isinstance(t, Basic) and t.is_commutative for t in terms):
        return (type(terms), tuple(terms))
    return None


def _remembered(terms, isprimitive=False, clear=True, fraction=True):
    k = _key(terms)
    if k is None or _active is None:
        return _ORIGINAL(terms, isprimitive, clear, fraction)
    k = (k, bool(isprimitive), bool(clear), bool(fraction))
    hit = _active.get(k)
    if hit is None:
        hit = _active[k] = _ORIGINAL(terms, isprimitive, clear, fraction)
    return hit


def _bindings(fn):
    """The loaded sympy modules whose global gcd_terms is fn."""
    return [m for name, m in list(sys.modules.items())
            if (name == "sympy" or name.startswith("sympy.")) and getattr(m, "gcd_terms", None) is fn]


@contextlib.contextmanager
def shared_gcd_terms():
    """A context in which sympy's gcd_terms remembers its results (module docstring)."""
    global _active
    if _active is not None:  # nested: the outer context's memo
        yield
        return
    mine = _remembered
    _active = {}
    for m in _bindings(_ORIGINAL):
        m.gcd_terms = mine
    try:
        yield
    finally:
        # every module bound to it now, including those imported meanwhile (which took the name as
        # it was then)
        for m in _bindings(mine):
            m.gcd_terms = _ORIGINAL
        _active = None
