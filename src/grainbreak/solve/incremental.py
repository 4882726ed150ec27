"""Quasi-static, small-displacement solver of the six-disc assembly under displacement control.

Disc 4 is pushed down: its signed y-displacement Delta goes from 0 to -dmax in `steps` equal steps
(docs/conventions.md: Delta < 0 when pushed); the unknowns and boundary conditions are those of
grainbreak.solve.kinematics.  Contact kinematics (19)-(22) and the laws (13)-(18) are the functions of
grainbreak.model.contact, applied by grainbreak.solve.assembly (forces, tangent, energy) through the
one classification of grainbreak.solve.laws, with the safeguarded Newton method of
grainbreak.solve.newton; the only thing written here is the bookkeeping around them.

Breakage.  All three bonded contacts break together at the first Delta at which a criterion of
Sec. 2.2 is met at one of them (contact.criteria_met: F^n >= C_N, |F^s| >= C_S, |M| >= M_C), located
inside the step (newton.locate).  At that same Delta the laws are switched and the assembly
re-equilibrated:

    history convention (`broken_history`): "reference" (default) -- s^p = w^p = 0 at breakage, so
    F^n = k2n (du)^n, F^s = k2s (du)^s, M = k2m R^2 dw (capped), (14)-(17) as printed with (du)
    measured from the reference configuration; "breakage" -- the new tangential and rolling springs
    start unstretched at breakage (s^p, w^p set to the relative displacement and rotation there), as
    a DEM code does when a bond is deleted and a fresh contact is created (grainbreak.verify.lammps).
    The normal spring is measured from the reference configuration in both (the discs touch there), and the reset releases the bonds' shear and rolling energy into E_rel, not into D.

Release (`breakage_release`, grainbreak.solve.release): "instantaneous" (default) re-equilibrates in
one implicit step of the return mapping; "gradual" releases the out-of-balance force in
`release_substeps` steps.  They differ only where a friction or rolling cap is active during the
release (the laws are path-dependent there).

`broken_tension`: "spring" = (14) as printed, a broken contact carries tension k2n (du)^n (and, having
no compression, no shear and no moment under the caps); "none" = a broken contact in tension
((du)^n > 0) carries nothing.  The option concerns the broken bonds only: the contacts with disc 1
always follow (14) as printed (the brief's reading; noted in the report).

Known limitation: when both contacts of disc 4 (or disc 1) slide *and* roll, that disc's rotation is
not determined by the rate-independent laws (any small rotation keeps both at their caps); the solver
then returns the regularised, near-zero value (tangent_cond = inf at those points).  With rotations
free and small beta (k2n/k2s < ~0.5, where the base contacts slide before breakage) this can break the
mirror symmetry of w1, w4 at the 1e-7 level.

Energy.  External work W = int F d(-Delta) (trapezoidal rule), stored energy E (potential of the
current elastic parts), frictional dissipation D = sum int F^s ds^p + M dw^p (trapezoidal rule on the
same steps), energy released at breakage E_rel = E_before - E_after - D_drop at the fixed Delta_b
(D_drop: the friction work of the slip during re-equilibration, counted with the final forces).
W - E - D - E_rel per step is reported; with the trapezoidal rule it vanishes identically for steps in
which every contact law is linear over the step (elastic, or sliding with a fixed direction: the
caps are linear in F^n), and is of second order in the step for steps in which a lateral contact opens
or reaches its cap, or a broken contact opens under "none" (kinks of a non-linear elastic law).

Reporting convention (as closedform): `Delta_push` = -Delta >= 0 and `F` = compressive force on
disc 4 >= 0; `breakage` gives Delta_b, F_b, F_after as positive magnitudes.
"""

from __future__ import annotations

import math

import numpy as np

from ..core.errors import ConfigError, SolverError
from ..model.choices import BROKEN_CONTACT_TENSION, BROKEN_HISTORY, ROTATIONS
from ..model.geometry import BONDS, CONTACT_NAMES, CONTACTS
from ..model.parameters import MODEL_PARAMETERS, check_value
from .assembly import NC, Assembly
from .kinematics import Q_NAMES
from .newton import equilibrate_robust, locate
from .release import check_release, release, violations
from .results import Curve, State, jsonable, zero_state

__all__ = ["solve", "solve_releases", "check_inputs", "Curve", "SolverError", "PARAMETERS", "Q_NAMES", "jsonable"]

#: The 14 model parameters the solver needs
PARAMETERS = MODEL_PARAMETERS
BROKEN_TENSION = BROKEN_CONTACT_TENSION


