"""The LAMMPS runs of the cross-check as records: the base run of one parameter set (LAMMPS and the
solver with the DEM's conventions on the same push, their comparison, and the average stress of
disc 3's cell from the DEM's contact forces against (56) and against the solver's average stress),
and the repeats that tell how quasi-static (half the loading rate) and how geometric (every stiffness
x f) the differences are.

The base run's record is reproducible bytes (one LAMMPS process, the same input: the same numbers);
its wall times are a record of their own (`timing`), the one part that differs between two runs.
Fig. 5 of the default build draws the base run of its set; `snakemake -j2 crosscheck` runs it and the
repeats at every parameter set of the paper's figures (grainbreak.verify.lammps.sets).
"""

from __future__ import annotations

import time

import numpy as np

from ...model.homogenization import along_curve, cell_area
from ...model.parameters import STIFFNESSES
from ...solve.events import solve_events
from ...solve.results import jsonable
from .compare import SOLVER_OPTIONS, choice_effects, compare_once, rate_sensitivity, run_solver
from .engine import lammps_coefficients, run_lammps
from .settings import BASE_SETTINGS, REPEAT_SETTINGS

__all__ = ["BASE_SETTINGS", "REPEAT_SETTINGS", "SCALED", "base_settings", "base_run", "cell_stress", "repeats",
           "crosscheck"]

#: the differences whose scaling with the stiffness the geometric check reports
SCALED = ("secant_rel_at_breakage", "Delta_b_rel", "F_b_rel", "F_after_rel", "drop_rel", "post_rel_rms")
#: the points compared in the cell-stress check: (name, LAMMPS point kind, solver breakage index)
CELL_POINTS = (("before_breakage", "before", "index_before"), ("after_breakage", "after", "index_after"))


def base_settings(settings):
    """The keys of config `crosscheck` (settings) that the base run reads (BASE_SETTINGS)."""
    return {k: settings[k] for k in BASE_SETTINGS}


def _rel(a, b):
    return (a - b) / b if b else None


def cell_stress(p, sec3, lmp, curve):
    """sigma_d = (sigma_yy - sigma_xx)/2 of disc 3's cell: the DEM's (1/V) sum f l (its own contact
    forces, current branch vectors; grainbreak.verify.lammps.probe) against the solver's average
    stress and against (56) on the solver's state (grainbreak.model.homogenization, config sec3),
    just before and just after breakage, at the end of the push, and along the branch before breakage
    (the solver interpolated at the DEM's Delta; the first tenth, the start-up transient, left out)."""
    V = cell_area(sec3, p["R"])
    pts = lmp["points"]
    dem = np.array([(q["cell_sum_lf"][1] - q["cell_sum_lf"][0]) / (2 * V) for q in pts])
    Dl = np.array([q["Delta"] for q in pts])
    el = along_curve(curve, sec3)
    Ds = curve.Delta_push
    s56 = np.array([e["sigma_d"] for e in el])
    avg = np.array([e["sigma_d_avg"] for e in el])
    out = {"V": V, "sec3": dict(sec3),
           "curve": {"Delta": Dl.tolist(), "dem": dem.tolist(), "kind": [q["kind"] for q in pts]},
           "solver_curve": {"Delta": Ds.tolist(), "average": avg.tolist(), "eq56": s56.tolist()}}
    sb, lb = curve.breakage, lmp["breakage"]
    kinds = [q["kind"] for q in pts]
    points = {}
    if sb and lb:
        for name, kind, idx in CELL_POINTS:
            i, j = kinds.index(kind), sb[idx]
            points[name] = {"dem": float(dem[i]), "average": float(avg[j]), "eq56": float(s56[j]),
                            "dem_vs_average": _rel(dem[i], avg[j]), "dem_vs_eq56": _rel(dem[i], s56[j])}
        pre_l = np.array([k in ("step", "before") and q["steps"] <= lb["step"] for k, q in zip(kinds, pts)])
        ib = sb["index_before"]
        Dpre, apre, epre = Ds[: ib + 1], avg[: ib + 1], s56[: ib + 1]
    else:
        pre_l = np.array([k == "step" for k in kinds])
        Dpre, apre, epre = Ds, avg, s56
    away = pre_l & (Dl >= 0.1 * Dl[pre_l].max())
    if away.any():
        ai, ei = np.interp(Dl[away], Dpre, apre), np.interp(Dl[away], Dpre, epre)
        out["pre_rms"] = {"dem_vs_average": float(np.sqrt(np.mean(((dem[away] - ai) / ai) ** 2))),
                          "dem_vs_eq56": float(np.sqrt(np.mean(((dem[away] - ei) / ei) ** 2)))}
    last = len(pts) - 1
    if kinds[last] == "step" and abs(Dl[last] - Ds[-1]) <= 1e-3 * Ds[-1]:
        points["end"] = {"dem": float(dem[last]), "average": float(avg[-1]), "eq56": float(s56[-1]),
                         "dem_vs_average": _rel(dem[last], avg[-1]), "dem_vs_eq56": _rel(dem[last], s56[-1])}
    out["points"] = points
    return out


