"""One sympy symbol per name, with the same assumptions everywhere (derivation, parser, checks).

Names follow the paper's symbols (docs/glossary.md): k1n = k_1^n, mu_s = mu^s, Delta = Delta, ...
Positive: stiffnesses, strengths, radius, friction, areas and counts; everything else real.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

__all__ = ["POSITIVE", "S", "symbols"]

POSITIVE = {
    "k1n", "k1s", "k1m", "k2n", "k2s", "k2m", "kL", "kn", "kt", "kr",
    "C_N", "C_S", "M_C", "R", "mu_s", "mu_m", "muL", "sigmaL", "muL_sigmaL",
    "alpha", "beta", "V", "N",
}


@lru_cache(maxsize=None)
def S(name: str):
    """The sympy Symbol for a code name."""
    if name in POSITIVE:
        return sp.Symbol(name, positive=True)
    return sp.Symbol(name, real=True)


def symbols(names: str):
    """S(name) of each of the space-separated names, as a tuple."""
    return tuple(S(n) for n in names.split())