def check_inputs(p, dmax, steps, rotations, broken_tension):
    """The solver's inputs, checked (ConfigError naming the key); returns (clean p, dmax, steps)."""
    if not isinstance(p, dict):
        raise ConfigError(f"p must be a dict of the model parameters ({', '.join(PARAMETERS)})")
    missing = [k for k in PARAMETERS if k not in p]
    if missing:
        raise ConfigError(f"p: missing parameter(s) {', '.join(missing)}")
    clean = {k: check_value(k, p[k], "solve") for k in PARAMETERS}
    if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 1:
        raise ConfigError(f"steps = {steps!r}: must be an integer >= 1")
    if isinstance(dmax, bool):
        raise ConfigError(f"dmax = {dmax!r}: must be a finite number > 0 (m)")
    try:
        d = float(dmax)
    except (TypeError, ValueError):
        raise ConfigError(f"dmax = {dmax!r}: must be a finite number > 0 (m)") from None
    if not (math.isfinite(d) and d > 0):
        raise ConfigError(f"dmax = {dmax!r}: must be a finite number > 0 (m)")
    if rotations not in ROTATIONS:
        raise ConfigError(f"rotations = {rotations!r}: must be one of {', '.join(ROTATIONS)}")
    if broken_tension not in BROKEN_TENSION:
        raise ConfigError(f"broken_tension = {broken_tension!r}: must be one of {', '.join(BROKEN_TENSION)}")
    return clean, d, int(steps)


def solve(p: dict, *, dmax: float, steps: int = 200, rotations: str = "free",
          broken_tension: str = "spring", broken_history: str = "reference",
          breakage_release: str = "instantaneous", release_substeps: int = 100) -> Curve:
    """Push disc 4 down from Delta = 0 to -dmax in `steps` equal steps; see the module docstring.

    p: the 14 model parameters (model.parameters.resolve).  Raises ConfigError (naming the key) on bad
    input and SolverError on a singular tangent or non-convergence."""
    return solve_releases(p, dmax=dmax, steps=steps, rotations=rotations, broken_tension=broken_tension,
                          broken_history=broken_history, releases=(breakage_release,),
                          release_substeps=release_substeps)[breakage_release]


def solve_releases(p: dict, *, dmax: float, steps: int = 200, rotations: str = "free",
                   broken_tension: str = "spring", broken_history: str = "reference",
                   releases=("instantaneous",), release_substeps: int = 100) -> dict:
    """`solve` under each breakage release of `releases`: {release: Curve}, each the Curve of its own
    `solve` call, value for value.  The path up to breakage does not depend on the release, and is
    computed once; from the breakage on, each release continues from the same located state."""
    p, dmax, steps = check_inputs(p, dmax, steps, rotations, broken_tension)
    if broken_history not in BROKEN_HISTORY:
        raise ConfigError(f"broken_history = {broken_history!r}: must be one of {', '.join(BROKEN_HISTORY)}")
    releases = tuple(dict.fromkeys(releases))
    for how in releases:
        check_release(how, release_substeps)
    asm = Assembly(p, rotations, broken_tension)
    st0 = zero_state(asm.nq)
    points = [st0]
    kinds = ["step"]
    q_prev = None
    grid = -dmax * np.arange(steps + 1) / steps
    for k in range(1, steps + 1):
        asm.step = k
        D1 = float(grid[k])
        st1 = equilibrate_robust(asm, st0, D1, _guess(st0, q_prev, D1), st0.broken)
        if not st0.broken and asm.any_met(st1):
            stb, gb, labels = locate(asm, st0, st1)
            return {how: _after_breakage(asm, grid, k, points, kinds, stb, gb, labels, broken_history, how,
                                         release_substeps) for how in releases}
        q_prev = (st0.Delta, st0.q)
        points.append(st1)
        kinds.append("step")
        st0 = st1
    return {how: _curve(asm, list(points), list(kinds), None, broken_history) for how in releases}


def _guess(st0, q_prev, D1):
    """The start of Newton at D1: extrapolated along the last step, or the last state."""
    if q_prev is not None and st0.Delta != q_prev[0]:
        return st0.q + (st0.q - q_prev[1]) * (D1 - st0.Delta) / (st0.Delta - q_prev[0])
    return st0.q.copy()


