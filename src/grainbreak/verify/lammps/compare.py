"""The comparison of the LAMMPS run with grainbreak's incremental solver on the same parameters:
stiffness as Delta -> 0, Delta_b, F_b, F after, the post-breakage branch, a repeat at half the
loading rate (quasi-static?), a repeat with every stiffness x f (do the differences scale with
Delta/R?), and the solver's other conventions against LAMMPS.  The record is
results/crosscheck/lammps.json (docs/crosscheck.md)."""

from __future__ import annotations

import time

import numpy as np

from ...model.parameters import STIFFNESSES
from ...solve.events import solve_events
from ...solve.incremental import solve
from ...solve.results import jsonable
from .engine import CrosscheckError, lammps_coefficients, run_lammps

__all__ = ["SOLVER_OPTIONS", "run_solver", "compare", "compare_once", "crosscheck", "dmax_for"]

# ----------------------------------------------------------------------------------------------
# the comparison
# ----------------------------------------------------------------------------------------------

SOLVER_OPTIONS = {"rotations": "free", "broken_tension": "none", "broken_history": "breakage"}


def run_solver(p, *, dmax, steps):
    t = time.perf_counter()
    curve = solve(p, dmax=dmax, steps=steps, **SOLVER_OPTIONS)
    return curve, time.perf_counter() - t


def _rel(a, b):
    return (a - b) / b if b else float("nan")


def _solver_branches(curve):
    """(pre, post) branches of the solver curve as (Delta, F) arrays (post starts at F_after)."""
    D, F = curve.Delta_push, curve.F
    if curve.breakage is None:
        return (D, F), None
    ib, ia = curve.breakage["index_before"], curve.breakage["index_after"]
    return (D[: ib + 1], F[: ib + 1]), (D[ia:], F[ia:])


def compare(lmp_run, curve, p):
    """Relative differences LAMMPS - solver (divided by the solver's value)."""
    R = p["R"]
    pts = lmp_run["points"]
    pre = [q for q in pts if q["kind"] in ("step", "before") and (lmp_run["breakage"] is None
                                                                    or q["steps"] <= lmp_run["breakage"]["step"])]
    (Dp, Fp), post = _solver_branches(curve)
    K_solver = float(Fp[1] / Dp[1])
    out = {"K_solver": K_solver}
    Dl = np.array([q["Delta"] for q in pre])
    Fl = np.array([q["F"] for q in pre])
    db = curve.breakage["Delta_b"] if curve.breakage else Dl.max()
    small = Dl <= 0.1 * db
    if small.sum() < 3:
        small = np.arange(len(Dl)) < 3
    K_l = float(np.sum(Fl[small] * Dl[small]) / np.sum(Dl[small] ** 2))
    out["K_lammps_small_delta"] = K_l
    out["K_rel"] = _rel(K_l, K_solver)
    rel_pre = (Fl / Dl - K_solver) / K_solver
    away = Dl >= 0.1 * db  # the first increments carry the start-up transient of the drive
    out["secant_rel_max"] = float(np.max(np.abs(rel_pre[away]))) if away.any() else None
    out["secant_rel_at_breakage"] = float(rel_pre[-1])
    out["geometric_estimate_at_breakage"] = float(0.1 * Dl.max() / R)
    fit = np.polyfit(Dl[away] / R, rel_pre[away], 1) if away.sum() > 2 else None
    out["secant_rel_slope_per_delta_over_R"] = float(fit[0]) if fit is not None else None
    out["secant_rel_intercept"] = float(fit[1]) if fit is not None else None
    out["pre_curve"] = {"Delta": Dl.tolist(), "rel": rel_pre.tolist()}
    lb, sb = lmp_run["breakage"], curve.breakage
    out["breakage_both"] = bool(lb and sb)
    if lb and sb:
        out["same_criterion"] = lb["criterion"] == sb["criterion"]
        out["same_contact"] = lb["contact"] == sb["contact"] or set(lb["met"]) & set(sb["met"]) != set()
        for k in ("Delta_b", "F_b", "F_after"):
            out[f"{k}_rel"] = _rel(lb[k], sb[k])
        drop_l = (lb["F_b"] - lb["F_after"]) / lb["F_b"]
        drop_s = (sb["F_b"] - sb["F_after"]) / sb["F_b"]
        out["drop_lammps"], out["drop_solver"] = drop_l, drop_s
        out["drop_rel"] = _rel(drop_l, drop_s)
        Dpost, Fpost = post
        q_post = [q for q in pts if q["kind"] == "step" and q["steps"] > lb["step"] and q["Delta"] >= Dpost[0]]
        if q_post:
            Dq = np.array([q["Delta"] for q in q_post])
            Fq = np.array([q["F"] for q in q_post])
            Fs_ = np.interp(Dq, Dpost, Fpost)
            rel = (Fq - Fs_) / Fs_
            out["post_rel_rms"] = float(np.sqrt(np.mean(rel**2)))
            out["post_rel_max"] = float(np.max(np.abs(rel)))
            out["post_F_end_rel"] = float(rel[-1])
            out["post_curve"] = {"Delta": Dq.tolist(), "rel": rel.tolist()}
    return out


def dmax_for(p, factor):
    """factor x the breakage displacement of the exact event path (the same before breakage whatever
    broken_history), searched up to 20 x the force scale max(C_N, C_S) / K."""
    c = run_solver(p, dmax=1e-6 * p["R"], steps=1)[0]
    K = float(c.F[1] / c.Delta_push[1])
    search = 20 * max(p["C_N"], p["C_S"]) / K
    ev = solve_events(p, dmax=search, rotations="free", broken_tension="none")
    if ev.breakage is None:
        raise CrosscheckError(f"the solver finds no breakage up to Delta = {search:.3g} m: nothing to compare")
    return factor * ev.breakage["Delta_b"]


