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

import numpy as np

from .params import CHOICES, SHORTCUTS, SPEC

ROUTES = ("closed", "events", "incremental")
PLOTS = ("lines", "map", "force_displacement", "stress_strain")
NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
CRIT_CODE = {"tension": 0, "shear": 1, "moment": 2, None: -1}


class StudyError(ValueError):
    pass


def values(spec, where):
    """A list, or {lin: [a, b, n]} / {log: [a, b, n]} -> list of values."""
    if isinstance(spec, list):
        if not spec:
            raise StudyError(f"{where}: empty list of values")
        return spec
    if isinstance(spec, dict) and len(spec) == 1:
        (kind, args), = spec.items()
        if kind in ("lin", "log") and isinstance(args, list) and len(args) == 3:
            a, b, n = args
            if not all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in (a, b)):
                raise StudyError(f"{where}.{kind}: bounds must be finite numbers")
            if isinstance(n, bool) or not isinstance(n, int) or n < 2:
                raise StudyError(f"{where}.{kind}: the number of points must be a whole number >= 2")
            if not a < b:
                raise StudyError(f"{where}.{kind}: empty or reversed range [{a}, {b}]: the first bound must be smaller")
            if kind == "log":
                if a <= 0:
                    raise StudyError(f"{where}.log: bounds must be > 0")
                return list(np.geomspace(a, b, n))
            return list(np.linspace(a, b, n))
    raise StudyError(f"{where}: expected a list of values or {{lin: [a, b, n]}} / {{log: [a, b, n]}}")


def check_study(name, st, cfg, where="config: studies"):
    w = f"{where}.{name}"
    if not NAME.match(str(name)):
        raise StudyError(f"{w}: a study name must be letters, digits and _ (starting with a letter)")
    if not isinstance(st, dict):
        raise StudyError(f"{w}: must be a mapping")
    unknown = set(st) - {"base", "vary", "route", "plot", "chunks", "dmax_over_delta_b", "steps"}
    if unknown:
        raise StudyError(f"{w}: unknown key(s) {', '.join(sorted(unknown))}; allowed: base vary route plot chunks "
                         "dmax_over_delta_b steps")
    if st.get("base") not in cfg.get("parameter_sets", {}):
        raise StudyError(f"{w}.base = {st.get('base')!r}: must name one of parameter_sets "
                         f"({', '.join(cfg.get('parameter_sets', {}))})")
    vary = st.get("vary")
    if not isinstance(vary, dict) or not 1 <= len(vary) <= 2:
        raise StudyError(f"{w}.vary: must name one or two parameters to vary")
    for k, spec in vary.items():
        if k not in SPEC and k not in SHORTCUTS and k not in CHOICES:
            raise StudyError(f"{w}.vary.{k}: not a parameter; allowed: {' '.join(list(SPEC) + list(SHORTCUTS) + list(CHOICES))}")
        vals = values(spec, f"{w}.vary.{k}")
        from .params import check_choice, check_value

        for v in vals:
            try:
                check_choice(k, v) if k in CHOICES else check_value(k, v)
            except ValueError as exc:
                raise StudyError(f"{w}.vary.{k}: {exc}") from None
    route = st.get("route", "closed")
    if route not in ROUTES:
        raise StudyError(f"{w}.route = {route!r}: must be one of {', '.join(ROUTES)}")
    plot = st.get("plot", "lines" if len(vary) == 1 else "map")
    if plot not in PLOTS:
        raise StudyError(f"{w}.plot = {plot!r}: must be one of {', '.join(PLOTS)}")
    if plot == "map" and len(vary) != 2:
        raise StudyError(f"{w}.plot = map: needs two varied parameters")
    if plot != "map" and len(vary) != 1:
        raise StudyError(f"{w}.plot = {plot}: needs one varied parameter (map takes two)")
    if plot == "stress_strain" and route == "events":
        raise StudyError(f"{w}: plot stress_strain needs route closed or incremental (the Sec. 3 element uses the "
                         "contact forces of every point)")
    ch = st.get("chunks", 1)
    if isinstance(ch, bool) or not isinstance(ch, int) or ch < 1:
        raise StudyError(f"{w}.chunks = {ch!r}: must be a whole number >= 1")
    return {"base": st["base"], "vary": vary, "route": route, "plot": plot, "chunks": ch,
            "dmax_over_delta_b": float(st.get("dmax_over_delta_b", 1.5)), "steps": int(st.get("steps", 200))}


def check_studies(cfg, where="config"):
    studies = cfg.get("studies") or {}
    if not isinstance(studies, dict):
        raise StudyError(f"{where}: studies must be a mapping of study names")
    return {name: check_study(name, st, cfg, f"{where}: studies") for name, st in studies.items()}


def points(study):
    names = list(study["vary"])
    grids = [values(study["vary"][k], k) for k in names]
    return [dict(zip(names, combo)) for combo in itertools.product(*grids)]


def chunk(study, i):
    pts = points(study)
    n = study["chunks"]
    size = math.ceil(len(pts) / n)
    return pts[i * size:(i + 1) * size]


def evaluate_point(cfg, study, point, derived_mod):
    """One point of a study: breakage numbers (and the curve where the plot needs it)."""
    from .closedform import breakage
    from .params import resolve, resolve_choices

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
            from .figures import curve_points

            curve = {"Delta": [x for x, _ in curve_points(cf)], "F": [y for _, y in curve_points(cf)]}
        if study["plot"] == "stress_strain":
            from .homogenization import check_sec3, closed_form_path

            path = closed_form_path(p, check_sec3(cfg.get("sec3") or {}), cf)
            curve = {"eps2": [q["eps2"] for q in path], "sigma_d": [q["sigma_d"] for q in path]}
    else:
        dmax = study["dmax_over_delta_b"] * (cf.Delta_b or 1e-5)
        rot = (cfg.get("solver") or {}).get("rotations", "free")
        if study["route"] == "events":
            from .events import solve_events

            path = solve_events(p, dmax=dmax, rotations=rot, broken_tension=choices["broken_contact_tension"])
        else:
            from .solver import solve

            path = solve(p, dmax=dmax, steps=study["steps"], rotations=rot,
                         broken_tension=choices["broken_contact_tension"])
        b = path.breakage or {}
        res = {"Delta_b": b.get("Delta_b"), "F_b": b.get("F_b"), "F_after": b.get("F_after"),
               "criterion": b.get("criterion"), "theta_b": None}
        if study["plot"] == "force_displacement":
            curve = {"Delta": [float(x) for x in path.Delta_push], "F": [float(y) for y in path.F]}
        if study["plot"] == "stress_strain" and study["route"] == "incremental":
            from .homogenization import along_curve, check_sec3

            pts = along_curve(path, check_sec3(cfg.get("sec3") or {}))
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
