"""The named choices of Sec. 3 (config `sec3`): one entry each, with what every other reading does
to -sigma_d at breakage, its drop, the strain -eps2 and the volumetric strain at breakage along the
paper's route (Figs. 6-7).  Where the gap is a fact of mechanics, the entry's evidence is computed
(grainbreak.audit.micropolar, sympy)."""

from __future__ import annotations

import sympy as sp

from ..model.choices import (EPS1_SIGN, EPS2_GAUGE, FABRIC, FL_SIGN, INTERNAL_VARIABLES, OMEGA_AT, STIFFNESS_IN_56,
                             TANGENTIAL_FROM, VOLUMETRIC_STRAIN)
from ..model.homogenization import closed_form_path
from ..model.parameters import resolve
from ..solve.closedform import breakage
from . import micropolar
from .entry import make_entry

__all__ = ["SEC3_ALTERNATIVES", "SEC3_EVIDENCE", "OMEGA_AT_S", "sec3_effect", "sec3_entries"]


#: key -> (status, what the paper leaves open, the values a reader could take instead of ours)
SEC3_ALTERNATIVES = {
    "contacts_per_particle": ("missing", "N of (56): the number of contacts per particle is used but not given",
                              (3, 4, 6)),  # triangle, square and hexagonal coordination
    "cell_area": ("missing", "V of (56): the Voronoi cell area is used but not given",
                  ("hexagonal", 4.0)),  # 2 sqrt(3) R^2 (triangular packing), 4 R^2 (square): numbers are x R^2
    "stiffness_in_56": ("ambiguous", "(56) has one k^n, k^t, but the element's contacts have k1 (bonded) and k2 "
                        "(after breakage, and with disc 1)", STIFFNESS_IN_56),
    "tangential_from": ("inconsistent", "(54) and (55) determine the same combination "
                        "(eps2 - eps2^pt) - (eps1 - eps1^pt) twice; before breakage the two values differ",
                        TANGENTIAL_FROM),
    "eps1_sign": ("ambiguous", "(44): with disc 3 on the left, its outward motion counts as a negative eps1",
                  EPS1_SIGN),
    "internal_variables": ("inconsistent", "(50)-(51) fit one homogeneous field to two of disc 3's four contacts "
                           "(5-3, 4-3), so eps^p is nonzero where nothing slides (entry (51)/elastic_stage)",
                           INTERNAL_VARIABLES),
    "eps2_gauge": ("ambiguous", "(45) divides the vertical displacement of disc 3 by 2R", EPS2_GAUGE),
    "volumetric_strain": ("ambiguous", "Sec. 4 defines eps_v = (eps2 + eps1)/2 and calls it the volumetric strain "
                          "(体变)", VOLUMETRIC_STRAIN),
    "fL_sign": ("ambiguous", "(50) uses f^L, which the text never defines, with a minus sign", FL_SIGN),
    "fabric": ("ambiguous", "(56) takes Phi = N/(2 pi), isotropic, for the element through disc 3", FABRIC),
    "omega_at": ("ambiguous", "(9) (and (48), (54)-(55)) need the point where omega is taken; ref. [14], "
                 "which would say, is not available", OMEGA_AT),
}

#: where omega is taken, as the fraction s of the way from the centre of b to that of a
OMEGA_AT_S = {"centre_b": 0, "contact_point": sp.Rational(1, 2), "centre_a": 1}


def _gauge():
    dy, dx, ratio = micropolar.gauge_spacing()
    return (f"the vertical centre spacing of discs 3 and 4 (and of 3 and 1) is {sp.sstr(dy)} and the horizontal "
            f"spacing of 3 and 2 (and 3 and 5) is {sp.sstr(dx)} (geometry, exact): 2R is the gauge of eps1 in (44), "
            f"while a vertical gauge through the centres is {sp.sstr(dy)}; sqrt3R multiplies eps2 (the x-axis of "
            f"Figs. 6-7) by {sp.sstr(ratio)} = {float(ratio):.4f}")


def _volumetric():
    full, first = micropolar.areal_strain()
    e1, e2 = sp.symbols("eps1 eps2", real=True)
    factor = sp.simplify(first / ((e1 + e2) / 2))
    return (f"the paper does define it (Sec. 4: eps_v = (eps2 + eps1)/2), so it is not undefined; but the 2-D "
            f"volumetric (areal) strain of the element is det(I + eps) - 1 = {sp.sstr(full)}, to first order "
            f"{sp.sstr(first)} = {sp.sstr(factor)} x Sec. 4's eps_v (sympy). A positive factor changes no trend and no "
            "verdict (claims C8, C11 under this reading), only the scale of the right panels of Figs. 6-7, whose "
            "axis label states the reading drawn")


def _fl():
    with_f, with_FL = micropolar.fl_sign()
    return (f"(47) at theta = pi/2 solved for eps1^pn (sympy): {sp.sstr(with_f)} with f the separation-positive "
            f"normal force of 5-3 (the sign of (8), (20): the printed (50)), but {sp.sstr(with_FL)} with the "
            "compression-positive F^L of (18): the two readings differ in the sign of the f^L term")


