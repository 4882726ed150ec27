"""The data of the paper's figures (no drawing, no sympy): every number Fig. 5 draws (the closed
form's event points, derived and printed equation sets, the exact event-driven path; the DEM run is
a file of its own, grainbreak.verify.lammps.runs) and every number Figs. 6 and 7 draw (both routes
through breakage, through Sec. 3).

The force-displacement curve of the closed form is piecewise linear, so it is stored and drawn
from its event points: the origin, the breakage point, the drop to F_after; so is the event-driven
path's (its events).  The Sec. 3 element is not quite linear along a segment (its angle t43 depends
on u_x(3)), so the Sec. 3 curves are evaluated at SEGMENT_POINTS points inside each segment too, from
the exact state there (grainbreak.model.homogenization.along_events).
"""

from __future__ import annotations

from ..model.homogenization import along_events, closed_form_path
from ..model.parameters import ratios, resolve, resolve_choices
from ..solve.closedform import breakage
from ..solve.events import solve_events

__all__ = ["NOT_AVAILABLE", "SEC3_X_NOTE", "SEC3_KEYS", "SEGMENT_POINTS", "QUANTITIES", "curve_points",
           "path_points", "fig5_data", "fig5_dem_differences", "sec3_data"]

NOT_AVAILABLE = ("The test data and the DEM curve of the original Fig. 5 are not available (the source text has no "
                 "figure images). The DEM curve drawn here is our own simulation of the same six-disc assembly "
                 "in LAMMPS (grainbreak.verify.lammps: bonds bpm/rotational, contacts granular, the paper's "
                 "criteria checked by the driver), not the paper's DEM. The closed form ends at breakage: the "
                 "rise, and the drop to the force just after breakage (43).")

#: points evaluated inside each segment of a Sec. 3 curve (the element's small non-linearity)
SEGMENT_POINTS = 8
#: the breakage quantities a figure compares: key -> (symbol, unit, factor to the unit)
QUANTITIES = {"Delta_b": ("Δ_b", "µm", 1e6), "F_b": ("F_b", "N", 1.0), "F_after": ("F after", "N", 1.0)}


def curve_points(res, d_max=None):
    """Event points (push, force) of a Breakage result: rise to breakage, drop at breakage."""
    if res.Delta_b is None:
        d = d_max or 0.0
        return [[0.0, 0.0], [d, res.k_pre * d]]
    pts = [[0.0, 0.0], [res.Delta_b, res.F_b]]
    if res.F_after is not None:
        pts.append([res.Delta_b, res.F_after])
    return pts


def path_points(path):
    """Event points (push, force) of an event-driven path, and the position of its breakage point
    (before the drop) in them (None without breakage)."""
    pts = [[float(d) + 0.0, float(f) + 0.0] for d, f in zip(path.Delta_push, path.F)]  # + 0.0: no -0.0
    if path.breakage is None:
        return pts, None
    k = next(i for i in range(1, len(pts)) if path.broken[i])
    return pts, k - 1


def _events(path):
    return [{"Delta_push": float(e["Delta_push"]), "kind": e["kind"], "contact": e["contact"]} for e in path.events]


def _breakage(b):
    return b and {k: (float(b[k]) if k in QUANTITIES else b[k]) for k in ("criterion", "contact", *QUANTITIES)}


def fig5_data(derived_mod, printed_mod, p, choices, delta_max_over_delta_b, rotations="free",
              breakage_release="instantaneous", release_substeps=100):
    """Fig. 5's curves: the closed form (derived and printed equations) and the exact event-driven
    path (rotations, choices['broken_contact_tension'], the release at breakage) to delta_max = delta_max_over_delta_b x the
    largest breakage displacement of the three."""
    out = {"parameters": p, "choices": choices, "note": NOT_AVAILABLE, "sets": {}}
    for label, mod in (("derived", derived_mod), ("printed", printed_mod)):
        res = breakage(mod, p, choices, label)
        out["sets"][label] = {"result": res.to_dict(), "points": curve_points(res)}
    dbs = [s["result"]["Delta_b"] for s in out["sets"].values() if s["result"]["Delta_b"]]
    reach = delta_max_over_delta_b * max(dbs) if dbs else None
    kw = dict(rotations=rotations, broken_tension=choices["broken_contact_tension"],
              breakage_release=breakage_release, release_substeps=release_substeps)
    path = solve_events(p, dmax=reach or 1e-5, **kw)
    if path.breakage and path.breakage["Delta_b"] * delta_max_over_delta_b > (reach or 0):
        reach = delta_max_over_delta_b * path.breakage["Delta_b"]
        path = solve_events(p, dmax=reach, **kw)
    pts, ib = path_points(path)
    out["solver"] = {"route": "events", "rotations": rotations, "broken_tension": kw["broken_tension"],
                     "breakage": _breakage(path.breakage), "points": pts, "break_index": ib,
                     "events": _events(path)}
    out["delta_max"] = reach
    return out


