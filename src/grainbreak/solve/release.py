"""How the force the bonds carried is released at breakage (config `solver.breakage_release`).

At Delta_b the three bonds switch from the k1 springs (13), (16) to the frictional laws (14), (15),
(17) and the assembly is re-equilibrated at the same Delta.  Where a friction or rolling cap is
active after the switch, the laws are rate-independent but path-dependent, so the state after
breakage depends on how the out-of-balance force is redistributed -- a question the paper does not
answer (it takes the energy balance (38)-(43) instead).  Two named answers:

* "instantaneous": one implicit (backward-Euler) step of the return mapping from the history at
  breakage to the re-equilibrated state.  Its end state satisfies every law and cap with the plastic
  slip / rotation of the whole release booked in that one step (a contact slips only if it ends at
  its cap, in the direction of its force).
* "gradual": the out-of-balance force r_post(q_b) of the post-breakage laws at the breakage
  configuration q_b (history h_b, not committed) is held by a fictitious load that is released in
  `substeps` equal steps, L_j = (1 - j/n) (-r_post(q_b)); each step is one implicit return-mapping
  step from the previous one's history.  substeps = 1 is "instantaneous"; n -> infinity is the
  quasi-static release, in which contacts may slip or roll and then stick again along the way.

Both end states are equilibria of the same laws; they differ only where a cap is active during
the release (elsewhere the response is linear and path-independent, and the two are the same).
"""

from __future__ import annotations

import numpy as np

from ..core.errors import ConfigError
from ..model import contact as cl
from ..model.choices import BREAKAGE_RELEASE
from ..model.geometry import CONTACT_NAMES, CONTACTS
from ..model.stiffness import STIFFNESS
from .laws import frictional
from .newton import equilibrate_robust

__all__ = ["BREAKAGE_RELEASE", "check_release", "release", "Loaded", "violations"]

REL = 1e-9  # relative tolerance of the law checks (the solver converges to 1e-12 of the force scale)


def check_release(how, substeps):
    """The release choice and its substeps, checked (ConfigError naming the key)."""
    if how not in BREAKAGE_RELEASE:
        raise ConfigError(f"breakage_release = {how!r}: must be one of {', '.join(BREAKAGE_RELEASE)}")
    if isinstance(substeps, bool) or not isinstance(substeps, (int, np.integer)) or substeps < 1:
        raise ConfigError(f"release_substeps = {substeps!r}: must be an integer >= 1")
    return how, int(substeps)


class Loaded:
    """The assembly with a fixed fictitious load added to its equilibrium residual (rows are forces,
    like the residual's); everything else is the assembly's."""

    def __init__(self, asm, load):
        self.asm = asm
        self.load = load

    def __getattr__(self, name):
        return getattr(self.asm, name)

    def evaluate(self, q, Delta, base, broken):
        st, r, K, K_el = self.asm.evaluate(q, Delta, base, broken)
        r = r + self.load
        f = st.f
        scale = max(np.max(np.abs(f[:, :2])), np.max(np.abs(f[:, 2])) / self.asm.p["R"], abs(st.F),
                    float(np.max(np.abs(self.load))))
        rmax = float(np.max(np.abs(r)))
        st.residual = rmax / scale if scale > 0 else (0.0 if rmax == 0.0 else float("inf"))
        return st, r, K, K_el


def _dissipation(s0, s1):
    """Friction work of one step (trapezoidal rule on the forces, as the solver's load steps)."""
    return float(np.sum(0.5 * (s0.f[:, 1] + s1.f[:, 1]) * (s1.sp - s0.sp)
                        + 0.5 * (s0.f[:, 2] + s1.f[:, 2]) * (s1.wp - s0.wp)))


