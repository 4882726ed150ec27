"""The contact laws as the solvers apply them: the one classification of every contact's state
(its mode) with its roundoff tolerance, shared by the incremental solver's return mapping and the
event-driven path.

Modes: a lateral contact is 'open' (no compression: nothing), 'el' (F^L = kL (du)^L) or 'cap' (the
cap R mu^L sigma^L of (18)); an intact bond is 'lin' (the k1 springs (13), (16)); a frictional
contact (a base contact, or a bond after breakage) is ('t', 0, 0) when open ((du)^n > 0) or
('c', s, m) when closed, with s, m = +-1 sliding / rolling in that direction, 0 sticking.  A trial
force counts as beyond its cap only past a roundoff tolerance TRIAL_TOL times the size of what
entered it (so that a sticking contact at the cap is not called sliding by one ulp).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..model import contact as cl

__all__ = ["TRIAL_TOL", "lateral_mode", "FrictionalTrial", "frictional_trial", "frictional"]

TRIAL_TOL = 1e-13


def frictional(kind: str, broken: bool) -> bool:
    """Does a contact of this kind follow (14), (15), (17) (friction caps)?"""
    return kind == "base" or (kind == "bond" and broken)


def lateral_mode(du_n, kL, cap) -> str:
    """'open', 'el' or 'cap' of a lateral contact at normal displacement du_n ((18))."""
    comp = cl.lateral_compression(du_n)
    if comp < 0:
        return "open"
    return "cap" if kL * comp >= cap else "el"


@dataclass
class FrictionalTrial:
    """The elastic predictor of a frictional contact and its classification."""

    Fn: float         # normal force (tension positive)
    dFn: float        # d F^n / d (du)^n
    open: bool        # (du)^n > 0
    s: int            # sliding direction (+-1) or 0 (sticking)
    m: int            # rolling direction (+-1) or 0
    Fs_tr: float      # trial shear force k2s ((du)^s - s^p)
    M_tr: float       # trial moment k2m R^2 (dw - w^p)

    @property
    def mode(self):
        return ("t", 0, 0) if self.open else ("c", self.s, self.m)


def frictional_trial(kn, ks, kr, g, sp0, wp0, mu_s, mu_m, R, no_tension) -> FrictionalTrial:
    """(14), (15), (17) at relative displacements g = (du_n, du_s, dw) with plastic slip sp0 and
    rotation wp0; kr = k2m R^2.  no_tension: a contact in tension carries nothing (broken bonds under
    broken_contact_tension = none)."""
    du_n, du_s, dw = g
    if no_tension and du_n > 0:
        Fn, dFn = 0.0, 0.0
    else:
        Fn, dFn = kn * du_n, kn
    lim_s = mu_s * max(-Fn, 0.0)
    Fs_tr = ks * (du_s - sp0)
    tol_s = TRIAL_TOL * ks * (abs(du_s) + abs(sp0) + abs(du_n))  # roundoff of the trial force
    s = int(math.copysign(1, Fs_tr)) if abs(Fs_tr) > lim_s + tol_s else 0
    M_tr = kr * (dw - wp0)
    lim_m = mu_m * R * max(-Fn, 0.0)
    tol_m = TRIAL_TOL * kr * (abs(dw) + abs(wp0) + abs(du_n) / R)
    m = int(math.copysign(1, M_tr)) if abs(M_tr) > lim_m + tol_m else 0
    return FrictionalTrial(Fn, dFn, bool(du_n > 0), s, m, Fs_tr, M_tr)