def base_run(p, settings, sec3):
    """The base run of parameters p: (record, timing).  settings: config `crosscheck` (the keys of
    BASE_SETTINGS are read); sec3: config `sec3` (the cell stress)."""
    s = base_settings(settings)
    dmax, lmp, curve, t_solver, cmp_ = compare_once(p, s)
    times = [t_solver] + [run_solver(p, dmax=dmax, steps=s["solver_steps"])[1] for _ in range(4)]
    t_ev = []
    for _ in range(5):  # the solvers are fast: time them five times and report the best
        t = time.perf_counter()
        solve_events(p, dmax=dmax, rotations="free", broken_tension="none")
        t_ev.append(time.perf_counter() - t)
    ib = curve.breakage["index_before"] if curve.breakage else len(curve.F) - 1
    base = [k for k, c in enumerate(curve.contacts) if c in ("3-1", "2-1")]
    rec = {
        "what": "the six-disc assembly in LAMMPS against grainbreak's solver on the same parameters (the base run)",
        "lammps_version": lmp["version"],
        "parameters": p,
        "settings": s,
        "mapping": {k: {"value": v[0], "formula": v[1], "meaning": v[2]} for k, v in lammps_coefficients(p).items()},
        "solver_options": SOLVER_OPTIONS,
        "dmax": dmax,
        "lammps": {k: lmp[k] for k in ("breakage", "dt", "period", "mass", "velocity", "steps",
                                         "lateral_force_max", "lateral_cap")},
        "lammps_curve": [[q["Delta"], q["F"], q["kind"]] for q in lmp["points"]],
        "solver": {"breakage": dict(curve.breakage or {}),
                   "lateral_cap_reached": bool(np.any(curve.capped_lateral)),
                   "base_contacts_in_tension": bool(np.any(curve.forces[:, base, 0] > 0)),
                   "sliding_before_breakage": sorted({curve.contacts[k] for k in range(len(curve.contacts))
                                                      if np.any(curve.sliding[1: ib + 1, k])})},
        "solver_curve": [[float(d), float(f_)] for d, f_ in zip(curve.Delta_push, curve.F)],
        "comparison": cmp_,
        "cell_stress": cell_stress(p, sec3, lmp, curve),
        "lateral_cap_reached_in_lammps": lmp["lateral_force_max"] >= lmp["lateral_cap"],
    }
    timing = {"lammps": lmp["wall_s"], "lammps_run_only": lmp["run_s"], "solver_fixed_step": min(times),
              "solver_event_path": min(t_ev)}
    speed = {"lammps_over_solver": lmp["wall_s"] / min(times), "lammps_over_event_path": lmp["wall_s"] / min(t_ev)}
    return jsonable(rec), {"wall_time_s": timing, "speed_ratio": speed}


def repeats(p, settings, base):
    """The quasi-static and geometric checks of a base run (its record): the run again at half the
    loading rate, and with every stiffness x scaling_factor (Delta/R is that much smaller at the same
    forces, so a geometric difference shrinks as much); and the solver's other conventions against
    LAMMPS's F after.  settings: config `crosscheck`."""
    s = base_settings(settings)
    dmax, lb = base["dmax"], base["lammps"]["breakage"]
    rate = None
    if settings["rate_check"]:
        lmp2 = run_lammps(p, dmax=dmax, **dict(s, loading_steps=2 * s["loading_steps"]))
        rate = rate_sensitivity(lb, base["lammps_curve"], lmp2["breakage"],
                                [[q["Delta"], q["F"], q["kind"]] for q in lmp2["points"]])
    scaling = None
    f = settings["scaling_factor"]
    if f:
        cmp_ = base["comparison"]
        cs = compare_once(dict(p, **{k: p[k] * f for k in STIFFNESSES}), s)[4]
        scaling = {"stiffness_factor": f,
                   "differences": {k: [cmp_.get(k), cs.get(k)] for k in SCALED},
                   "ratio": {k: (cmp_[k] / cs[k] if cs.get(k) else None) for k in SCALED if k in cmp_}}
    return jsonable({"rate_sensitivity": rate, "scaling": scaling,
                     "choice_effects": choice_effects(p, dmax, s["solver_steps"], lb)})


def crosscheck(p, settings, sec3):
    """One parameter set's whole record (the command line's `grainbreak crosscheck`): the base run,
    its repeats and its wall times."""
    rec, timing = base_run(p, settings, sec3)
    return dict(rec, **repeats(p, settings, rec), **timing)
