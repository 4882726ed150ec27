"""Newton's method for the equilibrium of the assembly at one Delta, and the location of the
breakage point inside a step.

Newton iterations use the consistent (analytic) tangent of the return mapping; the residual is the
virtual work of the contact forces on the unknowns, sum_c B_c^T f_c = 0 (moments scaled by 1/R so that
every row is a force).  Convergence: max |residual| <= 1e-12 x force scale (largest contact force,
moment / R or F).  The laws are piecewise linear, so once the contact states (stick / slide / roll /
open) are right a Newton step is exact; the iterations are safeguarded by backtracking on the residual,
a trust region (no increment beyond 10 x the current displacement scale) and, where the consistent
tangent is singular, a regularisation K + eps K_el with the stick-predictor tangent K_el; failed solves
are retried from the guess with the rotations zeroed, half the guess, and the start-of-step state.  A
singular stick-predictor tangent (a true mechanism), a non-finite iterate or no convergence raises
SolverError with the step, the contacts involved and the reason; the solver never returns NaN.

Breakage is located inside the step by regula falsi on the criterion functions F^n/C_N - 1,
+-F^s/C_S - 1, +-M/M_C - 1 (exact in one iteration while the contact states do not change, since the
response is then linear in Delta), safeguarded by bisection, each trial re-solved from the state at
the start of the step.
"""

from __future__ import annotations

import math

import numpy as np

from ..core.errors import SolverError

__all__ = ["RES_TOL", "RES_ACCEPT", "COND_MAX", "CRIT_TOL", "condition_number", "equilibrate", "equilibrate_robust",
           "locate", "shorten"]

RES_TOL = 1e-12      # Newton: max |residual| / force scale
RES_ACCEPT = 1e-10   # accepted if Newton stalls (roundoff) below this
COND_MAX = 1e12      # tangent condition number above which it is called singular
CRIT_TOL = 1e-13     # criterion functions g = value / strength - 1 at the located breakage
MAXIT = 100
NONMONO = 10         # non-monotone Newton steps allowed per solve


def condition_number(K):
    """``np.linalg.cond(K)``, the 2-norm condition number (largest over smallest singular value): the
    same float from the same singular values, without the wrapper's error-state and NaN bookkeeping.
    It is inf where the smallest singular value is 0 (``np.linalg.cond`` turns x/0 and 0/0 into inf
    too) and NaN where the singular values are NaN (a K with NaN entries: NaN there too).  Called at
    every Newton iteration: for 6x6 to 12x12 matrices it took 28-39 microseconds against 52-61 for
    ``np.linalg.cond`` (timeit, 2026-12-24), which was 2 % of a cold build's CPU (py-spy)."""
    s = np.linalg.svd(K, compute_uv=False)
    big, small = float(s[0]), float(s[-1])
    if small > 0:
        return big / small
    return math.inf if small == 0 else math.nan


def shorten(dq, radius):
    """The increment dq scaled down to the trust region: largest component at most radius (radius <= 0: as is)."""
    size = np.max(np.abs(dq))
    return dq * (radius / size) if size > radius > 0 else dq


