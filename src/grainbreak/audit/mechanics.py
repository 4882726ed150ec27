"""The breakage step and Sec. 3 checked against mechanics, not only against algebra (sympy, from the
derivation; run by the equation-check job, no configuration): entries whose evidence is computed
here, and whose numbers at the paper's parameter sets are the `impact` that
grainbreak.audit.mechanics_impact attaches where the impact is computed (the errata report's job).

* (42)/equilibrium: the state after breakage is not an equilibrium; F_after/F_b = 1/alpha by construction;
* (40)/dissipation: psi_before = psi_after at fixed Delta is zero dissipation; psi_after is smallest at
  theta = 0;
* (51)/elastic_stage: one homogeneous field cannot match disc 3's contacts, so (50)-(51) give "plastic"
  strains where nothing slides;
* (11)/general_Phi, (12)/general_Phi: (11)-(12) hold for a centrosymmetric Phi only.
"""

from __future__ import annotations

import sympy as sp

from ..model.geometry import CONTACTS
from ..symbolic.derivation import contact_energy, dof_symbols, symmetric_kinematics
from ..symbolic.symbols import S
from . import micropolar
from .entry import make_entry

__all__ = ["sec4_ratios", "mechanics_entries", "equilibrium_facts", "dissipation_facts", "elastic_stage_facts"]


def sec4_ratios():
    """k1n = alpha k2n, k1s = alpha k2s (Sec. 4) as a substitution."""
    a = S("alpha")
    return {S("k1n"): a * S("k2n"), S("k1s"): a * S("k2s")}


def _lin(d):
    return {S("u"): d["K1e"] * S("Delta"), S("v"): d["K2e"] * S("Delta")}


def _simplified(e):
    """sympy's simplify of e expanded, or 0 at once when e is identically zero.  Zero is tested in
    sympy's field of rational functions over the rationals (e rebuilt there operation by operation:
    0.11 s of CPU for (42)'s equilibrium fact, against 0.31 s for expand and cancel (one run each), and simplify
    would take 0.77 s more, on a slow host); where e has a coefficient outside the rationals (e.g.
    sqrt(3)), by cancel of its expansion as before."""
    try:
        zero = sp.field(sorted(e.free_symbols, key=str), sp.QQ)[0].from_expr(e) == 0
    except ValueError:  # not a rational function over QQ
        zero = sp.cancel(sp.expand(e)) == 0
    return sp.S.Zero if zero else sp.simplify(sp.expand(e))


def equilibrium_facts(d):
    """At (42) (u = K1e Delta_b, v = K2e Delta_b) with the post-breakage springs (psi_after of the
    paper's choices): the generalized forces d psi_after / du, d psi_after / dv, and F_b, F_after."""
    u, v, D = S("u"), S("v"), S("Delta")
    lin = _lin(d)
    pa = d["psi_after__paper_38__spring"]
    Rv = sp.diff(pa, v).subs(lin)
    Fb, Fa = sp.diff(d["psi_before"], D).subs(lin), sp.diff(pa, D).subs(lin)
    return {"Rv_minus_drop": _simplified(Rv - (Fb - Fa)),
            "Ru": sp.factor(sp.cancel(sp.diff(pa, u).subs(lin) / D)),
            "Ru_sec4": sp.factor(sp.cancel((sp.diff(pa, u).subs(lin) / D).subs(sec4_ratios()))),
            "ratio_sec4": sp.cancel((d["F_after0__paper_38__spring"] / d["k_pre"]).subs(sec4_ratios()))}


def dissipation_facts(d):
    """psi_after(theta) - psi_after(0), its theta-derivative, and psi_before - psi_after(0) against the
    bonds' energy before breakage (Sec. 4 ratios)."""
    th, R = S("theta"), S("R")
    pa = d["psi_after__paper_38__spring"]
    rot = sp.factor(sp.expand(pa - pa.subs(th, 0)))
    q = dof_symbols()
    sym = symmetric_kinematics(q)
    bonds = sum(contact_energy(c, q, R, "pre").subs(sym) for c in CONTACTS if c.kind == "bond")
    a = S("alpha")
    gap = sp.simplify(sp.expand((d["psi_before"] - pa.subs(th, 0) - (1 - 1 / a) * bonds).subs(sec4_ratios())))
    lin_all = sp.factor(sp.cancel(sp.diff(d["psi_after__all_contacts__spring"], th).subs(th, 0).subs(_lin(d))
                                  / S("Delta")))
    second = sp.diff(rot, th, 2)
    return {"rotation_energy": rot, "moment": sp.diff(rot, th), "second": second, "convex": bool(second.is_positive),
            "gap_minus_bonds": gap, "all_contacts_slope": lin_all}


