"""The assembly of the incremental solver: contact forces, consistent tangent and stored energy of
every contact at given unknowns, with the plastic history of a base state; the breakage criteria.

The laws are those of grainbreak.model.contact, applied through the one classification of
grainbreak.solve.laws:

* bonded contacts 4-3, 4-2, 3-2: linear springs k1n, k1s, k1m ((13), (16)) until breakage;
* contacts with disc 1 (3-1, 2-1), and the bonded contacts after breakage: k2n, k2s, k2m ((14), (15),
  (17)) with the Coulomb caps |F^s| <= mu_s max(-F^n, 0), |M| <= mu_m R max(-F^n, 0)
  (contact.capped_shear / capped_moment) applied by an elastic predictor / return mapping with the
  plastic slip s^p and plastic rotation w^p of each contact as history variables:
  F^s = capped(k2s ((du)^s - s^p)), then s^p <- (du)^s - F^s / k2s (likewise for M);
* lateral contacts 5-3, 6-2: F^L = min(kL (du)^L, R mu^L sigma^L) (contact.lateral_force) for a
  compressed contact and nothing when it opens (no tension); no shear, no moment (18).  The lateral law
  is a function of the current compression (non-linear elastic, no history), so its capped branch is
  part of the stored energy (potential int F^L d(du)^L) and dissipates nothing.
"""

from __future__ import annotations

import math

import numpy as np

from ..model import contact as cl
from ..model.geometry import BONDS, CONTACT_NAMES, CONTACTS
from ..model.stiffness import STIFFNESS, stage
from .kinematics import kinematics
from .laws import frictional, frictional_trial, lateral_mode
from .results import State

__all__ = ["Assembly", "NC"]

NC = len(CONTACTS)