def _after_breakage(asm, grid, k, points, kinds, stb, gb, labels, broken_history, breakage_release,
                    release_substeps):
    """The rest of the push from the breakage located in step k (state stb, criteria gb, labels) under
    one release: points and kinds up to breakage are not changed (each release extends its own copy)."""
    asm.step = k
    D1 = float(grid[k])
    points, kinds = list(points), list(kinds)
    met = [labels[i] for i in np.argsort(-gb) if gb[i] >= -1e-9]
    j = int(np.flatnonzero(gb >= gb.max() - 1e-9)[0])  # ties (4-3 / 4-2 by symmetry): first
    # switch the bonds to the post-breakage laws at the same Delta (broken_history: springs from
    # the reference configuration, s^p = w^p = 0, or unstretched at breakage)
    base = State(stb.Delta, stb.q, stb.g, stb.f, stb.sp.copy(), stb.wp.copy(), True,
                 stb.sliding, stb.rolling, stb.open, stb.capped_lateral)
    for i in BONDS:
        fresh = broken_history == "breakage"
        base.sp[i] = stb.g[i, 1] if fresh else 0.0
        base.wp[i] = stb.g[i, 2] if fresh else 0.0
    sta, d_drop = release(asm, base, stb.Delta, stb.q, breakage_release, release_substeps)
    points += [stb, sta]
    kinds += ["before", "after"]
    breakage = {"Delta_b": -stb.Delta, "F_b": stb.F, "F_after": sta.F,
                "criterion": labels[j][1], "contact": labels[j][0],
                "met": [f"{c}:{crit}" for c, crit in dict.fromkeys(met)],
                "step": k, "index_before": len(points) - 2, "index_after": len(points) - 1,
                "sliding_after": [CONTACT_NAMES[i] for i in range(NC) if sta.sliding[i]],
                "rolling_after": [CONTACT_NAMES[i] for i in range(NC) if sta.rolling[i]],
                "open_after": [CONTACT_NAMES[i] for i in range(NC) if sta.open[i]],
                "release": breakage_release, "_D_drop": d_drop,
                # the end state against every law and cap (one step: also the flow rule of the step)
                "law_check": violations(asm, base, sta, one_step=breakage_release == "instantaneous")}
    q_prev = None
    st0 = sta
    if D1 != stb.Delta:
        st1 = equilibrate_robust(asm, st0, D1, st0.q, True)
        q_prev = (st0.Delta, st0.q)
        points.append(st1)
        kinds.append("step")
        st0 = st1
    for k2 in range(k + 1, len(grid)):
        asm.step = k2
        D1 = float(grid[k2])
        st1 = equilibrate_robust(asm, st0, D1, _guess(st0, q_prev, D1), st0.broken)
        q_prev = (st0.Delta, st0.q)
        points.append(st1)
        kinds.append("step")
        st0 = st1
    return _curve(asm, points, kinds, breakage, broken_history)


def _curve(asm, points, kinds, breakage, broken_history):
    n = len(points)
    W = np.zeros(n)
    E = np.array([asm.energy(s) for s in points])
    Dfr = np.zeros(n)
    Erel = np.zeros(n)
    imb = np.zeros(n)
    for i in range(1, n):
        s0, s1 = points[i - 1], points[i]
        if kinds[i] == "after":  # the drop at fixed Delta_b: no external work
            W[i] = W[i - 1]
            d_drop = breakage.pop("_D_drop")  # friction work of the release (grainbreak.solve.release)
            Dfr[i] = Dfr[i - 1] + d_drop
            Erel[i] = Erel[i - 1] + (E[i - 1] - E[i] - d_drop)
            breakage.update(E_before=float(E[i - 1]), E_after=float(E[i]), D_drop=d_drop,
                            E_released=float(E[i - 1] - E[i] - d_drop))
        else:
            W[i] = W[i - 1] + 0.5 * (s0.F + s1.F) * (s0.Delta - s1.Delta)
            Dfr[i] = Dfr[i - 1] + float(np.sum(0.5 * (s0.f[:, 1] + s1.f[:, 1]) * (s1.sp - s0.sp)
                                               + 0.5 * (s0.f[:, 2] + s1.f[:, 2]) * (s1.wp - s0.wp)))
            Erel[i] = Erel[i - 1]
        imb[i] = (W[i] - W[i - 1]) - (E[i] - E[i - 1]) - (Dfr[i] - Dfr[i - 1]) - (Erel[i] - Erel[i - 1])
    broken = np.array([[s.broken and CONTACTS[c].kind == "bond" for c in range(NC)] for s in points])
    notes = []
    if asm.broken_tension == "none":
        notes.append("broken_tension='none' applies to the broken bonds only; contacts with disc 1 follow (14)")
    return Curve(
        rotations=asm.rotations, broken_tension=asm.broken_tension, broken_history=broken_history,
        params=dict(asm.p),
        q_names=asm.q_names, contacts=CONTACT_NAMES,
        Delta_push=np.array([-s.Delta for s in points]),
        F=np.array([s.F for s in points]),
        q=np.array([s.q / asm.scale for s in points]),
        forces=np.array([s.f for s in points]),
        broken=broken,
        sliding=np.array([s.sliding for s in points]),
        rolling=np.array([s.rolling for s in points]),
        open=np.array([s.open for s in points]),
        capped_lateral=np.array([s.capped_lateral for s in points]),
        residual=np.array([s.residual for s in points]),
        W_ext=W, E_stored=E, D_friction=Dfr, E_released=Erel, imbalance=imb,
        iterations=np.array([s.iterations for s in points]),
        tangent_cond=np.array([s.cond for s in points]),
        breakage=breakage, notes=notes,
    )
