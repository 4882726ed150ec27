"""The paper's printed closed forms as an equation set with the derivation's names.

Reads the transcription of (34)-(37), (41), (43) and builds K1e, K2e, k_pre, Delta_b_tension,
Delta_b_shear, theta_rad, F_after0 exactly as printed (only solved for the wanted unknown), so
that codegen can turn them into the same kind of numerical module as the derivation.  The printed
energy balance has no choices: the same (41) and (43) stand under every choice key.
"""

from __future__ import annotations

import sympy as sp

from ..model.choices import BROKEN_CONTACT_TENSION, THETA_B_ENERGY
from ..symbolic.derivation import Derivation
from ..symbolic.symbols import S
from .files import PRINTED_USED as USED
from .transcription import load_equations

__all__ = ["USED", "build"]


def build(paper_dir=None) -> Derivation:
    """The printed closed forms of (34)-(37), (41), (43) as a Derivation (module docstring), from the
    transcription in paper_dir (None: paper/)."""
    eqs = load_equations(**({"paper_dir": paper_dir} if paper_dir else {}), ids=USED)
    out = Derivation()
    K1e, K2e = eqs["35"].items["K1e"].rhs, eqs["35"].items["K2e"].rhs
    out.add("K1e", K1e, "K1e as printed after (35)", "35")
    out.add("K2e", K2e, "K2e as printed after (35)", "35")
    u, v, Delta, Delta_b = S("u"), S("v"), S("Delta"), S("Delta_b")
    F = eqs["34"].items["F"].rhs
    # Later quantities keep K1e, K2e as symbols (the numerical code evaluates them first): the
    # printed structure stays visible and nothing large is expanded.
    k1, k2 = S("K1e"), S("K2e")
    out.add("k_pre", sp.expand(F.subs({u: k1 * Delta, v: k2 * Delta}) / Delta), "(34) with (35)", "34-35")
    subs_K = {}
    cn = eqs["36"].items["C_N_Delta_b"]
    out.add("Delta_b_tension", sp.solve(sp.Eq(cn.lhs, cn.rhs.subs(subs_K)), Delta_b)[0], "(36) solved for Delta_b", "36")
    cs = eqs["37"].items["C_S_Delta_b"]
    out.add("Delta_b_shear", sp.solve(sp.Eq(cs.lhs, cs.rhs.subs(subs_K)), Delta_b)[0], "(37) solved for Delta_b", "37")
    theta = eqs["41"].items["theta_b"].rhs.subs(subs_K)
    F_after = eqs["43"].items["F_after"].rhs.subs(subs_K)
    for choice in THETA_B_ENERGY:
        for tension in BROKEN_CONTACT_TENSION:
            key = f"{choice}__{tension}"
            out.add(f"theta_rad__{key}", sp.expand((theta / Delta_b) ** 2), "(theta_b / Delta_b)^2 of (41)", "41")
            out.add(f"F_after0__{key}", sp.expand(F_after / Delta_b), "(43) / Delta_b", "43")
    return out
