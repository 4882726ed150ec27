"""The closed-form solution (elastic stage, breakage point, energy-balance step) evaluated with the
numerical code generated from the derivation -- or from the paper's printed formulas.

No formula is written here: every number comes from a generated function (codegen).  What lives
here is the logic that the formulas leave to the reader: which criteria are reachable along the
loading direction, which governs, whether theta_b is real, and whether the linear closed form is
valid up to breakage (caps not reached, contacts with disc 1 closed).

Reporting convention: `Delta_b`, `F_b`, `F_after` are magnitudes of the downward push and of the
compressive force (positive numbers); the derivation itself uses the signed Delta < 0.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from ..core.errors import NumericalError
from ..model.parameters import STIFFNESSES
from ..model.stiffness import contact_stiffness_names
from .criteria import governing, governing_vector, reachability

__all__ = ["Breakage", "call", "evaluate", "contact_states", "validity", "breakage", "breakage_point_vectorized",
           "elastic_vector", "reachability", "governing"]


@dataclass
class Breakage:
    equations: str
    K1e: float
    K2e: float
    k_pre: float
    criterion: str | None
    Delta_b: float | None
    F_b: float | None
    theta_b: float | None
    F_after: float | None
    status: str = "ok"
    criteria: dict = field(default_factory=dict)
    theta_status: str = "ok"
    contacts: dict = field(default_factory=dict)
    validity: list = field(default_factory=list)
    choices: dict = field(default_factory=dict)

    def to_dict(self):
        return asdict(self)


def call(mod, name, p):
    """One generated function at p; a division by zero gives +-inf or nan (judged by the caller),
    never a warning or an exception."""
    f, args = mod.FUNCTIONS[name]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        try:
            return float(f(*[np.float64(p[a]) for a in args]))
        except ZeroDivisionError:
            return float("nan")


def _finite(x, what):
    if not math.isfinite(x):
        raise NumericalError(f"{what} is not finite ({x!r}): the system is singular for these parameters")
    return x


def evaluate(mod, p: dict, choices: dict, equations: str = "derived") -> Breakage:
    """Breakage point of parameter set p with the functions of generated module `mod`.

    mod exposes K1e, K2e, k_pre, Delta_b_tension, Delta_b_shear and the energy-balance functions
    (theta_rad__*, theta_quad_*__*, F_after0__*, F_after_theta__*) under the derivation's names.
    """
    # Every function is homogeneous in the stiffnesses: evaluate at stiffnesses / k2s (no overflow or
    # underflow for any stiffness level) and scale the dimensioned results back.
    scale = p["k2s"]
    p_dim = p
    p = {**p, **{k: p[k] / scale for k in STIFFNESSES if k in p}}
    K1e = _finite(call(mod, "K1e", p), "K1e")
    K2e = _finite(call(mod, "K2e", p), "K2e")
    p = {**p, "K1e": K1e, "K2e": K2e}  # printed forms are written in terms of K1e, K2e
    k_pre = _finite(call(mod, "k_pre", p), "F/Delta") * scale
    crit = reachability({n: call(mod, f"Delta_b_{n}", p) / scale for n in ("tension", "shear")}, math.isfinite)
    key = f"{choices['theta_b_energy']}__{choices['broken_contact_tension']}"
    out = Breakage(equations, K1e, K2e, k_pre, None, None, None, None, None, criteria=crit, choices=dict(choices))
    Db = governing(out, k_pre)
    if Db is None:
        return out
    # --- energy balance (38)-(41) --------------------------------------------------------
    if f"theta_quad_a__{key}" in mod.FUNCTIONS:
        a = call(mod, f"theta_quad_a__{key}", p)
        b = call(mod, f"theta_quad_b__{key}", p) * (-Db)
        c = call(mod, f"theta_quad_c__{key}", p) * Db**2
        disc = b * b - 4 * a * c
        if not math.isfinite(disc):
            raise NumericalError(f"theta_b quadratic is not finite (a={a!r}, b={b!r}, c={c!r})")
        if disc < 0:
            out.theta_status = "imaginary: psi_after(theta) never reaches psi_before"
        else:
            # the cancellation-free pair of roots: q = -(b + sign(b) sqrt(disc)) / 2, roots q/a and c/q
            q = -(b + math.copysign(math.sqrt(disc), b)) / 2
            pair = (q / a, c / q) if q != 0 else (0.0, 0.0)
            roots = sorted(r for r in pair if r >= 0)
            if roots:
                out.theta_b = roots[0]
            else:
                out.theta_status = "no root in the stated sense (disc 3 counter-clockwise)"
    else:  # printed equation set: theta_b^2 / Delta_b^2 as printed in (41)
        rad = call(mod, f"theta_rad__{key}", p)
        if rad < 0:
            out.theta_status = "imaginary: the radicand of (41) is negative"
        else:
            out.theta_b = math.sqrt(rad) * Db
    f0 = call(mod, f"F_after0__{key}", p) * scale
    f1 = call(mod, f"F_after_theta__{key}", p) * scale if f"F_after_theta__{key}" in mod.FUNCTIONS else 0.0
    if f1 != 0.0 and out.theta_b is None:
        out.F_after = None
    else:
        out.F_after = f0 * Db - f1 * p_dim["R"] * (out.theta_b or 0.0)
    if out.theta_b is None:
        out.status = "imaginary"
    return out


def contact_states(mod, p: dict, Delta_b: float):
    """Relative displacements and linear-spring forces of every contact just before breakage.

    Needs the per-contact ratios r{n,s}_{ab} of the derivation (derived equation set only)."""
    states = {}
    D = -Delta_b
    for name, (kn, ks) in contact_stiffness_names().items():
        tag = name.replace("-", "")
        du_n = call(mod, f"rn_{tag}", p) * D
        du_s = call(mod, f"rs_{tag}", p) * D
        states[name] = {"du_n": du_n, "du_s": du_s, "Fn": p[kn] * du_n, "Fs": (p[ks] * du_s) if ks else 0.0}
    return states


def validity(states: dict, p: dict, result: Breakage):
    """Is the linear closed form valid up to breakage? Caps (15), (17), (18) and contact opening."""
    notes = []
    for name in ("3-1", "2-1"):
        s = states[name]
        if s["Fn"] > 0:
            notes.append(f"contact {name} opens before breakage (F^n = {s['Fn']:.4g} N > 0)")
        elif abs(s["Fs"]) > p["mu_s"] * -s["Fn"]:
            notes.append(f"contact {name} slides before breakage: |F^s| = {abs(s['Fs']):.4g} N > "
                         f"mu^s |F^n| = {p['mu_s'] * -s['Fn']:.4g} N (15)")
    for name in ("5-3", "6-2"):
        FL = -states[name]["Fn"]
        cap = p["R"] * p["muL_sigmaL"]
        if FL < 0:
            notes.append(f"lateral spring {name} would pull (F^L = {FL:.4g} N < 0)")
        elif FL > cap:
            notes.append(f"lateral cap reached before breakage: F^L = {FL:.4g} N > R mu^L sigma^L = {cap:.4g} N (18)")
    if result.theta_b is not None:
        # after breakage, (17) caps the 4-3 moment k2m R^2 |2 theta| at mu^m R |F^n| (k2n springs)
        Fn = p["k2n"] / p["k1n"] * states["4-3"]["Fn"]
        M = p["k2m"] * p["R"] ** 2 * 2 * result.theta_b
        cap = p["mu_m"] * p["R"] * max(-Fn, 0.0)
        if M > cap:
            notes.append(f"after breakage the 4-3 moment k2m R^2 (2 theta_b) = {M:.4g} N*m exceeds the cap "
                         f"mu^m R |F^n| = {cap:.4g} N*m of (17): the energy-balance rotation violates the cap")
    return notes


def breakage(mod, p, choices, equations="derived", with_contacts=True) -> Breakage:
    """evaluate(); then, with_contacts and a breakage point found by a module with contact functions (the derived
    one), the contact states just before breakage and the validity of the closed form (caps (15), (17), (18),
    contact opening)."""
    res = evaluate(mod, p, choices, equations)
    if with_contacts and res.Delta_b is not None and "rn_43" in mod.FUNCTIONS:
        res.contacts = contact_states(mod, p, res.Delta_b)
        res.validity = validity(res.contacts, p, res)
    return res


def breakage_point_vectorized(mod, P: dict, chunk: int = 16384):
    """Breakage point of many parameter sets at once (numpy arrays of equal length in P).

    Returns (Delta_b, F_b, criterion) with criterion 0 = tension, 1 = shear, -1 = unreachable (then
    Delta_b = F_b = inf, an explicit status, not a NaN).  Uses the generated group function
    `breakage_point` (shared subexpressions) over cache-sized chunks."""
    f, args, members = mod.GROUPS["breakage_point"]
    n = len(next(iter(P.values())))
    Db, Fb, crit = np.empty(n), np.empty(n), np.empty(n, dtype=np.int8)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for s in range(0, n, chunk):
            sl = slice(s, s + chunk)
            Dt, Ds, k = f(*[P[a][sl] for a in args])
            d, code = governing_vector({"tension": Dt, "shear": Ds})
            Db[sl] = d
            Fb[sl] = np.where(np.isfinite(d), k * d, np.inf)
            crit[sl] = code
    return Db, Fb, crit


def elastic_vector(mod, P):
    """K1e, K2e, k_pre and Delta_b (governing criterion; NaN where none is reachable) for arrays of
    parameters P, each from its own generated function."""
    def f(name):
        fn, args = mod.FUNCTIONS[name]
        return fn(*[P[a] for a in args])

    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        K1e, K2e, kp = f("K1e"), f("K2e"), f("k_pre")
        Db, _ = governing_vector({"tension": f("Delta_b_tension"), "shear": f("Delta_b_shear")})
        Db = np.where(np.isfinite(Db), Db, np.nan)
    return {"K1e": K1e, "K2e": K2e, "k_pre": kp, "Delta_b": Db}
