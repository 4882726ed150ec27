"""The breakage criteria of Sec. 2.2 along the loading direction: one rule, for floats, mpmath
numbers (grainbreak.verify.precision) and numpy arrays (the vectorized closed form) alike.

The derivation gives, per criterion, the signed Delta at which its formula is met (Delta < 0 when
disc 4 is pushed down).  ROOTS says which signs of that Delta are crossings: the tension criterion
F^n = +C_N has one root, the shear criterion |F^s| = C_S two (F^s = +C_S and -C_S).  A criterion is
reachable if one of its roots is negative; its breakage push is the smallest such |root|; the
governing criterion is the first met (ties: the first in ROOTS, i.e. tension before shear).  The
moment criterion cannot be reached under the paper's kinematics (no relative rotation, (23)).
"""

from __future__ import annotations

import numpy as np

__all__ = ["ROOTS", "CODES", "reachability", "governing", "governing_vector"]

#: criterion -> the signs s for which s * Delta_met is a crossing along the loading
ROOTS = {"tension": (1,), "shear": (1, -1)}
#: criterion -> integer code of the vectorized results (-1: none reachable)
CODES = {name: k for k, name in enumerate(ROOTS)}
UNREACHABLE = {
    "tension": ("the 3-2 contact closes (compression) under loading: K1e > 0",
                "the 3-2 contact keeps zero normal displacement under loading: K1e = 0"),
    "shear": ("the 4-3 shear displacement stays zero", "the 4-3 shear displacement stays zero"),
}
MOMENT = "no relative rotation before breakage in the paper's kinematics (omega = 0, (23))"


def reachability(D_met, defined):
    """The criteria along the loading direction.  D_met: {'tension': D, 'shear': D}, the signed Delta at
    which each formula is met; defined(D) is False where the formula is undefined (a division by zero)."""
    crit = {}
    for name, D in D_met.items():
        pushes = [-(s * D) for s in ROOTS[name] if defined(D) and s * D < 0]
        if pushes:
            crit[name] = {"reachable": True, "Delta_b": min(pushes), "reason": ""}
        else:
            crit[name] = {"reachable": False, "Delta_b": None, "reason": UNREACHABLE[name][0 if defined(D) else 1]}
    crit["moment"] = {"reachable": False, "Delta_b": None, "reason": MOMENT}
    return crit


def governing(out, k_pre):
    """The governing criterion of out.criteria (the first met) into out (a closedform.Breakage); its
    Delta_b, or None (status 'unreachable') when no criterion is met along the loading."""
    crit = out.criteria
    reachable = {k: v["Delta_b"] for k, v in crit.items() if v["reachable"]}
    if not reachable:
        out.status = "unreachable"
        return None
    criterion = min(reachable, key=reachable.get)
    Db = reachable[criterion]
    out.criterion, out.Delta_b, out.F_b = criterion, Db, k_pre * Db
    for other in reachable:
        if other != criterion:
            crit[other]["reason"] = f"met after the {criterion} criterion"
    return Db


def governing_vector(D_met):
    """The same rule on arrays: D_met {'tension': array, 'shear': array} -> (Delta_b, code) with code
    CODES[criterion] or -1 where none is reachable (then Delta_b = inf: an explicit status, not a NaN)."""
    best, code = None, None
    for name, D in D_met.items():
        push = np.full(np.shape(D), np.inf)
        for s in ROOTS[name]:
            r = s * D
            push = np.where(np.isfinite(r) & (r < 0), np.minimum(push, -r), push)
        if best is None:
            best, code = push, np.where(np.isfinite(push), CODES[name], -1)
        else:
            code = np.where(push < best, CODES[name], code)
            best = np.minimum(best, push)
    return best, code.astype(np.int8)