def elastic_stage_facts(d):
    """The elastic normal displacements of disc 3's contacts that (47) maps onto the same combination."""
    t43 = -sp.asin(sp.Rational(1, 2))  # (51) at u_x(3) = 0
    t13 = sp.pi + sp.asin(sp.Rational(1, 2))
    return {"ratio_32_53": sp.cancel(d["du_n_32"] / d["du_n_53"]), "du_n_53": d["du_n_53"], "du_n_32": d["du_n_32"],
            "sin2": (sp.sin(t43) ** 2, sp.sin(t13) ** 2, sp.sin(sp.pi / 2) ** 2, sp.sin(-sp.pi / 2) ** 2),
            "ratio_43_31_sec4": sp.factor(sp.cancel((d["rn_43"] / d["rn_31"]).subs(sec4_ratios())))}


def mechanics_entries(d) -> list:
    """The mechanics entries (module docstring) from the derivation's expressions `d`: (42)/equilibrium,
    (40)/dissipation, (51)/elastic_stage, (11) and (12)/general_Phi; their impact is attached with the
    impact of the errata (the errata report's job)."""
    out = []
    eq = equilibrium_facts(d)
    out.append(make_entry(
        "42", "equilibrium", "inconsistent",
        "(42)-(43): after breakage u_1 = K1e Delta_b, u_2 = K2e Delta_b are kept and F = d psi_after / d Delta there",
        "the kept displacements are not an equilibrium of the post-breakage springs (sympy, derivation): the "
        "generalized force on v (discs 2 and 3 together, vertical) is d psi_after / dv = F_b - F_after "
        f"(d psi_after/dv - (F_b - F_after) = {sp.sstr(eq['Rv_minus_drop'])}), and on u (horizontal) "
        f"d psi_after/du = Delta_b * {sp.sstr(eq['Ru_sec4'])} with the Sec. 4 ratios (nonzero unless alpha = 1 or "
        "k2n = k2s): the forces of 4-3, 4-2 and 3-2 drop to k2/k1 of their value while those of the contacts "
        "with discs 1, 5, 6 do not. (43) is therefore F_after = (k2/k1) F_b by construction: with the Sec. 4 "
        f"ratios F_after / F_b = {sp.sstr(eq['ratio_sec4'])}, so the drop of C4 and the growth of the drop "
        "with alpha (C7) are built into (42)-(43), not predicted. The numbers at the paper's sets are in the "
        "impact",
        corrected="re-equilibrate at Delta_b with the post-breakage springs (the mechanical route: solver "
                  "lines of Figs. 6-7, 'routes' of the report)",
        reference="derivation: psi_after__paper_38__spring, psi_before, F_after0__paper_38__spring, k_pre"))
    ds = dissipation_facts(d)
    out.append(make_entry(
        "40", "dissipation", "inconsistent",
        "(39) = (40): the free energy is assumed constant through breakage at fixed Delta_b",
        "at fixed Delta_b the work dW = F dDelta of (25) is 0, so (24) dW = dpsi + D with psi_before = "
        "psi_after gives D = 0: breakage (irreversible loss of the bonds) dissipates nothing, against (7), "
        "(24) and the text's second-law remark (D > 0 when plastic deformation occurs). The rotation does not "
        f"follow from mechanics either (sympy): psi_after(theta) - psi_after(0) = {sp.sstr(ds['rotation_energy'])}, "
        f"d psi_after/d theta = {sp.sstr(ds['moment'])}, d^2/d theta^2 = {sp.sstr(ds['second'])} "
        f"{'> 0' if ds['convex'] else '(NOT positive)'}: psi_after is smallest at theta = 0 and at theta_b its moment pushes the discs back; theta_b only parks the energy "
        "psi_before - psi_after(0) (= (1 - 1/alpha) x the bonds' energy before breakage with the Sec. 4 ratios: "
        f"difference {sp.sstr(ds['gap_minus_bonds'])}) in rotation springs. (With the choice all_contacts, "
        f"d psi_after/d theta at theta = 0 is Delta_b * {sp.sstr(ds['all_contacts_slope'])}, so its minimum is "
        "not at theta_b either.) The energy the mechanical route releases is in the impact",
        corrected="energy released at breakage = psi_before - psi_after at the re-equilibrated state (the "
                  "solver's E_before - E_after), dissipated",
        reference="derivation: psi_after__paper_38__spring, psi_after__all_contacts__spring, psi_before"))
    es = elastic_stage_facts(d)
    out.append(make_entry(
        "51", "elastic_stage", "inconsistent",
        "(50)-(51): eps1^pn from the contact with disc 5, eps2^pn from the contact with disc 4",
        "one homogeneous field cannot match the four contacts of disc 3 (sympy, derivation): (47) gives "
        f"sin^2 theta = {sp.sstr(es['sin2'][2])} at 5-3 and 3-2, so both fix the same e1 = eps1 - eps1^pn, but "
        f"their elastic normal displacements are {sp.sstr(es['du_n_53'])} and {sp.sstr(es['du_n_32'])} (ratio "
        f"{sp.sstr(es['ratio_32_53'])}); 4-3 and 1-3 have sin^2 theta = {sp.sstr(es['sin2'][0])} and "
        f"{sp.sstr(es['sin2'][1])}, the same normal combination, with du_n(4-3)/du_n(3-1) = "
        f"{sp.sstr(es['ratio_43_31_sec4'])} (Sec. 4 ratios). (50)-(51) pick 5-3 and 4-3, and the 'plastic' "
        "strains absorb the mismatch: eps^pn, eps^pt are nonzero in the purely elastic stage, where nothing "
        "slides or breaks (values at the paper's sets in the impact). Readings with eps^p = 0 before breakage: "
        "the choice sec3.internal_variables (zero, least_squares)",
        corrected="eps^p = 0 before breakage (choice sec3.internal_variables)",
        reference="derivation: du_n_53, du_n_32, rn_43, rn_31; grainbreak.model.homogenization"))
    pc = micropolar.phi_coupling()
    a, b = pc["harmonics"]
    _, F, T = micropolar.disc3_fabric()
    iso = micropolar.isotropic_fabric()
    odd = {x: 0 for k, x in enumerate(a + b) if (k % len(a)) % 2 == 0}  # a1, a3, b1, b3
    for eid, key, comp, term in (("11", "sigma", (1, 1), "(2 R^3 kt / V)(kappa_k - kappa^p_k) int t_i n_j n_k Phi dn"),
                                 ("12", "mu", (1,), "(2 R^3 kt / V)(eps_kl - eps^pt_kl) int t_k n_l n_i Phi dn")):
        diff = pc[key][comp]
        vanish = all(sp.expand(v.subs(odd)) == 0 for v in pc[key].values())
        used = sorted({str(s) for v in pc[key].values() for s in v.free_symbols if s in set(a + b)})
        out.append(make_entry(
            eid, "general_Phi", "ambiguous",
            f"({eid}) for a contact density Phi(n) that the text does not restrict",
            f"({eid}) follows from (1)-(9) for a centrosymmetric Phi only (sympy): with Phi = N/(2 pi) [1 + "
            "sum_{k<=4} (a_k cos k theta + b_k sin k theta)], the derivative of psi minus the printed form is "
            f"{term} ({'checked' if pc['coupling_ok'] else 'NOT equal'}), e.g. component {comp}: "
            f"{sp.sstr(sp.factor(diff))}; it depends on {', '.join(used)} only and vanishes "
            f"{'for' if vanish else 'NOT for'} every Phi with Phi(-n) = Phi(n) (odd harmonics zero). An "
            "assembly's Phi counting each contact from both particles is centrosymmetric; one particle's "
            "contacts are not: disc 3's four contacts have the fabric tensor (1/N) sum n n = "
            f"{sp.sstr(F.tolist())} (isotropic Phi: {sp.sstr(iso.tolist())}) and the third moment (1/N) sum n_1 n_2 n_2 "
            f"= {sp.sstr(T[0, 1, 1])}, (1/N) sum n_1^3 = {sp.sstr(T[0, 0, 0])}. Phi = N/(2 pi) before (56) assumes "
            "isotropy on top; its effect on (56): the choice sec3.fabric",
            corrected=f"({eid}) + {term} for a general Phi", reference="grainbreak.audit.micropolar.phi_coupling"))
    return out