def fig5_dem_differences(data, dem):
    """LAMMPS - derived closed form, and LAMMPS - solver with the DEM's conventions, of Delta_b, F_b
    and F after: {against: {quantity: (difference in the unit, relative difference)}}."""
    lb = dem["lammps"]["breakage"]
    out = {}
    for against, b in (("derived", data["sets"]["derived"]["result"]), ("solver", dem["solver"]["breakage"])):
        out[against] = {q: ((lb[q] - b[q]) * f, (lb[q] - b[q]) / b[q]) if lb and b and b.get(q) else None
                        for q, (_, _, f) in QUANTITIES.items()}
    return out


SEC3_X_NOTE = ("x-axis: -eps2 = -u_y(3)/{gauge}, the axial (vertical) compressive strain of the element through "
               "disc 3 (45) -- the strain conjugate to the loading direction; the paper does not name its x-axis.")
SEC3_KEYS = ("Delta", "eps1", "eps2", "eps_v", "sigma_d", "sigma_d_avg", "X_t_43", "X_t_13")


def _slim(points):
    return [{k: float(pt[k]) for k in SEC3_KEYS} for pt in points]


def sec3_data(cfg, fig, derived_mod, printed_mod):
    """Every number Fig. 6 or 7 draws: per parameter set the paper's route (closed form, derived and
    printed equations) and the mechanical route (the exact event-driven path), through Sec. 3.
    cfg: the validated config (defaults filled): paper_constants, choices, the figure's
    parameter_sets, figures, solver (rotations, dmax_over_delta_b), sec3.  Each route gives its points
    and break_index, the positions of the points just before and just after breakage."""
    sec3 = cfg["sec3"]
    sol = {k: cfg["solver"][k] for k in ("rotations", "dmax_over_delta_b", "breakage_release", "release_substeps")}
    choices = resolve_choices(cfg)
    out = {"figure": fig, "sec3": sec3, "solver": dict(sol, route="events", segment_points=SEGMENT_POINTS),
           "choices": choices, "sets": {},
           "x_note": SEC3_X_NOTE.format(gauge={"2R": "2R", "sqrt3R": "sqrt(3)R"}[sec3["eps2_gauge"]])}
    for name in cfg["figures"][fig]["parameter_sets"]:
        p = resolve(cfg, name)
        r = ratios(p)
        entry = {"parameters": p, "alpha": r["alpha"], "beta": r["beta"]}
        for label, mod in (("derived", derived_mod), ("printed", printed_mod)):
            res = breakage(mod, p, choices, label)
            pts = _slim(closed_form_path(p, sec3, res, per_segment=SEGMENT_POINTS))
            entry[f"closed_{label}"] = {"breakage": {k: getattr(res, k) for k in
                                                     ("criterion", "Delta_b", "F_b", "F_after", "theta_b")},
                                        "points": pts, "break_index": [len(pts) - 2, len(pts) - 1] if pts else None,
                                        "validity": res.validity}
        ref = entry["closed_derived"]["breakage"]["Delta_b"] or 1e-5
        path = solve_events(p, dmax=sol["dmax_over_delta_b"] * ref, rotations=sol["rotations"],
                            broken_tension=choices["broken_contact_tension"],
                            breakage_release=sol["breakage_release"], release_substeps=sol["release_substeps"])
        pts, index = along_events(path, sec3, per_segment=SEGMENT_POINTS)
        ib = path_points(path)[1]
        entry["solver"] = {"breakage": _breakage(path.breakage), "points": _slim(pts),
                           "break_index": None if ib is None else [index[ib], index[ib + 1]],
                           "events": _events(path)}
        out["sets"][name] = entry
    return out
