"""The event-driven path's model of the contacts: affine laws per contact mode, the linear system of
a segment, the history update, and the slacks whose roots are the events.

Between events the small-displacement response is linear in Delta: with the contact modes fixed
(grainbreak.solve.laws) each contact force is an affine function f_c = D_c g_c + c_c of its relative
displacements g_c.  D_c is the incremental solver's consistent tangent for that mode (the entries of
grainbreak.solve.assembly), c_c the history part (-k2s s^p, -k2m R^2 w^p for sticking contacts, the cap
-R mu^L sigma^L of a capped lateral contact).
"""

from __future__ import annotations

import numpy as np

from ..model.geometry import CONTACTS
from ..model.stiffness import STIFFNESS
from .assembly import Assembly
from .laws import frictional, frictional_trial, lateral_mode

__all__ = ["EventModel", "NC", "KIND"]

NC = len(CONTACTS)
KIND = tuple(c.kind for c in CONTACTS)


class EventModel:
    """Affine contact laws per mode on top of the solver's assembly (B, b, stiffness table)."""

    def __init__(self, p, rotations, broken_tension):
        self.asm = asm = Assembly(p, rotations, broken_tension)
        self.p = p
        self.none = broken_tension == "none"
        self.B = asm.B                                   # (NC, 3, nq), scaled unknowns
        self.b = asm.b                                   # (NC, 3)
        self.BT = asm.BT
        self.nq = asm.nq
        R = p["R"]
        self.R = R
        self.k = {}
        for i, c in enumerate(CONTACTS):
            for stage in ("pre", "post"):
                kn, ks, km = STIFFNESS[(c.kind, stage)]
                self.k[i, stage] = (p[kn], p[ks] if ks else 0.0, p[km] * R**2 if km else 0.0)
        self.cap = R * p["muL_sigmaL"]
        self.kL = p["kL"]
        self.mus, self.mum = p["mu_s"], p["mu_m"]
        self.strength = (p["C_N"], p["C_S"], p["M_C"])
        self.kref = max(p["k1n"], p["k2n"], p["kL"])    # to express displacement slacks as forces

    # --- modes -----------------------------------------------------------------------------------
    def frictional(self, i, broken):
        return frictional(KIND[i], broken)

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
        """Modes the solver's return mapping assigns at relative displacements g (history sp, wp):
        the one classification of grainbreak.solve.laws."""
        modes = []
        for i in range(NC):
            if KIND[i] == "lateral":
                modes.append((lateral_mode(g[i, 0], self.kL, self.cap),))
                continue
            if not self.frictional(i, broken):
                modes.append(("lin",))
                continue
            kn, ks, kr = self.k[i, "post"]
            tr = frictional_trial(kn, ks, kr, g[i], sp[i], wp[i], self.mus, self.mum, self.R,
                                  KIND[i] == "bond" and self.none)
            modes.append(tr.mode)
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