def release(asm, base, Delta, q, how="instantaneous", substeps=1):
    """The state after breakage at fixed Delta from the switched state `base` (post-breakage laws,
    history at breakage) at unknowns q.  Returns (state, D_drop): D_drop is the friction work of the
    slip during the release (instantaneous: counted with the final forces, as the solver always did;
    gradual: summed over the substeps)."""
    how, substeps = check_release(how, substeps)
    if how == "instantaneous" or substeps == 1:
        st = equilibrate_robust(asm, base, Delta, q, True)
        d = float(np.sum(st.f[:, 1] * (st.sp - base.sp) + st.f[:, 2] * (st.wp - base.wp)))
        return st, d
    st0, r0, _, _ = asm.evaluate(q, Delta, base, True)  # out of balance at q_b (history not committed)
    load = -r0
    cur, guess, d = base, q.copy(), 0.0
    prev = st0
    prev.sp, prev.wp = base.sp.copy(), base.wp.copy()
    for j in range(1, substeps + 1):
        st = equilibrate_robust(Loaded(asm, (1.0 - j / substeps) * load), cur, Delta, guess, True)
        d += _dissipation(prev, st)
        cur = prev = st
        guess = st.q.copy()
    return st, d


def violations(asm, base, st, one_step=True):
    """Every contact of state st (after breakage) checked against its law and cap, and the assembly
    against equilibrium; with one_step, also the flow rule of one step from `base` (the history at
    breakage): a contact whose plastic slip (rotation) changed over the step must end at its cap,
    with the force in the direction of the slip.  A list of one-line findings (empty: all satisfied)."""
    p, R = asm.p, asm.p["R"]
    out = []
    r = np.einsum("cij,ci->j", asm.B, st.f)  # the residual of st's own forces
    fscale = max(float(np.max(np.abs(st.f[:, :2]))), abs(st.F))
    if float(np.max(np.abs(r))) > 1e-8 * fscale:
        out.append(f"equilibrium: max |residual| = {float(np.max(np.abs(r))):.3g} N")
    for i, c in enumerate(CONTACTS):
        name, (du_n, du_s, dw), (Fn, Fs, M) = CONTACT_NAMES[i], st.g[i], st.f[i]
        if c.kind == "lateral":
            comp = cl.lateral_compression(du_n)
            FL = float(cl.lateral_force(max(comp, 0.0), p["kL"], R * p["muL_sigmaL"])) if comp > 0 else 0.0
            if abs(-Fn - FL) > REL * max(fscale, 1e-300):
                out.append(f"{name}: F^L = {-Fn:.6g} N, law (18) gives {FL:.6g} N")
            continue
        if not frictional(c.kind, True):
            continue
        kn, ks, km = (p[k] for k in STIFFNESS[(c.kind, "post")])
        kr = km * R**2
        none = c.kind == "bond" and asm.broken_tension == "none" and du_n > 0
        if abs(Fn - (0.0 if none else kn * du_n)) > REL * fscale:
            out.append(f"{name}: F^n = {Fn:.6g} N is not k2n (du)^n (14)")
        cap_s, cap_m = p["mu_s"] * max(-Fn, 0.0), p["mu_m"] * R * max(-Fn, 0.0)
        if abs(Fs) > cap_s + REL * fscale:
            out.append(f"{name}: |F^s| = {abs(Fs):.6g} N above the cap mu^s |F^n| = {cap_s:.6g} N (15)")
        if abs(M) > cap_m + REL * fscale * R:
            out.append(f"{name}: |M| = {abs(M):.6g} N m above the cap mu^m R |F^n| = {cap_m:.6g} N m (17)")
        if abs(Fs - ks * (du_s - st.sp[i])) > REL * fscale or abs(M - kr * (dw - st.wp[i])) > REL * fscale * R:
            out.append(f"{name}: forces are not the springs' on the elastic part (history s^p, w^p)")
        if not one_step:
            continue
        for what, d, F, cap, unit, eq in (("slip", st.sp[i] - base.sp[i], Fs, cap_s, "N", "(15)"),
                                          ("rolling", st.wp[i] - base.wp[i], M / R, cap_m / R, "N", "(17)")):
            if abs(d) <= REL * (abs(du_s) + abs(dw) * R + 1e-300):
                continue
            if abs(F) < cap * (1 - REL) - REL * fscale or F * d < 0:
                out.append(f"{name}: {what} {d:+.3g} booked in the step but the contact ends below its cap "
                           f"or against the slip ({'|F^s|' if what == 'slip' else '|M|/R'} = {abs(F):.6g} {unit}, "
                           f"cap {cap:.6g} {unit}) {eq}")
    return out
