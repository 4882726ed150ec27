"""The named choices of Sec. 3 (config `sec3`): one entry each, with what every other reading does
to -sigma_d at breakage, its drop and the volumetric strain along the paper's route (Figs. 6-7)."""

from __future__ import annotations

from ..model.choices import EPS1_SIGN, STIFFNESS_IN_56, TANGENTIAL_FROM
from ..model.homogenization import closed_form_path
from ..model.parameters import resolve
from ..solve.closedform import breakage
from .entry import make_entry

__all__ = ["SEC3_ALTERNATIVES", "sec3_entries"]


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
}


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


def sec3_entries(derived_mod, config, choices) -> list:
    """One entry per Sec. 3 choice, with what each alternative does to -sigma_d at breakage (peak and
    drop) and to the volumetric strain, along the paper's route at the Fig. 6/7 sets."""
    base = config["sec3"]
    sets = list(dict.fromkeys(config["figures"]["fig6"]["parameter_sets"] + config["figures"]["fig7"]["parameter_sets"]))

    def quantities(sec3):
        out = {}
        for name in sets:
            p = resolve(config, name)
            path = closed_form_path(p, sec3, breakage(derived_mod, p, choices))
            out[name] = {"sigma_peak": -path[1]["sigma_d"], "sigma_drop": path[2]["sigma_d"] - path[1]["sigma_d"],
                         "eps_v_b": -path[1]["eps_v"]}
        return out

    ref = quantities(base)
    entries = []
    for key, (status, why, alts) in SEC3_ALTERNATIVES.items():
        pct = {}
        for label, value in _alternatives(key, base[key], resolve(config, sets[0])["R"]):
            q = quantities({**base, key: value})
            pct[label] = {
                s: {k: None if ref[s][k] == 0 else round(100 * (q[s][k] - ref[s][k]) / ref[s][k], 4)
                    for k in ref[s]} for s in sets}
        largest = max((abs(v) for a in pct.values() for s in a.values() for v in s.values() if v is not None),
                      default=0.0)
        e = make_entry("sec3", key, status, f"sec3.{key}: {why}",
                   f"our choice {key} = {base[key]!r} (config sec3); the impact lists the alternatives",
                   corrected=f"{key} = {base[key]!r} (our choice)")
        e.impact = {"scope": "paper's route through Sec. 3 (-sigma_d at breakage, its drop, -eps_v), Figs. 6-7 sets",
                    "percent": pct, "largest_percent": largest, "changes_figure": ["fig6", "fig7"]}
        e.changes_figure = ["fig6", "fig7"]
        entries.append(e)
    return entries