def _fabric():
    _, F, T = micropolar.disc3_fabric()
    iso = micropolar.isotropic_fabric()
    odd = [k for k, v in T.items() if v != 0]
    return (f"Phi = N/(2 pi) has the fabric (1/N) int n n Phi = {sp.sstr(iso.tolist())}; disc 3's own four contacts "
            f"(to 4, 2, 1, 5) have {sp.sstr(F.tolist())} and a nonzero third moment at indices {odd} (not "
            "centrosymmetric: the coupling term of entry (11)/general_Phi). disc3 = (11) with Phi the four Dirac "
            "masses of disc 3's contacts (N = 4 by construction) and that coupling term")


def _omega_at():
    s, factor = micropolar.kappa_factor()
    sol = micropolar.compatibility()
    vals = ", ".join(f"{k} (s = {sp.sstr(v)}): {sp.sstr(factor.subs(s, v))}" for k, v in OMEGA_AT_S.items())
    return (f"with omega taken the fraction s of the way from the centre of b to that of a, the kappa term of (9) "
            f"is ({sp.sstr(factor)}) x 2 R^2 kappa.n (sympy): {vals}. Nothing in the model fixes s, because a "
            f"constant eps with a nonzero kappa is not compatible in 2-D (u_i,jk = u_i,kj needs {sp.sstr(sol)}). It "
            "changes the kappa term of (9), hence (12) (k^t enters mu as factor^2 k^t + k^r), and the tangential "
            "combination X of (54)-(55) wherever the contacts rotate (after breakage)")


#: key -> the computed part of the entry's evidence
SEC3_EVIDENCE = {"eps2_gauge": _gauge, "volumetric_strain": _volumetric, "fL_sign": _fl, "fabric": _fabric,
                 "omega_at": _omega_at}


def _alternatives(key, ours, R):
    """(label, config value) of every reading of SEC3_ALTERNATIVES[key] other than ours."""
    out = []
    for alt in SEC3_ALTERNATIVES[key][2]:
        if key == "cell_area" and alt != "hexagonal":
            value, label = alt * R**2, f"{alt:g} R^2"
        else:
            value, label = alt, alt
        if value != ours:
            out.append((f"{key}={label}", value))
    return out


def _sets(config):
    return list(dict.fromkeys(config["figures"]["fig6"]["parameter_sets"] + config["figures"]["fig7"]["parameter_sets"]))


def _quantities(derived_mod, config, choices, sec3):
    out = {}
    for name in _sets(config):
        p = resolve(config, name)
        path = closed_form_path(p, sec3, breakage(derived_mod, p, choices))
        out[name] = {"sigma_peak": -path[1]["sigma_d"], "sigma_drop": path[2]["sigma_d"] - path[1]["sigma_d"],
                     "eps2_b": -path[1]["eps2"], "eps_v_b": -path[1]["eps_v"]}
    return out


def sec3_effect(derived_mod, config, choices, key):
    """The impact of choice sec3.<key>: per cent change of each quantity, per alternative and set."""
    base = config["sec3"]
    sets = _sets(config)
    ref = _quantities(derived_mod, config, choices, base)
    pct = {}
    for label, value in _alternatives(key, base[key], resolve(config, sets[0])["R"]):
        q = _quantities(derived_mod, config, choices, {**base, key: value})
        pct[label] = {s: {k: None if ref[s][k] == 0 else round(100 * (q[s][k] - ref[s][k]) / ref[s][k], 4)
                          for k in ref[s]} for s in sets}
    largest = max((abs(v) for a in pct.values() for s in a.values() for v in s.values() if v is not None),
                  default=0.0)
    return {"scope": "paper's route through Sec. 3 (-sigma_d at breakage, its drop, -eps2 and -eps_v at breakage), "
                     "Figs. 6-7 sets", "percent": pct, "largest_percent": largest, "changes_figure": ["fig6", "fig7"],
            "summary": _summary(pct)}


QUANTITY_LABELS = {"sigma_peak": "-sigma_d at breakage", "sigma_drop": "its drop", "eps2_b": "-eps2 at breakage",
                   "eps_v_b": "-eps_v at breakage"}


def _summary(pct):
    """One line per alternative: the range of each quantity's per-cent change over the sets."""
    parts = []
    for alt, per_set in pct.items():
        rng = []
        for q, label in QUANTITY_LABELS.items():
            vals = [v[q] for v in per_set.values() if v[q] is not None]
            if vals and max(abs(x) for x in vals) > 0:
                lo, hi = min(vals), max(vals)
                rng.append(f"{label} {lo:+.1f} %" if lo == hi else f"{label} {lo:+.1f} .. {hi:+.1f} %")
        parts.append(f"{alt}: " + (", ".join(rng) if rng else "no change"))
    return "; ".join(parts) + " (Figs. 6-7 sets, vs our choice)"


def sec3_entries(derived_mod, config, choices) -> list:
    """One entry per Sec. 3 choice, with what each alternative does along the paper's route at the
    Fig. 6/7 sets (sec3_effect)."""
    base = config["sec3"]
    entries = []
    for key, (status, why, _) in SEC3_ALTERNATIVES.items():
        computed = SEC3_EVIDENCE[key]() + "; " if key in SEC3_EVIDENCE else ""
        e = make_entry("sec3", key, status, f"sec3.{key}: {why}",
                       computed + f"our choice {key} = {base[key]!r} (config sec3); the impact lists the alternatives",
                       corrected=f"{key} = {base[key]!r} (our choice)")
        e.impact = sec3_effect(derived_mod, config, choices, key)
        e.changes_figure = ["fig6", "fig7"]
        entries.append(e)
    return entries
