"""Work-precision benchmark: run time against error, for the closed form, the event-driven path
and the fixed-step incremental solver, against a 50-digit mpmath reference through the same
equations (grainbreak.precision).

Reference (rotations locked, the paper's kinematics, a set where nothing slides or opens but the
broken 3-2 bond): the elastic stage is the derived closed form, F = k_pre Delta up to Delta_b; after
breakage every bonded contact is a k2 spring from the reference configuration, so the mechanical
force just after breakage is k_post Delta_b with k_post the same closed form evaluated at k1 = k2.
Both in mpmath.  Times are medians over repeats, in-process and warm (time.perf_counter).
"""

from __future__ import annotations

import time

import mpmath
import numpy as np

from ..model.parameters import sec4_rules
from ..solve.closedform import breakage_point_vectorized, evaluate
from ..solve.events import solve_events
from ..solve.incremental import solve
from .precision import reference_breakage

__all__ = ["STEPS", "median_time", "reference", "ref_curve", "work_precision", "throughput", "fixed_step_order"]

STEPS = (5, 10, 20, 50, 100, 200, 500)


def median_time(fn, repeats=7, min_time=0.02, warm=False):
    """Median wall time of one call of fn (warm: one call first, unless the caller has just made that
    very call -- warm=True; each sample loops >= min_time)."""
    if not warm:
        fn()
    samples = []
    for _ in range(repeats):
        n, t0 = 0, time.perf_counter()
        while True:
            fn()
            n += 1
            dt = time.perf_counter() - t0
            if dt >= min_time:
                break
        samples.append(dt / n)
    return float(np.median(samples))


def reference(p, mpmod, choices):
    """mpmath reference of the locked mechanical path: Delta_b, F_b, F_after, k_pre, k_post."""
    with mpmath.workdps(50):
        r = reference_breakage(p, choices, mod=mpmod)
        k2 = {**p, "k1n": p["k2n"], "k1s": p["k2s"], "k1m": p["k2m"]}
        f, args = mpmod.FUNCTIONS["k_pre"]
        k_post = f(*[mpmath.mpf(k2[a]) for a in args])
        return {"Delta_b": r.Delta_b, "F_b": r.F_b, "F_after": k_post * r.Delta_b, "k_pre": r.k_pre,
                "k_post": k_post, "criterion": r.criterion}


def ref_curve(ref, x):
    """Reference force on a push grid x (the drop at Delta_b: the after-value from Delta_b on)."""
    out = []
    for xi in x:
        xi = mpmath.mpf(float(xi))
        out.append(ref["k_pre"] * xi if xi < ref["Delta_b"] else ref["k_post"] * xi)
    return out


def _rel(a, b):
    b = mpmath.mpf(b)
    return float(abs(mpmath.mpf(float(a)) - b) / abs(b)) if b != 0 else float(abs(a))


def _curve_error(x_pts, F_pts, ref, grid):
    """Max relative error of the piecewise-linear curve through (x_pts, F_pts) on the grid,
    away from the drop itself (the grid avoids Delta_b)."""
    F = np.interp(grid, x_pts, F_pts)
    # np.interp takes the right-hand value at a repeated x: match the reference's convention
    R = ref_curve(ref, grid)
    return max(_rel(f, r) for f, r in zip(F, R) if r != 0)


