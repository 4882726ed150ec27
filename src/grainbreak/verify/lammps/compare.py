"""The comparison of a LAMMPS run with grainbreak's incremental solver on the same parameters:
stiffness as Delta -> 0, Delta_b, F_b, F after, the post-breakage branch; the rate sensitivity
(a repeat at half the loading rate: quasi-static?) and the solver's other conventions against
LAMMPS.  The runs and records: grainbreak.verify.lammps.runs (docs/crosscheck.md)."""

from __future__ import annotations

import time

import numpy as np

from ...solve.events import solve_events
from ...solve.incremental import solve
from .engine import CrosscheckError, run_lammps

__all__ = ["SOLVER_OPTIONS", "run_solver", "compare", "compare_once", "dmax_for", "rate_sensitivity",
           "choice_effects"]

# ----------------------------------------------------------------------------------------------
# the comparison
# ----------------------------------------------------------------------------------------------

SOLVER_OPTIONS = {"rotations": "free", "broken_tension": "none", "broken_history": "breakage"}


def run_solver(p, *, dmax, steps):
    """The incremental solver with the DEM's conventions (SOLVER_OPTIONS) on p up to dmax in `steps` steps:
    (curve, wall time in s)."""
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


def rate_sensitivity(a_breakage, a_curve, b_breakage, b_curve):
    """How much the result moves when the loading is twice as slow (quasi-static check): breakage
    numbers, and the largest difference of the two curves (a_curve, b_curve: [Delta, F, kind] points)
    away from the drop, over F_b."""
    out = {}
    la, lb = a_breakage, b_breakage
    if la and lb:
        for k in ("Delta_b", "F_b", "F_after"):
            out[f"{k}_rel"] = _rel(la[k], lb[k])
    pa = [(q[0], q[1]) for q in a_curve if q[2] == "step"]
    pb = [(q[0], q[1]) for q in b_curve if q[2] == "step"]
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


def choice_effects(p, dmax, steps, lb):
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
