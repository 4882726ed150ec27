"""The numbers behind the mechanics entries (grainbreak.audit.mechanics) at the paper's parameter sets
(the sets of config `figures`): computed from the paper's route as disc states
(grainbreak.model.route), the Sec. 3 element and the incremental solver (config `solver`), attached
as the entries' `impact` by grainbreak.audit.impact.

`MECHANICS_IMPACTS[(id, item)](derived_mod, config, choices)` -> impact dict with `summary` (one line,
formatted from the numbers), `per_set`, `largest_percent`, `changes_figure`.
"""

from __future__ import annotations

from ..model.homogenization import closed_form_path
from ..model.parameters import figure_sets, resolve
from ..model.route import disc_balance, states, stored_energy
from ..solve.closedform import breakage
from ..solve.incremental import solve

__all__ = ["MECHANICS_IMPACTS", "equilibrium_numbers", "energy_numbers", "elastic_stage_numbers", "fabric_numbers",
           "couple_stress_note"]


def _each(derived_mod, config, choices):
    out = []
    for name in figure_sets(config):
        p = resolve(config, name)
        out.append((name, p, breakage(derived_mod, p, choices)))
    return out


def equilibrium_numbers(derived_mod, config, choices):
    """Net force on discs 2 and 3 just before and just after the switch of springs at (42)."""
    rows = {}
    for name, p, res in _each(derived_mod, config, choices):
        before, after = states(p, res)[1:]
        nb, na = disc_balance(before["forces"], p["R"]), disc_balance(after["forces"], p["R"])
        rows[name] = {
            "F_b_N": res.F_b, "F_after_N": res.F_after,
            "alpha_F_after_over_F_b": (p["k1s"] / p["k2s"]) * res.F_after / res.F_b,
            "before_max_residual_N": max(abs(x) for d in (2, 3) for x in nb[d][:2]),
            "after_Fy_disc2_N": na[2][1], "after_Fy_disc3_N": na[3][1], "after_Fy_discs23_N": na[2][1] + na[3][1],
            "after_Fx_disc3_N": na[3][0], "after_M_disc3_Nm": na[3][2],
            "after_Fy_discs23_over_drop": (na[2][1] + na[3][1]) / (res.F_b - res.F_after)}
    f5 = rows[config["figures"]["fig5"]["parameter_set"]]
    summary = (f"Fig. 5 set: after the switch discs 2 and 3 carry an unbalanced vertical force "
               f"{f5['after_Fy_discs23_N']:+.3g} N together ({f5['after_Fy_disc3_N']:+.3g} N each; "
               f"= {f5['after_Fy_discs23_over_drop']:.4g} x (F_b - F_after)), disc 3 a horizontal "
               f"{f5['after_Fx_disc3_N']:+.3g} N and a moment {f5['after_M_disc3_Nm']:+.3g} N*m (before: "
               f"{f5['before_max_residual_N']:.1g} N); alpha F_after/F_b = {f5['alpha_F_after_over_F_b']:.15g}")
    return {"scope": "paper's route at breakage, every set of config figures", "per_set": rows, "percent": None,
            "largest_percent": 0.0, "changes_figure": [], "summary": summary}


def energy_numbers(derived_mod, config, choices):
    """The energies of the breakage step: the paper's (constant psi, theta_b) and the mechanical
    route's (solver: re-equilibrium at Delta_b)."""
    sol = config["solver"]
    rows = {}
    for name, p, res in _each(derived_mod, config, choices):
        st = states(p, res)
        before, after = st[1], st[2]
        psi_b = stored_energy(p, before["total"], False)
        psi_a = stored_energy(p, after["total"], True)
        no_rot = {k: (v[0], v[1], 0.0) for k, v in after["total"].items()}
        psi_a0 = stored_energy(p, no_rot, True)
        curve = solve(p, dmax=sol["dmax_over_delta_b"] * res.Delta_b, steps=sol["steps"], rotations=sol["rotations"],
                      broken_tension=choices["broken_contact_tension"])
        b = curve.breakage
        rows[name] = {"psi_before_J": psi_b, "psi_after_theta_b": psi_a, "psi_after_theta_0": psi_a0,
                      "dissipation_paper": psi_b - psi_a, "parked_in_rotation_percent": 100 * (psi_b - psi_a0) / psi_b,
                      "moment_8k2mR2theta_b_Nm": 8 * p["k2m"] * p["R"] ** 2 * res.theta_b,
                      "solver_E_before": b["E_before"], "solver_E_after": b["E_after"], "solver_D_drop": b["D_drop"],
                      "solver_E_released": b["E_released"],
                      "solver_released_percent": 100 * (b["E_before"] - b["E_after"]) / b["E_before"]}
    f5 = rows[config["figures"]["fig5"]["parameter_set"]]
    summary = (f"Fig. 5 set: the paper's step dissipates {f5['dissipation_paper']:.2g} J (psi_before = psi_after) "
               f"and parks {f5['parked_in_rotation_percent']:.1f} % of psi_before in the rotation springs, against a "
               f"restoring moment {f5['moment_8k2mR2theta_b_Nm']:.3g} N*m; the mechanical route "
               f"({sol['rotations']} rotations) releases {f5['solver_released_percent']:.1f} % of the stored energy "
               f"(friction {f5['solver_D_drop']:.2g} J, the rest released at the jump); released at the "
               "paper's sets: " + ", ".join(f"{k} {v['solver_released_percent']:.1f} %" for k, v in rows.items()))
    return {"scope": "breakage step at every set of config figures; solver as config solver", "per_set": rows,
            "percent": None, "largest_percent": 0.0, "changes_figure": [], "summary": summary}