def work_precision(p, choices, mpmod, derived_mod, dmax_over=1.5, repeats=5):
    """Rows: solver, setting, median time (s), errors of Delta_b, F_b, F_after, whole curve."""
    ref = reference(p, mpmod, choices)
    Db = float(ref["Delta_b"])
    dmax = dmax_over * Db
    grid = np.linspace(0.0, dmax, 401)[1:]
    grid = grid[np.abs(grid - Db) > 1e-9 * Db]
    rows = []

    def add(solver, setting, t, Delta_b, F_b, F_after, x_pts=None, F_pts=None):
        rows.append({"solver": solver, "setting": setting, "time_s": t,
                     "err_Delta_b": _rel(Delta_b, ref["Delta_b"]), "err_F_b": _rel(F_b, ref["F_b"]),
                     "err_F_after": None if F_after is None else _rel(F_after, ref["F_after"]),
                     "err_curve": None if x_pts is None else _curve_error(x_pts, F_pts, ref, grid)})

    cf = evaluate(derived_mod, p, choices)
    t = median_time(lambda: evaluate(derived_mod, p, choices), repeats)
    add("closed form (breakage point)", "-", t, cf.Delta_b, cf.F_b, None)
    P1 = {k: np.array([v]) for k, v in p.items()}
    t = median_time(lambda: breakage_point_vectorized(derived_mod, P1), repeats)
    Dv, Fv, _ = breakage_point_vectorized(derived_mod, P1)
    add("closed form, vectorized (1 set)", "-", t, Dv[0], Fv[0], None)
    ev = solve_events(p, dmax=dmax, rotations="locked")
    t = median_time(lambda: solve_events(p, dmax=dmax, rotations="locked"), repeats)
    add("event-driven path", "exact events", t, ev.breakage["Delta_b"], ev.breakage["F_b"], ev.breakage["F_after"],
        *_piecewise(ev.Delta_push, ev.F))
    for n in STEPS:
        def run():
            return solve(p, dmax=dmax, steps=n, rotations="locked")

        cv = run()  # the accuracy run, and the warm-up call of the timing: the same call is timed
        t = median_time(run, max(2, repeats // 2), 0.0, warm=True)
        add("fixed-step Newton", f"steps={n}", t, cv.breakage["Delta_b"], cv.breakage["F_b"], cv.breakage["F_after"],
            *_piecewise(cv.Delta_push, cv.F))
    return ref, rows


def _piecewise(x, F):
    """Points for np.interp: at the repeated breakage abscissa keep the after-value to the right."""
    x = np.asarray(x, dtype=float)
    F = np.asarray(F, dtype=float)
    order = np.argsort(x, kind="stable")
    return x[order], F[order]


def throughput(derived_mod, constants, n=1_000_000, seed=0, repeats=5):
    """Closed-form breakage points per second, vectorized over n random parameter sets (the stiffnesses
    by the rules of Sec. 4 from random alpha, beta, k2s; the constants as given)."""
    rng = np.random.default_rng(seed)
    k2s = 10 ** rng.uniform(3, 7, n)
    a, b = 10 ** rng.uniform(-0.3, 1.2, n), 10 ** rng.uniform(-0.3, 1.2, n)
    P = {**sec4_rules(k2s, a, b, 1.0), **{k: np.full(n, float(constants[k])) for k in ("C_N", "C_S", "R")}}
    t = median_time(lambda: breakage_point_vectorized(derived_mod, P), repeats, 0.0)
    return {"n": n, "median_s": t, "sets_per_s": n / t}


def fixed_step_order(p, choices, name, derived_mod, steps=(5, 10, 20, 40, 80, 160, 320), rotations="free",
                     dmax_over=3.0):
    """Whole-curve error of the fixed-step solver against the exact event-driven path on a set with
    events inside the steps (slip, rolling, contacts opening), and its first-order bound: between
    nodes the solver's curve is the chord, so at a kink of slope jump s the error is at most s h / 4."""
    Db = evaluate(derived_mod, p, choices).Delta_b
    dmax = dmax_over * Db
    ev = solve_events(p, dmax=dmax, rotations=rotations, broken_tension=choices["broken_contact_tension"])
    grid = np.linspace(0.0, dmax, 4001)[1:]
    Fref = ev.F_at(grid)
    Fmax = float(np.max(np.abs(Fref)))
    x, F = np.asarray(ev.Delta_push), np.asarray(ev.F)
    # slope jumps at the kinks the fixed-step solver does not locate (not at the drop, which it does)
    jump = 0.0
    for i in range(1, len(x) - 1):
        if x[i] - x[i - 1] > 0 and x[i + 1] - x[i] > 0 and abs(x[i] - ev.breakage["Delta_b"]) > 0:
            jump = max(jump, abs((F[i + 1] - F[i]) / (x[i + 1] - x[i]) - (F[i] - F[i - 1]) / (x[i] - x[i - 1])))
    rows = []
    for n in steps:
        def run():
            return solve(p, dmax=dmax, steps=n, rotations=rotations, broken_tension=choices["broken_contact_tension"])

        cv = run()  # the accuracy run, and the warm-up call of the timing: the same call is timed
        xs, Fs = _piecewise(cv.Delta_push, cv.F)
        h = dmax / n
        mask = np.abs(grid - ev.breakage["Delta_b"]) > h  # the drop itself is located exactly by both
        err = float(np.max(np.abs(np.interp(grid, xs, Fs) - Fref)[mask]) / Fmax)
        t = median_time(run, 2, 0.0, warm=True)
        rows.append({"set": name, "steps": n, "h": h, "time_s": t, "err_curve": err,
                     "bound_first_order": jump * h / 4 / Fmax})
    return {"events": [e["kind"] for e in ev.events], "rows": rows}
