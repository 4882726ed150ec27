"""The data of the paper's figures (no drawing, no sympy): every number Fig. 5 draws (the closed
form's event points, derived and printed equation sets) and every number Figs. 6 and 7 draw (both
routes through breakage, through Sec. 3).

The force-displacement curve of the closed form is piecewise linear, so it is stored and drawn
from its event points: the origin, the breakage point, the drop to F_after.
"""

from __future__ import annotations

from ..model.homogenization import along_curve, closed_form_path
from ..model.parameters import resolve, resolve_choices
from ..solve.closedform import breakage
from ..solve.incremental import solve

__all__ = ["NOT_AVAILABLE", "SEC3_X_NOTE", "SEC3_KEYS", "curve_points", "fig5_data", "sec3_data"]

NOT_AVAILABLE = ("The test data and DEM curves of the original Fig. 5 are not available "
                 "(the source text has no figure images); only the model is drawn. The closed form ends at "
                 "breakage: the rise, and the drop to the force just after breakage (43).")


def curve_points(res, d_max=None):
    """Event points (push, force) of a Breakage result: rise to breakage, drop at breakage."""
    if res.Delta_b is None:
        d = d_max or 0.0
        return [[0.0, 0.0], [d, res.k_pre * d]]
    pts = [[0.0, 0.0], [res.Delta_b, res.F_b]]
    if res.F_after is not None:
        pts.append([res.Delta_b, res.F_after])
    return pts


def fig5_data(derived_mod, printed_mod, p, choices, delta_max_over_delta_b):
    out = {"parameters": p, "choices": choices, "note": NOT_AVAILABLE, "sets": {}}
    for label, mod in (("derived", derived_mod), ("printed", printed_mod)):
        res = breakage(mod, p, choices, label)
        out["sets"][label] = {"result": res.to_dict(), "points": curve_points(res)}
    dbs = [s["result"]["Delta_b"] for s in out["sets"].values() if s["result"]["Delta_b"]]
    out["delta_max"] = delta_max_over_delta_b * max(dbs) if dbs else None
    return out


SEC3_X_NOTE = ("x-axis: -eps2 = -u_y(3)/2R, the axial (vertical) compressive strain of the element through "
               "disc 3 (45) -- the strain conjugate to the loading direction; the paper does not name its x-axis.")
SEC3_KEYS = ("Delta", "eps1", "eps2", "eps_v", "sigma_d", "sigma_d_avg", "X_t_43", "X_t_13")


def _slim(points):
    return [{k: float(pt[k]) for k in SEC3_KEYS} for pt in points]


def sec3_data(cfg, fig, derived_mod, printed_mod):
    """Every number Fig. 6 or 7 draws: per parameter set the paper's route (closed form, derived and
    printed equations) and the mechanical route (incremental solver), through Sec. 3.  cfg: the
    validated config (defaults filled): paper_constants, choices, the figure's parameter_sets,
    figures, solver, sec3."""
    sec3 = cfg["sec3"]
    sol = dict(cfg["solver"])
    choices = resolve_choices(cfg)
    out = {"figure": fig, "sec3": sec3, "solver": sol, "choices": choices, "x_note": SEC3_X_NOTE, "sets": {}}
    for name in cfg["figures"][fig]["parameter_sets"]:
        p = resolve(cfg, name)
        entry = {"parameters": p, "alpha": p["k1s"] / p["k2s"], "beta": p["k2n"] / p["k2s"]}
        for label, mod in (("derived", derived_mod), ("printed", printed_mod)):
            res = breakage(mod, p, choices, label)
            entry[f"closed_{label}"] = {"breakage": {k: getattr(res, k) for k in
                                                     ("criterion", "Delta_b", "F_b", "F_after", "theta_b")},
                                        "points": _slim(closed_form_path(p, sec3, res)),
                                        "validity": res.validity}
        ref = entry["closed_derived"]["breakage"]["Delta_b"] or 1e-5
        curve = solve(p, dmax=sol["dmax_over_delta_b"] * ref, steps=sol["steps"], rotations=sol["rotations"],
                      broken_tension=choices["broken_contact_tension"], breakage_release=sol["breakage_release"],
                      release_substeps=sol["release_substeps"])
        pts = _slim(along_curve(curve, sec3))
        entry["solver"] = {"breakage": curve.breakage and {k: curve.breakage[k] for k in
                                                           ("criterion", "Delta_b", "F_b", "F_after")},
                           "points": pts, "max_residual": float(curve.residual.max())}
        out["sets"][name] = entry
    return out