def elastic_stage_numbers(derived_mod, config, choices):
    """The internal variables of (50), (51), (54) just before breakage (elastic stage) at every set,
    under our reading and the two readings of sec3.internal_variables that keep eps^p = 0."""
    rows = {}
    for name, p, res in _each(derived_mod, config, choices):
        row = {}
        for iv in ("paper_50_51", "zero", "least_squares"):
            pt = closed_form_path(p, {**config["sec3"], "internal_variables": iv}, res)[1]
            row[iv] = {"eps1": pt["eps1"], "eps1_pn": pt["eps1_p"], "eps2": pt["eps2"], "eps2_pn": pt["eps2_p"],
                       "X": pt["eps2"] - pt["eps1"], "X_p": pt["X_p"],
                       "eps2_pn_over_eps2": pt["eps2_p"] / pt["eps2"],
                       "X_p_over_X": pt["X_p"] / (pt["eps2"] - pt["eps1"])}
        rows[name] = row
    ours = config["sec3"]["internal_variables"]
    summary = ("just before breakage (nothing slides or breaks), with (50)-(51) eps2^pn / eps2 = " +
               ", ".join(f"{k} {v['paper_50_51']['eps2_pn_over_eps2']:.3f}" for k, v in rows.items()) +
               "; (eps2 - eps1)^pt / (eps2 - eps1) = " +
               ", ".join(f"{k} {v['paper_50_51']['X_p_over_X']:.3f}" for k, v in rows.items()) +
               f" (our reading: internal_variables = {ours}; zero and least_squares give 0)")
    return {"scope": "paper's route just before breakage, every set of config figures", "per_set": rows,
            "percent": None, "largest_percent": 0.0, "changes_figure": [], "summary": summary}


def fabric_numbers(derived_mod, config, choices):
    """(56) with disc 3's own four contacts instead of the isotropic Phi (the choice sec3.fabric)."""
    from .sec3 import sec3_effect  # here: grainbreak.audit.sec3 imports sympy, which no other impact needs

    imp = sec3_effect(derived_mod, config, choices, "fabric")
    imp["summary"] = ("(56) with disc 3's own fabric instead of Phi = N/(2 pi): -sigma_d at breakage " +
                      ", ".join(f"{s} {v['sigma_peak']:+.1f} %" for s, v in next(iter(imp["percent"].values())).items())
                      + " (choice sec3.fabric)")
    imp["changes_figure"] = []  # an alternative reading: the choice's own entry (sec3/fabric) lists the figures
    return imp


def couple_stress_note(derived_mod, config, choices):
    """The impact of (12)/general_Phi: none on Figs. 6-7, which draw sigma_d and eps_v, not the couple stress mu
    (the arguments of every MECHANICS_IMPACTS function, not used)."""
    return {"scope": "Sec. 3 couple stress", "percent": None, "largest_percent": 0.0, "changes_figure": [],
            "note": "none on Figs. 6-7: they draw sigma_d and eps_v, not the couple stress mu"}


MECHANICS_IMPACTS = {
    ("42", "equilibrium"): equilibrium_numbers,
    ("40", "dissipation"): energy_numbers,
    ("51", "elastic_stage"): elastic_stage_numbers,
    ("11", "general_Phi"): fabric_numbers,
    ("12", "general_Phi"): couple_stress_note,
}
