"""Parameter studies from config (`studies:`): one or two parameters varied over a list or a lin/log
range, around a base parameter set, along a route (closed form, event-driven path, incremental
solver), drawn as lines, a map, force-displacement curves or Sec. 3 stress-strain curves.

Each study is its own set of jobs (chunks -> merge -> figure): adding, changing or deleting a study
re-runs that study's jobs only.  We use our own wildcard per study rather than Snakemake's Paramspace:
Paramspace encodes each parameter point as a path and needs pandas, while a study here is one sweep
evaluated in a few chunk jobs, which is what a cluster wants (few, larger jobs).
"""

from __future__ import annotations

import itertools
import math
import re

from ..core.errors import NumericalError
from ..model.choices import CHOICES, PLOTS, ROUTES
from ..model.homogenization import along_curve, closed_form_path
from ..model.parameters import resolve, resolve_choices
from ..model.sweeps import values
from ..solve.closedform import breakage
from ..solve.events import solve_events
from ..solve.incremental import solve
from .figdata import curve_points

__all__ = ["ROUTES", "PLOTS", "NAME", "CRIT_CODE", "values", "points", "chunk", "evaluate_point", "summarize"]

NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
CRIT_CODE = {"tension": 0, "shear": 1, "moment": 2, None: -1}


def points(study):
    """Every point of a study: the product of the value grids of its `vary` parameters, as {name: value}."""
    names = list(study["vary"])
    grids = [values(study["vary"][k], k) for k in names]
    return [dict(zip(names, combo)) for combo in itertools.product(*grids)]


def chunk(study, i):
    """The points of the study's chunk i: the i-th of study['chunks'] consecutive slices of equal size (the last
    may be shorter or empty)."""
    pts = points(study)
    n = study["chunks"]
    size = math.ceil(len(pts) / n)
    return pts[i * size:(i + 1) * size]


def evaluate_point(cfg, study, point, derived_mod):
    """One point of a study: breakage numbers (and the curve where the plot needs it).  cfg: the
    config sections the study reads (paper_constants, choices, its base set; solver and sec3 where its
    route and plot need them)."""
    over = {k: v for k, v in point.items() if k not in CHOICES}
    ch_over = {k: v for k, v in point.items() if k in CHOICES}
    p = resolve(cfg, study["base"], over)  # resolve takes kL_over_k2s, mu_m, muL_sigmaL overrides too
    choices = resolve_choices(cfg, ch_over)
    cf = breakage(derived_mod, p, choices)
    row = {**{k: v for k, v in point.items()}, "status": cf.status}
    curve = None
    if study["route"] == "closed":
        res = {"Delta_b": cf.Delta_b, "F_b": cf.F_b, "F_after": cf.F_after, "criterion": cf.criterion,
               "theta_b": cf.theta_b}
        if study["plot"] == "force_displacement":
            curve = {"Delta": [x for x, _ in curve_points(cf)], "F": [y for _, y in curve_points(cf)]}
        if study["plot"] == "stress_strain":
            path = closed_form_path(p, cfg["sec3"], cf)
            curve = {"eps2": [q["eps2"] for q in path], "sigma_d": [q["sigma_d"] for q in path]}
    else:
        dmax = study["dmax_over_delta_b"] * (cf.Delta_b or 1e-5)
        sol = cfg["solver"]
        how = {"rotations": sol["rotations"], "broken_tension": choices["broken_contact_tension"],
               "breakage_release": sol["breakage_release"], "release_substeps": sol["release_substeps"]}
        try:
            if study["route"] == "events":
                path = solve_events(p, dmax=dmax, **how)
            else:
                path = solve(p, dmax=dmax, steps=study["steps"], **how)
        except NumericalError as exc:  # reported as such in the point's status, the sweep goes on
            row.update({"status": f"numerical trouble: {exc}", "Delta_b": None, "F_b": None, "F_after": None,
                        "criterion": None, "theta_b": None, "rel_drop": None, "criterion_code": -1})
            return row, None
        b = path.breakage or {}
        res = {"Delta_b": b.get("Delta_b"), "F_b": b.get("F_b"), "F_after": b.get("F_after"),
               "criterion": b.get("criterion"), "theta_b": None}
        if study["plot"] == "force_displacement":
            curve = {"Delta": [float(x) for x in path.Delta_push], "F": [float(y) for y in path.F]}
        if study["plot"] == "stress_strain" and study["route"] == "incremental":
            pts = along_curve(path, cfg["sec3"])
            curve = {"eps2": [q["eps2"] for q in pts], "sigma_d": [q["sigma_d"] for q in pts]}
    row.update(res)
    Fb, Fa = row["F_b"], row["F_after"]
    row["rel_drop"] = None if Fb in (None, 0) or Fa is None else (Fb - Fa) / Fb
    row["criterion_code"] = CRIT_CODE.get(row["criterion"], -1)
    return row, curve


def summarize(name, study, rows):
    """How much Delta_b, F_b, the relative drop move across the study, and which criteria govern."""
    out = {"study": name, "base": study["base"], "vary": study["vary"], "route": study["route"],
           "points": len(rows), "statuses": {}, "criteria": {}}
    for r in rows:
        out["statuses"][r["status"]] = out["statuses"].get(r["status"], 0) + 1
        out["criteria"][str(r["criterion"])] = out["criteria"].get(str(r["criterion"]), 0) + 1
    for q in ("Delta_b", "F_b", "F_after", "rel_drop"):
        vals = [r[q] for r in rows if isinstance(r.get(q), (int, float)) and math.isfinite(r[q])]
        if vals:
            lo, hi = min(vals), max(vals)
            out[q] = {"min": lo, "max": hi, "spread_percent": None if lo == 0 else 100 * (hi - lo) / abs(lo)}
    return out
