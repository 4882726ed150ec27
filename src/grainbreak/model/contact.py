"""Contact kinematics (19)-(22), contact laws (13)-(18) and the breakage criteria.

All functions are plain arithmetic, so they take floats, numpy arrays or sympy symbols alike: the
sympy derivation and the numerical code use the very same lines.  The caps (lateral_force,
capped_shear, capped_moment) are numeric only; given floats (the incremental solver calls them once
per contact and Newton iteration) they take the scalar path, which returns what numpy's minimum,
maximum and clip return for the same floats, bit for bit, signed zeros, infinities and NaN included
(tests/test_contact_laws.py), without numpy's per-call overhead for a scalar.

Signs: the relative normal displacement (20) is positive in *separation* (n points from b towards
the contact, i.e. towards a), so a normal force F^n = k (du)^n is positive in tension and negative
in compression; C_N (tensile strength) is reached when F^n = +C_N.  Shear: (du)^s = du_i t_i with
t = (n_y, -n_x).  Rotations counter-clockwise positive; (du)^s includes R (omega_a + omega_b) (19).
"""

from __future__ import annotations

import numpy as np

from .geometry import tangent

__all__ = ["relative_displacement", "normal_shear", "relative_rotation", "spring_forces", "spring_energy",
           "lateral_compression", "lateral_force", "capped_shear", "capped_moment", "criteria_met"]


def relative_displacement(ua, ub, omega_a, omega_b, n, R):
    """(19): du_i = u_i^a - u_i^b + e_ij3 n_j R (omega_a + omega_b); returns (du_x, du_y)."""
    rot = R * (omega_a + omega_b)
    return (ua[0] - ub[0] + n[1] * rot, ua[1] - ub[1] - n[0] * rot)


def normal_shear(ua, ub, omega_a, omega_b, n, R):
    """(20)-(21): ((du)^n, (du)^s) of disc a relative to disc b."""
    du = relative_displacement(ua, ub, omega_a, omega_b, n, R)
    t = tangent(n)
    return (du[0] * n[0] + du[1] * n[1], du[0] * t[0] + du[1] * t[1])


def relative_rotation(omega_a, omega_b):
    """(22): Delta omega = omega_a - omega_b."""
    return omega_a - omega_b


def spring_forces(du_n, du_s, dw, kn, ks, km, R):
    """Linear springs: F^n = kn (du)^n (13)/(14), F^s = ks (du)^s (13)/(15), M = km R^2 dw (16)/(17)."""
    return kn * du_n, ks * du_s, km * R**2 * dw


def spring_energy(du_n, du_s, dw, kn, ks, km, R):
    """Free energy stored in one contact's linear springs: the potential of spring_forces."""
    return kn * du_n**2 / 2 + ks * du_s**2 / 2 + km * R**2 * dw**2 / 2


def lateral_compression(du_n):
    """(du)^L of (18): the lateral spring is compressed when the lower disc moves outwards."""
    return -du_n


# np.float64 is a float too: the scalar paths below take Python floats and numpy's float64 alike
def _minimum(a, b):
    """np.minimum(a, b): a NaN a or b is returned; of two equal values (+-0), b."""
    if isinstance(a, float) and isinstance(b, float):
        return a if (a < b or a != a) else b
    return np.minimum(a, b)


def _maximum(a, b):
    """np.maximum(a, b): a NaN a or b is returned; of two equal values (+-0), b."""
    if isinstance(a, float) and isinstance(b, float):
        return a if (a > b or a != a) else b
    return np.maximum(a, b)


def _clip(x, lo, hi):
    """np.clip(x, lo, hi) on scalars: a NaN lo, else a NaN hi, else a NaN x is returned; x is kept where it
    equals a bound."""
    if isinstance(x, float) and isinstance(lo, float) and isinstance(hi, float):
        if lo != lo:
            return lo
        if hi != hi:
            return hi
        if x != x:
            return x
        t = lo if lo > x else x
        return hi if hi < t else t
    return np.clip(x, lo, hi)


def lateral_force(du_L, kL, cap):
    """(18): F^L = kL (du)^L below the cap R mu^L sigma^L, the cap above (numeric use)."""
    return _minimum(kL * du_L, cap)


def capped_shear(Fs_trial, Fn, mu_s):
    """(15) with the sign made explicit: |F^s| <= mu^s * max(-F^n, 0) (friction needs compression)."""
    limit = mu_s * _maximum(-Fn, 0.0)
    return _clip(Fs_trial, -limit, limit)


def capped_moment(M_trial, Fn, mu_m, R):
    """(17) with the sign made explicit: |M| <= mu^m R max(-F^n, 0)."""
    limit = mu_m * R * _maximum(-Fn, 0.0)
    return _clip(M_trial, -limit, limit)


def criteria_met(Fn, Fs, M, C_N, C_S, M_C):
    """Breakage criteria of Sec. 2.2: tension F^n >= C_N, shear |F^s| >= C_S, moment |M| >= M_C."""
    return {"tension": Fn >= C_N, "shear": abs(Fs) >= C_S, "moment": abs(M) >= M_C}