def compare_once(p, s):
    """One LAMMPS run and one solver run on parameters p, settings s: (lammps run, curve, comparison)."""
    dmax = dmax_for(p, s["dmax_over_delta_b"])
    curve, t_solver = run_solver(p, dmax=dmax, steps=s["solver_steps"])
    lmp = run_lammps(p, dmax=dmax, **s)
    return dmax, lmp, curve, t_solver, compare(lmp, curve, p)


SCALED = ("secant_rel_at_breakage", "Delta_b_rel", "F_b_rel", "F_after_rel", "drop_rel", "post_rel_rms")


def crosscheck(p, settings):
    """The full record of results/crosscheck/lammps.json for parameters p (model.parameters.resolve)
    and the crosscheck settings of the config (validated, defaults filled: grainbreak.config)."""
    s = dict(settings)
    dmax, lmp, curve, t_solver, cmp_ = compare_once(p, s)
    times = [t_solver]
    for _ in range(4):  # the solver is fast: time it five times and report the best
        times.append(run_solver(p, dmax=dmax, steps=s["solver_steps"])[1])
    t_ev = []
    for _ in range(5):
        t = time.perf_counter()
        solve_events(p, dmax=dmax, rotations="free", broken_tension="none")
        t_ev.append(time.perf_counter() - t)
    rate = None
    if s["rate_check"]:
        lmp2 = run_lammps(p, dmax=dmax, **dict(s, loading_steps=2 * s["loading_steps"]))
        rate = _rate_sensitivity(lmp, lmp2)
    scaling = None
    f = s["scaling_factor"]
    if f:
        # every stiffness x f: Delta/R / f at the same forces; a geometric difference scales with it
        ps = dict(p, **{k: p[k] * f for k in STIFFNESSES})
        cs = compare_once(ps, s)[4]
        scaling = {"stiffness_factor": f,
                   "differences": {k: [cmp_.get(k), cs.get(k)] for k in SCALED},
                   "ratio": {k: (cmp_[k] / cs[k] if cs.get(k) else None) for k in SCALED if k in cmp_}}
    rec = {
        "what": "the six-disc assembly in LAMMPS against grainbreak.solver on the same parameters",
        "lammps_version": lmp["version"],
        "parameters": p,
        "settings": s,
        "mapping": {k: {"value": v[0], "formula": v[1], "meaning": v[2]} for k, v in lammps_coefficients(p).items()},
        "solver_options": SOLVER_OPTIONS,
        "dmax": dmax,
        "lammps": {k: lmp[k] for k in ("breakage", "dt", "period", "mass", "velocity", "steps",
                                         "lateral_force_max", "lateral_cap")},
        "lammps_curve": [[q["Delta"], q["F"], q["kind"]] for q in lmp["points"]],
        "solver": {"breakage": {k: v for k, v in (curve.breakage or {}).items()},
                   "lateral_cap_reached": bool(np.any(curve.capped_lateral)),
                   "base_contacts_in_tension": bool(np.any(curve.forces[:, 3:5, 0] > 0))},
        "solver_curve": [[float(d), float(f_)] for d, f_ in zip(curve.Delta_push, curve.F)],
        "comparison": cmp_,
        "rate_sensitivity": rate,
        "scaling": scaling,
        "wall_time_s": {"lammps": lmp["wall_s"], "lammps_run_only": lmp["run_s"],
                        "solver_fixed_step": min(times), "solver_event_path": min(t_ev)},
    }
    rec["speed_ratio"] = {"lammps_over_solver": lmp["wall_s"] / min(times),
                          "lammps_over_event_path": lmp["wall_s"] / min(t_ev)}
    rec["lateral_cap_reached_in_lammps"] = lmp["lateral_force_max"] >= lmp["lateral_cap"]
    rec["choice_effects"] = _choice_effects(p, dmax, s["solver_steps"], lmp["breakage"])
    return jsonable(rec)


def _rate_sensitivity(a, b):
    """How much the result moves when the loading is twice as slow (quasi-static check)."""
    out = {}
    la, lb = a["breakage"], b["breakage"]
    if la and lb:
        for k in ("Delta_b", "F_b", "F_after"):
            out[f"{k}_rel"] = _rel(la[k], lb[k])
    pa = [(q["Delta"], q["F"]) for q in a["points"] if q["kind"] == "step"]
    pb = [(q["Delta"], q["F"]) for q in b["points"] if q["kind"] == "step"]
    if pa and pb:
        Da, Fa = np.array(pa).T
        Db, Fb = np.array(pb).T
        m = (Da >= Db.min()) & (Da <= Db.max())
        if la and lb:  # away from the drop (interpolation across it is meaningless)
            m &= np.abs(Da - la["Delta_b"]) > 0.02 * la["Delta_b"]
        Fi = np.interp(Da[m], Db, Fb)
        scale = la["F_b"] if la else float(np.max(np.abs(Fb)))
        out["F_diff_max_over_F_b"] = float(np.max(np.abs(Fa[m] - Fi)) / scale)
    return out


def _choice_effects(p, dmax, steps, lb):
    """F after breakage of the solver under each of the conventions LAMMPS fixes, against LAMMPS."""
    out = []
    for bh in ("breakage", "reference"):
        for bt in ("none", "spring"):
            c = solve(p, dmax=dmax, steps=steps, rotations="free", broken_tension=bt, broken_history=bh)
            b = c.breakage or {}
            out.append({"broken_history": bh, "broken_tension": bt, "F_after": b.get("F_after"),
                        "F_end": float(c.F[-1]),
                        "F_after_rel_lammps": _rel(lb["F_after"], b["F_after"]) if lb and b else None})
    return out