def equilibrate(asm, base, Delta, guess, broken):
    """Newton with the consistent tangent from `guess`, safeguarded for the non-smooth laws.

    Each iteration tries the consistent tangent K (or, where K is singular, K + eps K_el with the
    stick-predictor tangent K_el and eps = 1e-10 ... 1), with backtracking on max |residual|; if no
    candidate decreases it, the full consistent step is taken anyway (an active-set change often
    needs one non-monotone step), at most NONMONO times."""
    q = guess.copy()
    best = None
    nonmono = 0
    ahead = None  # the evaluation at the new q, when the line search has just made it
    for it in range(MAXIT + 1):
        st, r, K, K_el = ahead if ahead is not None else asm.evaluate(q, Delta, base, broken)
        ahead = None
        cond = condition_number(K)
        st.cond = float(cond) if math.isfinite(cond) else float("inf")
        st.iterations = it
        if not np.all(np.isfinite(st.f)) or not math.isfinite(st.residual):
            raise SolverError(asm.step, asm.suspects(st), "non-finite contact forces", Delta)
        if best is None or st.residual < best.residual:
            best = st
        if st.residual <= RES_TOL:
            return st
        if it == MAXIT:
            break
        singular = not math.isfinite(cond) or cond > COND_MAX
        if singular:
            # e.g. disc 4 when both its contacts slide and roll: a kink of the return mapping (a
            # perturbation makes one of them stick) rather than a mechanism -- unless the stick
            # predictor is singular too
            cond_el = condition_number(K_el)
            if not math.isfinite(cond_el) or cond_el > COND_MAX:
                raise SolverError(asm.step, asm.suspects(st, K),
                                  f"singular tangent (condition number {cond:.3g}, stick predictor "
                                  f"{cond_el:.3g}): the assembly is a mechanism for these contact states",
                                  Delta)
            tangents = [K + eps * K_el for eps in (1e-10, 1e-6, 1e-3, 1e-1, 1.0)]
        else:
            tangents = [K, K + 1e-3 * K_el, K_el]
        merit = np.max(np.abs(r))
        step = None
        # trust region: an increment far beyond the displacement scale (say a rotation R w of 10 x
        # the push) is a near-singular direction, not small-displacement physics -- shorten it
        radius = 10.0 * (np.max(np.abs(q)) + abs(Delta))
        for Kt in tangents:
            dq = shorten(np.linalg.solve(Kt, -r), radius)
            if not np.all(np.isfinite(dq)):
                continue
            lam = 1.0
            for _ in range(12):
                trial = asm.evaluate(q + lam * dq, Delta, base, broken)
                if np.max(np.abs(trial[1])) < merit * (1 - 1e-4 * lam):
                    # q + step below is this very array (q + lam * dq): its evaluation is the next
                    # iteration's, made once
                    step, ahead = lam * dq, trial
                    break
                lam *= 0.5
            if step is not None:
                break
        if step is None:
            nonmono += 1
            if nonmono > NONMONO:
                break
            step = shorten(np.linalg.solve(tangents[0], -r), radius)
            if not np.all(np.isfinite(step)):
                raise SolverError(asm.step, asm.suspects(st), "non-finite Newton increment", Delta)
        q = q + step
    if best is not None and best.residual <= RES_ACCEPT:
        return best
    how = "singular" if best.cond > COND_MAX else f"condition number {best.cond:.3g}"
    raise SolverError(asm.step, asm.suspects(best),
                      f"Newton did not converge in {it} iterations (best residual "
                      f"{best.residual:.3g} x force scale, consistent tangent {how} there)", Delta)

def equilibrate_robust(asm, base, Delta, guess, broken):
    """equilibrate() from `guess`; on failure retry from guess with the rotations zeroed, from
    half of guess and from the base state (the non-smooth Newton can wander off into states where
    everything slides and rolls); re-raise the first error if every start fails."""
    try:
        return equilibrate(asm, base, Delta, guess, broken)
    except SolverError as first:
        rot = asm.scale != 1.0
        for g in (np.where(rot, 0.0, guess), 0.5 * guess, base.q.copy()):
            try:
                return equilibrate(asm, base, Delta, g, broken)
            except SolverError:
                continue
        raise first


def locate(asm, st0, st1):
    """Delta in (st0.Delta, st1.Delta] at which the first criterion is met, and the state there."""
    a, ga = st0, asm.criterion_values(st0)[0]
    b, gb = st1, asm.criterion_values(st1)[0]
    labels = asm.criterion_values(st1)[1]
    slow = 0
    for _ in range(200):
        width = b.Delta - a.Delta
        met = gb >= 0
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(met & (gb > ga), ga / (ga - gb), np.inf)
        t = np.clip(t, 0.0, 1.0)
        j = int(np.argmin(t))
        frac = float(t[j]) if math.isfinite(t[j]) else 0.5
        if slow >= 2:
            frac, slow = 0.5, 0
        D = a.Delta + frac * width
        guess = a.q + frac * (b.q - a.q)
        st = equilibrate_robust(asm, st0, D, guess, False)
        g = asm.criterion_values(st)[0]
        if g.max() <= CRIT_TOL and g.max() >= -CRIT_TOL:
            return st, g, labels
        if g.max() > CRIT_TOL:
            new = (a.Delta, st.Delta)
            b, gb = st, g
        else:
            new = (st.Delta, b.Delta)
            a, ga = st, g
        if abs(new[1] - new[0]) > 0.5 * abs(width):
            slow += 1
        else:
            slow = 0
        if abs(b.Delta - a.Delta) <= 1e-15 * abs(b.Delta):
            return a, ga, labels
    raise SolverError(asm.step, "bonds", "breakage point not located to 1e-15 in 200 iterations", b.Delta)
