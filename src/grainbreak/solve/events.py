"""Event-driven solver of the six-disc model: the same laws as the incremental solver,
followed exactly.

Between events the small-displacement response is linear in Delta: every contact law of
grainbreak.solve.assembly (the elastic predictor / return mapping of (13)-(18)) is piecewise linear,
so with the contact *modes* fixed (intact spring; frictional contact compressed or in tension, sticking or
sliding with a sign, sticking or rolling with a sign; lateral contact open, elastic or capped) each
contact force is an affine function f_c = D_c g_c + c_c of its relative displacements g_c, the
equilibrium sum_c B_c^T f_c = 0 is a linear system, and the path is q(Delta) = q_e + v (Delta - Delta_e)
with K v = -sum_c B_c^T D_c b_c.  D_c is the solver's consistent tangent for that mode (the same
entries as Assembly.law; grainbreak.solve.event_model), c_c the history part (-k2s s^p, -k2m R^2 w^p for sticking contacts, the cap
-R mu^L sigma^L of a capped lateral contact).

Events (each a root of a function linear in Delta along the segment): a bond criterion met (breakage,
as in the solver: all three bonds break together), a shear or moment cap reached (stick -> slide/roll),
a frictional contact opening or closing ((du)^n through 0: the caps mu max(-F^n, 0) kink there), a
lateral contact opening or closing, a lateral cap reached or left.  A slip reversing (slide -> stick)
can only happen at another event, since the slip rate is constant along a segment: at every event the
new modes are found by an active-set iteration (flip the most violated of: a contact at a boundary
moving to the wrong side, a sliding / rolling contact whose plastic slip rate opposes its force) until
the rates are consistent.

Breakage: the laws switch at Delta_b and the assembly is re-equilibrated at that Delta by a
semi-smooth Newton on the same affine laws (the modes re-derived by the solver's return mapping from
each iterate); if it does not settle (or its tangent is singular, e.g. both contacts of a disc rolling
with rotations free), `grainbreak.solve.newton.equilibrate_robust` is used instead -- the incremental
solver's own Newton, so the state after breakage is the solver's.

With `breakage_release` = "gradual" the release is the incremental solver's (grainbreak.solve.release,
`release_substeps` implicit steps of the same Newton), so both routes give the same state after
breakage under either choice.  `broken_history` as the solver's: "reference" (s^p = w^p = 0 at
breakage) or "breakage" (the broken bonds' tangential and rolling springs start unstretched there).

Reporting as the solver: Delta_push = -Delta >= 0, F = compressive force on disc 4 >= 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core.errors import SolverError
from ..model.geometry import BONDS, CONTACT_NAMES
from .event_model import KIND, NC, EventModel
from ..core.errors import ConfigError
from ..model.choices import BROKEN_HISTORY
from .incremental import check_inputs
from .kinematics import Q_NAMES
from .newton import COND_MAX, condition_number, equilibrate_robust
from .release import check_release, release
from .results import EventPath, State

__all__ = ["solve_events", "EventPath"]

TOL = 1e-10          # relative tolerance: a slack this close to 0 is "at the boundary"
MAX_EVENTS = 500
MAX_FLIPS = 60


@dataclass
class _Pt:
    Delta: float
    q: np.ndarray
    g: np.ndarray
    f: np.ndarray
    sp: np.ndarray
    wp: np.ndarray


class _Path:
    def __init__(self, model):
        self.m = model

    def forces(self, q, Delta, modes, sp, wp, broken):
        m = self.m
        g = np.einsum("cij,j->ci", m.B, q) + m.b * Delta
        f = np.empty((NC, 3))
        for i in range(NC):
            D, c = m.law(i, modes[i], sp[i], wp[i], broken)
            f[i] = D @ g[i] + c
        return g, f

    def rates(self, modes, pt, broken):
        """Rates per unit push (d/ds = -d/dDelta) for the given modes; None if K is singular."""
        m = self.m
        K, kb, rc, Ds, cs = m.system(modes, pt.sp, pt.wp, broken)
        try:
            if condition_number(K) > COND_MAX:
                return None
            v = np.linalg.solve(K, kb)          # dq/ds  (dq/dDelta = -K^-1 kb)
        except np.linalg.LinAlgError:
            return None
        gr = np.einsum("cij,j->ci", m.B, v) - m.b
        fr = np.einsum("cij,cj->ci", Ds, gr)
        return v, gr, fr

    def rate_modes(self, modes, pt, gr, broken, fscale):
        """Modes the return mapping gives an infinitesimal push beyond pt (rate form of trial_modes)."""
        m = self.m
        out = []
        tf = TOL * fscale
        for i in range(NC):
            mode = modes[i]
            kind = KIND[i]
            dn, dnr = pt.g[i, 0], gr[i, 0]
            if kind == "lateral":
                comp, compr = -dn, -dnr
                if abs(comp) * m.kref <= tf:
                    mode = ("el",) if compr > 0 else ("open",)
                elif comp < 0:
                    mode = ("open",)
                elif abs(m.kL * comp - m.cap) <= tf:
                    mode = ("cap",) if compr > 0 else ("el",)
                else:
                    mode = ("cap",) if m.kL * comp > m.cap else ("el",)
                out.append(mode)
                continue
            if not m.frictional(i, broken):
                out.append(("lin",))
                continue
            kn, ks, kr = m.k[i, "post"]
            if abs(dn) * m.kref <= tf:
                n = "c" if dnr < 0 else "t"
            else:
                n = "c" if dn < 0 else "t"
            if n == "t":
                out.append(("t", 0, 0))
                continue
            # shear: trial rate ks du_s' against the cap rate
            lim, limr = m.mus * kn * -dn, m.mus * kn * -dnr
            Fs = pt.f[i, 1] if mode[0] == "c" else 0.0
            ftr = ks * gr[i, 1]
            if abs(Fs) >= lim - tf:      # at the cap
                sg = math.copysign(1.0, Fs) if abs(Fs) > tf else math.copysign(1.0, ftr)
                s = int(sg) if sg * ftr > limr else 0
            else:
                s = 0
            R = m.R
            lim_m, limr_m = m.mum * R * kn * -dn, m.mum * R * kn * -dnr
            M = pt.f[i, 2] if mode[0] == "c" else 0.0
            mtr = kr * gr[i, 2]
            if abs(M) / R >= (lim_m - tf * R) / R:
                sg = math.copysign(1.0, M) if abs(M) > tf * R else math.copysign(1.0, mtr)
                mm = int(sg) if sg * mtr > limr_m else 0
            else:
                mm = 0
            out.append(("c", s, mm))
        return out

    def consistent_modes(self, modes, pt, broken, fscale):
        """Semi-smooth Newton on the rate problem (modes from the rate return mapping) until the
        modes repeat; then the active-set check below."""
        seen = []
        cur = list(modes)
        for _ in range(MAX_FLIPS):
            r = self.rates(cur, pt, broken)
            if r is None:
                break
            new = self.rate_modes(cur, pt, r[1], broken, fscale)
            if new == cur:
                return cur, r[0], r[1], r[2]
            if new in seen:
                break
            seen.append(cur)
            cur = new
        return self.flip_modes(modes, pt, broken, fscale)

    def flip_modes(self, modes, pt, broken, fscale):
        """Active-set iteration at point pt: flip the most violated boundary until the rates agree."""
        m = self.m
        modes = list(modes)
        seen = set()
        for _ in range(MAX_FLIPS):
            key = tuple(modes)
            seen.add(key)
            r = self.rates(modes, pt, broken)
            if r is None:
                return None
            v, gr, fr = r
            rscale = max(np.max(np.abs(fr[:, :2])), np.max(np.abs(fr[:, 2])) / m.R,
                         m.kref * np.max(np.abs(gr[:, 0])))
            worst, wval = None, 0.0
            for h0, h1, i, new, what in m.slacks(modes, pt.g, pt.f, gr, fr, broken):
                if new == "break":
                    continue
                if abs(h0) <= TOL * fscale and h1 < -TOL * rscale:
                    if h1 < wval:
                        worst, wval = (i, new), h1
            if worst is None:
                return modes, v, gr, fr
            i, new = worst
            modes[i] = new
            if tuple(modes) in seen:
                return None
        return None


def solve_events(p: dict, *, dmax: float, rotations: str = "free", broken_tension: str = "spring",
                 broken_history: str = "reference", breakage_release: str = "instantaneous",
                 release_substeps: int = 100) -> EventPath:
    """Follow the path Delta = 0 -> -dmax event by event; see the module docstring.

    Raises ConfigError (naming the key) on bad input, SolverError if the path cannot be
    continued (no consistent set of contact modes, or a mechanism)."""
    p, dmax, _ = check_inputs(p, dmax, 1, rotations, broken_tension)
    if broken_history not in BROKEN_HISTORY:
        raise ConfigError(f"broken_history = {broken_history!r}: must be one of {', '.join(BROKEN_HISTORY)}")
    release_how = check_release(breakage_release, release_substeps)
    model = EventModel(p, rotations, broken_tension)
    path = _Path(model)
    nq = model.nq
    R = model.R
    Dend = -dmax
    broken = False
    pt = _Pt(0.0, np.zeros(nq), np.zeros((NC, 3)), np.zeros((NC, 3)), np.zeros(NC), np.zeros(NC))
    modes = [("el",) if k == "lateral" else (("c", 0, 0) if k == "base" else ("lin",)) for k in KIND]
    pts = [pt]
    flags = [False]  # bonds broken at each point of pts
    events = [{"Delta_push": 0.0, "kind": "start", "contact": None}]
    breakage = None
    fscale = max(p["C_N"], p["C_S"], p["M_C"] / R)
    for _ in range(MAX_EVENTS):
        res = path.consistent_modes(modes, pt, broken, fscale)
        if res is None:
            res = _fallback(model, pt, modes, broken, dmax)
        modes, v, gr, fr = res
        # next event along the segment: smallest push s > 0 at which a slack reaches 0
        s_rem = pt.Delta - Dend
        s_ev, hits = s_rem, []
        fs = max(fscale, np.max(np.abs(pt.f[:, :2])), np.max(np.abs(pt.f[:, 2])) / R)
        cands = []
        for h0, h1, i, new, what in model.slacks(modes, pt.g, pt.f, gr, fr, broken):
            if h1 < 0 and h0 > TOL * fs:
                cands.append((h0 / -h1, i, new, what))
        if cands:
            s_min = min(c[0] for c in cands)
            if s_min < s_rem:
                s_ev = s_min
                hits = [c for c in cands if c[0] <= s_min * (1 + 1e-9)]
        Delta = pt.Delta - s_ev
        if not hits:
            Delta = Dend
        q = pt.q + v * (pt.Delta - Delta)
        g, f = path.forces(q, Delta, modes, pt.sp, pt.wp, broken)
        sp, wp = model.history(modes, g, f, pt.sp, pt.wp, broken)
        pt = _Pt(Delta, q, g, f, sp, wp)
        pts.append(pt)
        flags.append(broken)
        if not hits:
            events.append({"Delta_push": -Delta, "kind": "end", "contact": None})
            break
        brk = [h for h in hits if h[2] == "break"]
        if brk and not broken:
            crit = brk[0][3]
            contact = CONTACT_NAMES[brk[0][1]]
            events.append({"Delta_push": -Delta, "kind": f"breakage ({crit})", "contact": contact})
            F_b = _F(model, f)
            broken = True
            sp0, wp0 = sp.copy(), wp.copy()
            for i in BONDS:
                fresh = broken_history == "breakage"
                sp0[i] = g[i, 1] if fresh else 0.0
                wp0[i] = g[i, 2] if fresh else 0.0
            if release_how[0] == "gradual":
                pt_a, modes = _released(model, Delta, q, sp0, wp0, pt, release_how)
            else:
                pt_a, modes = _reequilibrate(model, path, Delta, q, sp0, wp0, pt)
            pts.append(pt_a)
            flags.append(True)
            events.append({"Delta_push": -Delta, "kind": "re-equilibrated", "contact": None})
            breakage = {"Delta_b": -Delta, "F_b": F_b, "F_after": _F(model, pt_a.f), "criterion": crit,
                        "contact": contact}
            pt = pt_a
            continue
        for s_, i, new, what in hits:
            events.append({"Delta_push": -Delta, "kind": what, "contact": CONTACT_NAMES[i]})
    else:
        raise SolverError("events", "all", f"more than {MAX_EVENTS} events", pt.Delta)
    scale = model.asm.scale
    return EventPath(rotations=rotations, broken_tension=broken_tension, q_names=Q_NAMES[rotations],
                     Delta_push=np.array([-x.Delta for x in pts]), F=np.array([_F(model, x.f) for x in pts]),
                     q=np.array([x.q / scale for x in pts]), events=events, breakage=breakage, params=dict(p),
                     contacts=CONTACT_NAMES, forces=np.array([x.f for x in pts]),
                     broken=np.array(flags))


def _F(model, f):
    return -float(np.sum(model.b * f))


def _reequilibrate(model, path, Delta, q, sp0, wp0, pt_b):
    """State after breakage at fixed Delta: semi-smooth Newton on the affine laws, modes from the
    solver's return mapping; the solver's own Newton if that does not settle."""
    qk = q.copy()
    prev = None
    for _ in range(30):
        g = np.einsum("cij,j->ci", model.B, qk) + model.b * Delta
        modes = model.trial_modes(g, sp0, wp0, True)
        if modes == prev:
            break
        prev = modes
        K, kb, rc, Ds, cs = model.system(modes, sp0, wp0, True)
        try:
            if condition_number(K) > COND_MAX:
                prev = None
                break
            qk = np.linalg.solve(K, -(kb * Delta + rc))
        except np.linalg.LinAlgError:
            prev = None
            break
    else:
        prev = None
    if prev is not None:
        g, f = path.forces(qk, Delta, prev, sp0, wp0, True)
        sp, wp = model.history(prev, g, f, sp0, wp0, True)
        return _Pt(Delta, qk, g, f, sp, wp), prev
    # the solver's Newton (regularised where the tangent is singular)
    asm = model.asm
    z = np.zeros(NC, bool)
    base = State(Delta, q.copy(), pt_b.g, pt_b.f, sp0, wp0, True, z, z, z, z)
    st = equilibrate_robust(asm, base, Delta, q.copy(), True)
    modes = model.trial_modes(st.g, sp0, wp0, True)
    return _Pt(Delta, st.q.copy(), st.g, st.f, st.sp.copy(), st.wp.copy()), modes


def _released(model, Delta, q, sp0, wp0, pt_b, how):
    """State after breakage by the incremental solver's gradual release (grainbreak.solve.release)."""
    z = np.zeros(NC, bool)
    base = State(Delta, q.copy(), pt_b.g, pt_b.f, sp0, wp0, True, z, z, z, z)
    st, _ = release(model.asm, base, Delta, q.copy(), *how)
    modes = model.trial_modes(st.g, st.sp, st.wp, True)
    return _Pt(Delta, st.q.copy(), st.g, st.f, st.sp.copy(), st.wp.copy()), modes


def _fallback(model, pt, modes, broken, dmax):
    """No consistent mode set found at pt: take the modes the solver's Newton finds a small push
    further on, and use them (with a least-squares rate where the tangent is singular)."""
    asm = model.asm
    h = 1e-9 * dmax
    z = np.zeros(NC, bool)
    base = State(pt.Delta, pt.q.copy(), pt.g, pt.f, pt.sp, pt.wp, broken, z, z, z, z)
    st = equilibrate_robust(asm, base, pt.Delta - h, pt.q.copy(), broken)
    new = model.trial_modes(st.g, pt.sp, pt.wp, broken)
    K, kb, rc, Ds, cs = model.system(new, pt.sp, pt.wp, broken)
    v = (st.q - pt.q) / h
    if condition_number(K) < COND_MAX:
        v = np.linalg.solve(K, kb)
    gr = np.einsum("cij,j->ci", model.B, v) - model.b
    fr = np.einsum("cij,cj->ci", Ds, gr)
    return new, v, gr, fr