class Assembly:
    """Contact laws, equilibrium residual and tangent of the assembly for parameters p."""

    def __init__(self, p, rotations, broken_tension):
        self.p = p
        self.rotations = rotations
        self.broken_tension = broken_tension
        kin = kinematics(float(p["R"]), rotations)
        self.q_names = kin.q_names
        self.scale = kin.scale
        self.B = kin.B                                                   # (NC, 3, nq), scaled unknowns
        self.b = kin.b                                                   # (NC, 3)
        self.BT = kin.BT
        self.nq = kin.nq
        self.step = 0
        # (kind, broken) -> the (normal, shear, moment) stiffnesses of STIFFNESS, read from p once
        self._k = {(kind, br): tuple(None if k is None else p[k] for k in STIFFNESS[(kind, stage(br))])
                   for kind, br in {(c.kind, br) for c in CONTACTS for br in (False, True)}}

    # --- contact laws ---------------------------------------------------------------------------
    def law(self, i, g, sp0, wp0, broken, D, D_el):
        """Forces (F^n, F^s, M), updated history (s^p, w^p) and flags (sliding, rolling, open,
        capped_lateral) of contact i at relative displacement g; the tangent d f / d g is written into
        D and the stick-predictor tangent into D_el (3 x 3, zero on entry: rows of the assembly's)."""
        p, c = self.p, CONTACTS[i]
        R = p["R"]
        du_n, du_s, dw = g
        if c.kind == "lateral":
            comp = cl.lateral_compression(du_n)
            cap = R * p["muL_sigmaL"]
            mode = lateral_mode(du_n, p["kL"], cap)
            if mode == "open":
                return (-0.0, 0.0, 0.0), sp0, wp0, (False, False, True, False)
            FL = float(cl.lateral_force(comp, p["kL"], cap))
            capped = mode == "cap"
            D[0, 0] = 0.0 if capped else p["kL"]   # dFn/d du_n = -dF^L/dcomp * dcomp/d du_n
            D_el[0, 0] = p["kL"]
            return (-FL, 0.0, 0.0), sp0, wp0, (False, False, False, bool(capped and comp > 0))
        kn_, ks_, km_ = self._k[(c.kind, broken)]
        if not frictional(c.kind, broken):  # intact bond: linear springs (13), (16)
            Fn, Fs, M = cl.spring_forces(du_n, du_s, dw, kn_, ks_, km_, R)
            D[0, 0] = D_el[0, 0] = kn_
            D[1, 1] = D_el[1, 1] = ks_
            D[2, 2] = D_el[2, 2] = km_ * R**2
            return (Fn, Fs, M), sp0, wp0, (False, False, False, False)
        # frictional contact: (14), (15), (17)
        kr = km_ * R**2
        tr = frictional_trial(kn_, ks_, kr, g, sp0, wp0, p["mu_s"], p["mu_m"], R,
                              c.kind == "bond" and self.broken_tension == "none")
        Fn, dFn = tr.Fn, tr.dFn
        dlim = -dFn if -Fn > 0 else 0.0      # d max(-Fn, 0) / d du_n
        D[0, 0] = dFn
        Fs = float(cl.capped_shear(tr.Fs_tr, Fn, p["mu_s"]))
        sliding, rolling = bool(tr.s), bool(tr.m)
        if sliding:
            D[1, 0] = tr.s * p["mu_s"] * dlim
        else:
            D[1, 1] = ks_
        M = float(cl.capped_moment(tr.M_tr, Fn, p["mu_m"], R))
        if rolling:
            D[2, 0] = tr.m * p["mu_m"] * R * dlim
        else:
            D[2, 2] = kr
        # return mapping: the plastic slip / rotation change only where the cap is active (sticking
        # contacts keep theirs exactly, so no roundoff "slip" is booked as dissipation)
        sp1 = du_s - Fs / ks_ if sliding else sp0
        wp1 = dw - M / kr if rolling else wp0
        # the stick predictor: fallback when D makes K singular
        D_el[0, 0], D_el[1, 1], D_el[2, 2] = dFn, ks_, kr
        return (Fn, Fs, M), sp1, wp1, (sliding, rolling, tr.open, False)

    def energy(self, st):
        """Stored energy of state st: potential of the current elastic parts of every contact."""
        p, R = self.p, self.p["R"]
        E = 0.0
        for i, c in enumerate(CONTACTS):
            du_n, du_s, dw = st.g[i]
            if c.kind == "lateral":
                comp = max(cl.lateral_compression(du_n), 0.0)
                cap, kL = R * p["muL_sigmaL"], p["kL"]
                if kL * comp <= cap:
                    E += kL * comp**2 / 2
                else:
                    E += cap**2 / (2 * kL) + cap * (comp - cap / kL)
                continue
            kn_, ks_, km_ = self._k[(c.kind, st.broken)]
            if not frictional(c.kind, st.broken):
                E += cl.spring_energy(du_n, du_s, dw, kn_, ks_, km_, R)
            else:
                if c.kind == "bond" and self.broken_tension == "none":
                    du_n = min(du_n, 0.0)
                E += cl.spring_energy(du_n, du_s - st.sp[i], dw - st.wp[i], kn_, ks_, km_, R)
        return float(E)

    # --- assembly --------------------------------------------------------------------------------
    def evaluate(self, q, Delta, base, broken):
        """Forces, residual, tangent at scaled unknowns q, with the history of state `base`."""
        g = np.einsum("cij,j->ci", self.B, q) + self.b * Delta
        f = np.zeros((NC, 3))
        Dt = np.zeros((NC, 3, 3))
        De = np.zeros((NC, 3, 3))
        sp, wp = base.sp.copy(), base.wp.copy()
        fl = np.zeros((4, NC), bool)  # sliding, rolling, open, capped_lateral
        for i in range(NC):
            f[i], sp[i], wp[i], fl[:, i] = self.law(i, g[i], sp[i], wp[i], broken, Dt[i], De[i])
        flags = dict(zip(("sliding", "rolling", "open", "capped_lateral"), fl))
        r = np.einsum("cij,ci->j", self.B, f)
        K = np.einsum("cki,ckl,clj->ij", self.B, Dt, self.B)
        K_el = np.einsum("cki,ckl,clj->ij", self.B, De, self.B)
        Fsigned = float(np.einsum("ci,ci->", self.b, f))
        st = State(Delta, q.copy(), g, f, sp, wp, broken, F=-Fsigned, **flags)
        # every row of r is a force (rotation unknowns are R w); scale: the largest contact force,
        # moment / R or F (all zero only at q = 0, Delta = 0, where r = 0 as well)
        scale = max(np.max(np.abs(f[:, :2])), np.max(np.abs(f[:, 2])) / self.p["R"], abs(Fsigned))
        rmax = float(np.max(np.abs(r)))
        st.residual = rmax / scale if scale > 0 else (0.0 if rmax == 0.0 else math.inf)
        return st, r, K, K_el

    def suspects(self, st, K=None):
        """Contacts to name in an error: the capped / open ones (or all if none)."""
        names = [CONTACT_NAMES[i] for i in range(NC)
                 if st.sliding[i] or st.rolling[i] or st.open[i] or st.capped_lateral[i]]
        if K is not None:
            try:
                _, s, vt = np.linalg.svd(K)
                dof = self.q_names[int(np.argmax(np.abs(vt[-1])))]
                return (", ".join(names) or "none capped") + f" (null direction mostly {dof})"
            except np.linalg.LinAlgError:
                pass
        return ", ".join(names) or "all"

    # --- breakage criteria -----------------------------------------------------------------------
    def criterion_values(self, st):
        """g = value / strength - 1 for every (bond, criterion, sign); >= 0 means met."""
        p = self.p
        vals, labels = [], []
        for i in BONDS:
            Fn, Fs, M = st.f[i]
            for crit, v in (("tension", Fn / p["C_N"]), ("shear", Fs / p["C_S"]), ("shear", -Fs / p["C_S"]),
                            ("moment", M / p["M_C"]), ("moment", -M / p["M_C"])):
                vals.append(v - 1.0)
                labels.append((CONTACT_NAMES[i], crit))
        return np.array(vals), labels

    def any_met(self, st):
        p = self.p
        return any(any(cl.criteria_met(*st.f[i], p["C_N"], p["C_S"], p["M_C"]).values()) for i in BONDS)
