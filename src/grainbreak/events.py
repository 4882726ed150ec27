"""Event-driven solver of the six-disc model: the same laws as `grainbreak.solver`, followed exactly.

Between events the small-displacement response is linear in Delta: every contact law of
`solver._Assembly._law` (the elastic predictor / return mapping of (13)-(18)) is piecewise linear, so
with the contact *modes* fixed (intact spring; frictional contact compressed or in tension, sticking or
sliding with a sign, sticking or rolling with a sign; lateral contact open, elastic or capped) each
contact force is an affine function f_c = D_c g_c + c_c of its relative displacements g_c, the
equilibrium sum_c B_c^T f_c = 0 is a linear system, and the path is q(Delta) = q_e + v (Delta - Delta_e)
with K v = -sum_c B_c^T D_c b_c.  D_c is the solver's consistent tangent for that mode (the same
entries as `_law`), c_c the history part (-k2s s^p, -k2m R^2 w^p for sticking contacts, the cap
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
with rotations free), `solver._Assembly.equilibrate_robust` is used instead -- the incremental
solver's own Newton, so the state after breakage is the solver's.

Reporting as the solver: Delta_push = -Delta >= 0, F = compressive force on disc 4 >= 0.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field

import numpy as np

from . import solver as _sv
from .geometry import CONTACTS, CONTACT_NAMES

__all__ = ["solve_events", "EventPath"]

NC = len(CONTACTS)
KIND = tuple(c.kind for c in CONTACTS)
BONDS = _sv.BONDS
TOL = 1e-10          # relative tolerance: a slack this close to 0 is "at the boundary"
MAX_EVENTS = 500
MAX_FLIPS = 60


@dataclass
class EventPath:
    """Exact piecewise-linear path.  Points: 0, every event, the breakage point twice (before /
    after re-equilibration), dmax.  events: one dict per event point (Delta_push, kind, contact)."""

    rotations: str
    broken_tension: str
    q_names: tuple
    Delta_push: np.ndarray
    F: np.ndarray
    q: np.ndarray
    events: list
    breakage: dict | None
    params: dict = field(default_factory=dict)

    def F_at(self, Delta_push, side="left"):
        """Force at pushes Delta_push (array), linear between event points.  At Delta_b itself
        side='left' gives the force before the drop, side='right' after it."""
        x = np.asarray(Delta_push, dtype=float)
        xp, fp = self.Delta_push, self.F
        if np.any(x < 0) or np.any(x > xp[-1] * (1 + 1e-12)):
            raise ValueError(f"Delta_push: values must lie in [0, {xp[-1]!r}]")
        j = np.searchsorted(xp, x, side=side)
        j = np.clip(j, 1, len(xp) - 1)
        x0, x1 = xp[j - 1], xp[j]
        w = np.divide(x - x0, x1 - x0, out=np.zeros_like(x), where=x1 > x0)
        return fp[j - 1] + w * (fp[j] - fp[j - 1])

    def to_dict(self):
        from .solver import jsonable

        return {k: jsonable(getattr(self, k)) for k in self.__dataclass_fields__}


_GEOMETRY = {}


def _assembly(p, rotations, broken_tension):
    """solver._Assembly for p; its kinematic matrices depend on (R, rotations) only, so they are
    built once per (R, rotations) and the instance is a shallow copy with this p (a third of the
    call time otherwise)."""
    key = (p["R"], rotations)
    tmpl = _GEOMETRY.get(key)
    if tmpl is None:
        if len(_GEOMETRY) > 64:
            _GEOMETRY.clear()
        tmpl = _GEOMETRY[key] = _sv._Assembly(p, rotations, broken_tension)
    asm = copy.copy(tmpl)
    asm.p, asm.broken_tension, asm.step = p, broken_tension, 0
    return asm


class _Model:
    """Affine contact laws per mode on top of the solver's assembly (B, b, stiffness table)."""

    def __init__(self, p, rotations, broken_tension):
        self.asm = asm = _assembly(p, rotations, broken_tension)
        self.p = p
        self.none = broken_tension == "none"
        self.B = asm.B                                   # (NC, 3, nq), scaled unknowns
        self.b = asm.b                                   # (NC, 3)
        self.BT = np.ascontiguousarray(asm.B.transpose(0, 2, 1))
        self.nq = asm.nq
        R = p["R"]
        self.R = R
        self.k = {}
        for i, c in enumerate(CONTACTS):
            for stage in ("pre", "post"):
                kn, ks, km = _sv.STIFFNESS[(c.kind, stage)]
                self.k[i, stage] = (p[kn], p[ks] if ks else 0.0, p[km] * R**2 if km else 0.0)
        self.cap = R * p["muL_sigmaL"]
        self.kL = p["kL"]
        self.mus, self.mum = p["mu_s"], p["mu_m"]
        self.strength = (p["C_N"], p["C_S"], p["M_C"])
        self.kref = max(p["k1n"], p["k2n"], p["kL"])    # to express displacement slacks as forces

    # --- modes -----------------------------------------------------------------------------------
    def frictional(self, i, broken):
        return KIND[i] == "base" or (KIND[i] == "bond" and broken)

    def law(self, i, mode, sp, wp, broken):
        """(D, c) with f = D g + c for contact i in `mode`."""
        D = np.zeros((3, 3))
        c = np.zeros(3)
        kind = KIND[i]
        if kind == "lateral":
            if mode[0] == "el":
                D[0, 0] = self.kL
            elif mode[0] == "cap":
                c[0] = -self.cap
            return D, c
        if not self.frictional(i, broken):
            kn, ks, kr = self.k[i, "pre"]
            D[0, 0], D[1, 1], D[2, 2] = kn, ks, kr
            return D, c
        kn, ks, kr = self.k[i, "post"]
        n, s, m = mode
        if n == "t":
            if not (kind == "bond" and self.none):
                D[0, 0] = kn
            return D, c
        D[0, 0] = kn
        if s == 0:
            D[1, 1] = ks
            c[1] = -ks * sp
        else:
            D[1, 0] = -s * self.mus * kn
        if m == 0:
            D[2, 2] = kr
            c[2] = -kr * wp
        else:
            D[2, 0] = -m * self.mum * self.R * kn
        return D, c

    def trial_modes(self, g, sp, wp, broken):
        """Modes the solver's return mapping assigns at relative displacements g (history sp, wp)."""
        modes = []
        for i in range(NC):
            du_n, du_s, dw = g[i]
            if KIND[i] == "lateral":
                comp = -du_n
                modes.append(("open",) if comp < 0 else (("cap",) if self.kL * comp >= self.cap else ("el",)))
                continue
            if not self.frictional(i, broken):
                modes.append(("lin",))
                continue
            kn, ks, kr = self.k[i, "post"]
            if du_n > 0:
                modes.append(("t", 0, 0))
                continue
            lim_s = self.mus * kn * -du_n
            Fs_tr = ks * (du_s - sp[i])
            tol_s = 1e-13 * ks * (abs(du_s) + abs(sp[i]) + abs(du_n))
            s = int(math.copysign(1, Fs_tr)) if abs(Fs_tr) > lim_s + tol_s else 0
            lim_m = self.mum * self.R * kn * -du_n
            M_tr = kr * (dw - wp[i])
            tol_m = 1e-13 * kr * (abs(dw) + abs(wp[i]) + abs(du_n) / self.R)
            m = int(math.copysign(1, M_tr)) if abs(M_tr) > lim_m + tol_m else 0
            modes.append(("c", s, m))
        return modes

    def system(self, modes, sp, wp, broken):
        Ds = np.empty((NC, 3, 3))
        cs = np.empty((NC, 3))
        for i in range(NC):
            Ds[i], cs[i] = self.law(i, modes[i], sp[i], wp[i], broken)
        BTD = self.BT @ Ds                                # (NC, nq, 3)
        K = np.einsum("cij,cjk->ik", BTD, self.B)
        kb = np.einsum("cij,cj->i", BTD, self.b)
        rc = np.einsum("cij,cj->i", self.BT, cs)
        return K, kb, rc, Ds, cs

    def history(self, modes, g, f, sp, wp, broken):
        """Return-mapping update of the plastic slip / rotation for sliding / rolling / open contacts."""
        sp, wp = sp.copy(), wp.copy()
        for i in range(NC):
            if KIND[i] == "lateral" or not self.frictional(i, broken):
                continue
            n, s, m = modes[i]
            kn, ks, kr = self.k[i, "post"]
            if n == "t":
                sp[i], wp[i] = g[i, 1], g[i, 2]
                continue
            if s:
                sp[i] = g[i, 1] - f[i, 1] / ks
            if m:
                wp[i] = g[i, 2] - f[i, 2] / kr
        return sp, wp

    # --- slacks: value >= 0 while the mode holds; (h0, h1 per unit push, contact, transition) ------
    def slacks(self, modes, g, f, gr, fr, broken):
        out = []
        kr_ = self.kref
        R = self.R
        for i in range(NC):
            mode = modes[i]
            kind = KIND[i]
            if kind == "lateral":
                dn, dnr = g[i, 0], gr[i, 0]
                if mode[0] == "open":
                    out.append((kr_ * dn, kr_ * dnr, i, ("el",), "lateral closes"))
                elif mode[0] == "el":
                    out.append((-kr_ * dn, -kr_ * dnr, i, ("open",), "lateral opens"))
                    out.append((self.cap + self.kL * dn, self.kL * dnr, i, ("cap",), "lateral cap reached"))
                else:
                    out.append((-self.kL * dn - self.cap, -self.kL * dnr, i, ("el",), "lateral cap left"))
                continue
            if not self.frictional(i, broken):
                CN, CS, MC = self.strength
                Fn, Fs, M = f[i]
                Fnr, Fsr, Mr = fr[i]
                for h0, h1, crit in ((1 - Fn / CN, -Fnr / CN, "tension"), (1 - Fs / CS, -Fsr / CS, "shear"),
                                     (1 + Fs / CS, Fsr / CS, "shear"), (1 - M / MC, -Mr / MC, "moment"),
                                     (1 + M / MC, Mr / MC, "moment")):
                    out.append((h0 * CS, h1 * CS, i, "break", crit))
                continue
            n, s, m = mode
            dn, dnr = g[i, 0], gr[i, 0]
            kn, ks, kr = self.k[i, "post"]
            if n == "t":
                out.append((kr_ * dn, kr_ * dnr, i, ("c", 0, 0), "contact closes"))
                continue
            out.append((-kr_ * dn, -kr_ * dnr, i, ("t", 0, 0), "contact opens"))
            lim, limr = -self.mus * f[i, 0], -self.mus * fr[i, 0]
            if s == 0:
                out.append((lim - f[i, 1], limr - fr[i, 1], i, ("c", 1, m), "slip starts"))
                out.append((lim + f[i, 1], limr + fr[i, 1], i, ("c", -1, m), "slip starts"))
            else:  # slip rate in the direction of the force (a rate: h0 = 0)
                out.append((0.0, s * (ks * gr[i, 1] - fr[i, 1]), i, ("c", 0, m), "slip stops"))
            liml, limlr = -self.mum * R * f[i, 0] / R, -self.mum * R * fr[i, 0] / R
            if m == 0:
                out.append((liml - f[i, 2] / R, limlr - fr[i, 2] / R, i, ("c", s, 1), "rolling starts"))
                out.append((liml + f[i, 2] / R, limlr + fr[i, 2] / R, i, ("c", s, -1), "rolling starts"))
            else:
                out.append((0.0, m * (kr * gr[i, 2] - fr[i, 2]) / R, i, ("c", s, 0), "rolling stops"))
        return out


