"""High-precision reference for the closed form: the SAME derived equations, evaluated in mpmath.

The mpmath module is generated from the derivation artefact by grainbreak.symbolic.codegen
(generate_mp) and found or made by grainbreak.generated (mp_module / load_module).

`reference_breakage(p, choices, mod)` follows closedform.evaluate in mpmath at mp.dps = 50 and returns
a closedform.Breakage whose numbers are mpmath.mpf: the criteria reachable along the loading direction
and the governing one come from the same grainbreak.solve.criteria; the roots of the theta_b
quadratic and F_after are mirrored here, because closedform.evaluate's `call` converts every argument
to numpy.float64 and every result to float and it uses math.sqrt.  The mirror is tested against it
at float level (tests/test_precision.py).
"""

from __future__ import annotations

import mpmath

from ..solve.closedform import Breakage
from ..solve.criteria import governing, reachability

__all__ = ["DPS", "reference_breakage"]

DPS = 50


def _call(mod, name, p):
    f, args = mod.FUNCTIONS[name]
    try:
        return f(*[mpmath.mpf(p[a]) for a in args])
    except ZeroDivisionError:
        return None  # the exact value is infinite / undefined


def reference_breakage(p: dict, choices: dict, mod, dps: int = DPS) -> Breakage:
    """closedform.evaluate's breakage point, computed in mpmath at `dps` decimal digits.

    Numbers are mpmath.mpf (None where undefined).  status: 'ok', 'unreachable' (no criterion met
    along the loading direction), 'imaginary' (theta_b not real, or no root in the stated sense;
    see theta_status), 'singular' (K1e, K2e or k_pre undefined: zero determinant).  mod: the mpmath
    module of the derivation (grainbreak.generated: mp_module, or load_module of the pipeline's file)."""
    with mpmath.workdps(dps):
        K1e = _call(mod, "K1e", p)
        K2e = _call(mod, "K2e", p)
        out = Breakage("derived-mp", K1e, K2e, None, None, None, None, None, None, choices=dict(choices))
        if K1e is None or K2e is None:
            out.status = "singular"
            return out
        p = {**p, "K1e": K1e, "K2e": K2e}
        k_pre = _call(mod, "k_pre", p)
        out.k_pre = k_pre
        if k_pre is None:
            out.status = "singular"
            return out
        out.criteria = reachability({n: _call(mod, f"Delta_b_{n}", p) for n in ("tension", "shear")},
                                    lambda D: D is not None)
        Db = governing(out, k_pre)
        if Db is None:
            return out
        key = f"{choices['theta_b_energy']}__{choices['broken_contact_tension']}"
        if f"theta_quad_a__{key}" in mod.FUNCTIONS:
            a = _call(mod, f"theta_quad_a__{key}", p)
            b = _call(mod, f"theta_quad_b__{key}", p)
            c = _call(mod, f"theta_quad_c__{key}", p)
            if a is None or b is None or c is None or a == 0:
                out.theta_status = "singular: theta quadratic undefined"
            else:
                b, c = b * (-Db), c * Db**2
                disc = b * b - 4 * a * c
                if disc < 0:
                    out.theta_status = "imaginary: psi_after(theta) never reaches psi_before"
                else:
                    s = mpmath.sqrt(disc)
                    roots = sorted(r for r in ((-b - s) / (2 * a), (-b + s) / (2 * a)) if r >= 0)
                    if roots:
                        out.theta_b = roots[0]
                    else:
                        out.theta_status = "no root in the stated sense (disc 3 counter-clockwise)"
        else:
            rad = _call(mod, f"theta_rad__{key}", p)
            if rad is None:
                out.theta_status = "singular: radicand undefined"
            elif rad < 0:
                out.theta_status = "imaginary: the radicand of (41) is negative"
            else:
                out.theta_b = mpmath.sqrt(rad) * Db
        f0 = _call(mod, f"F_after0__{key}", p)
        f1 = _call(mod, f"F_after_theta__{key}", p) if f"F_after_theta__{key}" in mod.FUNCTIONS else mpmath.mpf(0)
        if f0 is None or f1 is None or (f1 != 0 and out.theta_b is None):
            out.F_after = None
        else:
            out.F_after = f0 * Db - f1 * mpmath.mpf(p["R"]) * (out.theta_b if out.theta_b is not None else 0)
        if out.theta_b is None:
            out.status = "imaginary"
        return out