@dataclass
class _Pt:
    Delta: float
    q: np.ndarray
    g: np.ndarray
    f: np.ndarray
    sp: np.ndarray
    wp: np.ndarray


def _validate(p, dmax, rotations, broken_tension):
    clean, d, _ = _sv._validate(p, dmax, 1, rotations, broken_tension)
    return clean, d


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
            if np.linalg.cond(K) > _sv.COND_MAX:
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


def solve_events(p: dict, *, dmax: float, rotations: str = "free", broken_tension: str = "spring") -> EventPath:
    """Follow the path Delta = 0 -> -dmax event by event; see the module docstring.

    Raises ValueError (naming the key) on bad input, solver.SolverError if the path cannot be
    continued (no consistent set of contact modes, or a mechanism)."""
    p, dmax = _validate(p, dmax, rotations, broken_tension)
    model = _Model(p, rotations, broken_tension)
    path = _Path(model)
    nq = model.nq
    R = model.R
    Dend = -dmax
    broken = False
    pt = _Pt(0.0, np.zeros(nq), np.zeros((NC, 3)), np.zeros((NC, 3)), np.zeros(NC), np.zeros(NC))
    modes = [("el",) if k == "lateral" else (("c", 0, 0) if k == "base" else ("lin",)) for k in KIND]
    pts = [pt]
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
                sp0[i] = wp0[i] = 0.0
            pt_a, modes = _reequilibrate(model, path, Delta, q, sp0, wp0, pt)
            pts.append(pt_a)
            events.append({"Delta_push": -Delta, "kind": "re-equilibrated", "contact": None})
            breakage = {"Delta_b": -Delta, "F_b": F_b, "F_after": _F(model, pt_a.f), "criterion": crit,
                        "contact": contact}
            pt = pt_a
            continue
        for s_, i, new, what in hits:
            events.append({"Delta_push": -Delta, "kind": what, "contact": CONTACT_NAMES[i]})
    else:
        raise _sv.SolverError("events", "all", f"more than {MAX_EVENTS} events", pt.Delta)
    scale = model.asm.scale
    return EventPath(rotations=rotations, broken_tension=broken_tension, q_names=_sv.Q_NAMES[rotations],
                     Delta_push=np.array([-x.Delta for x in pts]), F=np.array([_F(model, x.f) for x in pts]),
                     q=np.array([x.q / scale for x in pts]), events=events, breakage=breakage, params=dict(p))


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
            if np.linalg.cond(K) > _sv.COND_MAX:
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
    base = _sv._State(Delta, q.copy(), pt_b.g, pt_b.f, sp0, wp0, True, z, z, z, z)
    st = asm.equilibrate_robust(base, Delta, q.copy(), True)
    modes = model.trial_modes(st.g, sp0, wp0, True)
    return _Pt(Delta, st.q.copy(), st.g, st.f, st.sp.copy(), st.wp.copy()), modes


def _fallback(model, pt, modes, broken, dmax):
    """No consistent mode set found at pt: take the modes the solver's Newton finds a small push
    further on, and use them (with a least-squares rate where the tangent is singular)."""
    asm = model.asm
    h = 1e-9 * dmax
    z = np.zeros(NC, bool)
    base = _sv._State(pt.Delta, pt.q.copy(), pt.g, pt.f, pt.sp, pt.wp, broken, z, z, z, z)
    st = asm.equilibrate_robust(base, pt.Delta - h, pt.q.copy(), broken)
    new = model.trial_modes(st.g, pt.sp, pt.wp, broken)
    K, kb, rc, Ds, cs = model.system(new, pt.sp, pt.wp, broken)
    v = (st.q - pt.q) / h
    if np.linalg.cond(K) < _sv.COND_MAX:
        v = np.linalg.solve(K, kb)
    gr = np.einsum("cij,j->ci", model.B, v) - model.b
    fr = np.einsum("cij,cj->ci", Ds, gr)
    return new, v, gr, fr
