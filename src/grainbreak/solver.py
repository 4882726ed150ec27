"""Quasi-static, small-displacement solver of the six-disc assembly under displacement control.

Disc 4 is pushed down: its signed y-displacement Delta goes from 0 to -dmax in `steps` equal steps
(docs/conventions.md: Delta < 0 when pushed).  Disc 4's centre is fixed in x, disc 1's centre is
fixed, the lateral discs 5 and 6 are fixed and do not rotate (Sec. 2.1).  Unknowns:

    q = (ux2, uy2, ux3, uy3)                  rotations="locked" (the paper's kinematics, omega = 0)
    q = (ux2, uy2, ux3, uy3, w1, w2, w3, w4)  rotations="free"   (boundary condition 3 of Sec. 2.1)

Contact kinematics (19)-(22) and the laws (13)-(18) are the functions of `grainbreak.contact`; the
only thing written here is the bookkeeping around them:

* bonded contacts 4-3, 4-2, 3-2: linear springs k1n, k1s, k1m ((13), (16)) until breakage;
* contacts with disc 1 (3-1, 2-1), and the bonded contacts after breakage: k2n, k2s, k2m ((14), (15),
  (17)) with the Coulomb caps |F^s| <= mu_s max(-F^n, 0), |M| <= mu_m R max(-F^n, 0)
  (contact.capped_shear / capped_moment) applied by an elastic predictor / return mapping with the
  plastic slip s^p and plastic rotation w^p of each contact as history variables:
  F^s = capped(k2s ((du)^s - s^p)), then s^p <- (du)^s - F^s / k2s (likewise for M);
* lateral contacts 5-3, 6-2: F^L = min(kL (du)^L, R mu^L sigma^L) (contact.lateral_force) for a
  compressed contact and nothing when it opens (no tension); no shear, no moment (18).  The lateral law
  is used as printed and as contact.lateral_force implements it: a function of the current compression
  (non-linear elastic, no history), so its capped branch is part of the stored energy (potential
  int F^L d(du)^L) and dissipates nothing.

Breakage.  All three bonded contacts break together at the first Delta at which a criterion of
Sec. 2.2 is met at one of them (contact.criteria_met: F^n >= C_N, |F^s| >= C_S, |M| >= M_C).  The
crossing is located inside the step by regula falsi on the criterion functions F^n/C_N - 1,
+-F^s/C_S - 1, +-M/M_C - 1 (exact in one iteration while the contact states do not change, since the
response is then linear in Delta), safeguarded by bisection, each trial re-solved from the state at
the start of the step.  At that same Delta the laws are switched and the assembly re-equilibrated:

    history convention (`broken_history`): "reference" (default) -- s^p = w^p = 0 at breakage, so
    F^n = k2n (du)^n, F^s = k2s (du)^s, M = k2m R^2 dw (capped), (14)-(17) as printed with (du)
    measured from the reference configuration; "breakage" -- the new tangential and rolling springs
    start unstretched at breakage (s^p, w^p set to the relative displacement and rotation there), as
    a DEM code does when a bond is deleted and a fresh contact is created (grainbreak.crosscheck:
    LAMMPS).  The normal spring is measured from the reference configuration in both (the discs
    touch there), and the reset releases the bonds' shear and rolling energy into E_rel, not into D.

`broken_tension`: "spring" = (14) as printed, a broken contact carries tension k2n (du)^n (and, having
no compression, no shear and no moment under the caps); "none" = a broken contact in tension
((du)^n > 0) carries nothing.  The option concerns the broken bonds only: the contacts with disc 1
always follow (14) as printed (the brief's reading; noted in the report).

Newton iterations use the consistent (analytic) tangent of the return mapping; the residual is the
virtual work of the contact forces on the unknowns, sum_c B_c^T f_c = 0 (moments scaled by 1/R so that
every row is a force).  Convergence: max |residual| <= 1e-12 x force scale (largest contact force,
moment / R or F).  The laws are piecewise linear, so once the contact states (stick / slide / roll /
open) are right a Newton step is exact; the iterations are safeguarded by backtracking on the residual,
a trust region (no increment beyond 10 x the current displacement scale) and, where the consistent
tangent is singular, a regularisation K + eps K_el with the stick-predictor tangent K_el; failed solves
are retried from the guess with the rotations zeroed, half the guess, and the start-of-step state.  A
singular stick-predictor tangent (a true mechanism), a non-finite iterate or no convergence raises
SolverError with the step, the contacts involved and the reason; the solver never returns NaN.

Known limitation: when both contacts of disc 4 (or disc 1) slide *and* roll, that disc's rotation is
not determined by the rate-independent laws (any small rotation keeps both at their caps); the solver
then returns the regularised, near-zero value (tangent_cond = inf at those points).  With rotations
free and small beta (k2n/k2s < ~0.5, where the base contacts slide before breakage) this can break the
mirror symmetry of w1, w4 at the 1e-7 level.

Energy.  External work W = int F d(-Delta) (trapezoidal rule), stored energy E (potential of the
current elastic parts), frictional dissipation D = sum int F^s ds^p + M dw^p (trapezoidal rule on the
same steps), energy released at breakage E_rel = E_before - E_after - D_drop at the fixed Delta_b
(D_drop: the friction work of the slip during re-equilibration, counted with the final forces).
W - E - D - E_rel per step is reported; with the trapezoidal rule it vanishes identically for steps in
which every contact law is linear over the step (elastic, or sliding with a fixed direction: the
caps are linear in F^n), and is of second order in the step for steps in which a lateral contact opens
or reaches its cap, or a broken contact opens under "none" (kinks of a non-linear elastic law).

Reporting convention (as closedform): `Delta_push` = -Delta >= 0 and `F` = compressive force on
disc 4 >= 0; `breakage` gives Delta_b, F_b, F_after as positive magnitudes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import contact as cl
from .geometry import CONTACTS, CONTACT_NAMES
from .params import check_value
from .symbols import MODEL_PARAMETERS

__all__ = ["solve", "Curve", "SolverError", "STIFFNESS", "PARAMETERS", "Q_NAMES"]

#: The 14 model parameters the solver needs (params.MODEL_PARAMETERS / symbols).
PARAMETERS = MODEL_PARAMETERS

#: Which stiffnesses each kind of contact uses before ('pre') / after ('post') breakage: the table of
#: derivation.stiffness (Sec. 2.2 (1)-(4)), restated without sympy; tests/test_solver.py checks that
#: the two agree contact by contact.
STIFFNESS = {
    ("bond", "pre"): ("k1n", "k1s", "k1m"),
    ("bond", "post"): ("k2n", "k2s", "k2m"),
    ("base", "pre"): ("k2n", "k2s", "k2m"),
    ("base", "post"): ("k2n", "k2s", "k2m"),
    ("lateral", "pre"): ("kL", None, None),
    ("lateral", "post"): ("kL", None, None),
}

Q_NAMES = {"locked": ("ux2", "uy2", "ux3", "uy3"),
           "free": ("ux2", "uy2", "ux3", "uy3", "w1", "w2", "w3", "w4")}
ROTATIONS = ("free", "locked")
BROKEN_TENSION = ("spring", "none")
BROKEN_HISTORY = ("reference", "breakage")
BONDS = tuple(i for i, c in enumerate(CONTACTS) if c.kind == "bond")
NC = len(CONTACTS)

RES_TOL = 1e-12      # Newton: max |residual| / force scale
RES_ACCEPT = 1e-10   # accepted if Newton stalls (roundoff) below this
COND_MAX = 1e12      # tangent condition number above which it is called singular
CRIT_TOL = 1e-13     # criterion functions g = value / strength - 1 at the located breakage
MAXIT = 100
NONMONO = 10         # non-monotone Newton steps allowed per solve


def jsonable(x):
    """numpy arrays and scalars, nested in dicts, lists and tuples, as plain Python for JSON."""
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, dict):
        return {k: jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if isinstance(x, np.generic):
        return x.item()
    return x


class SolverError(RuntimeError):
    """Non-convergence, singular tangent or non-finite iterate: step, contact(s) and reason."""

    def __init__(self, step, contact, reason, Delta=None):
        self.step, self.contact, self.reason, self.Delta = step, contact, reason, Delta
        where = f"step {step}" + (f" (Delta = {Delta:.6g} m)" if Delta is not None else "")
        super().__init__(f"{where}, contact {contact}: {reason}")


# ----------------------------------------------------------------------------------------------
# kinematics: (du_n, du_s, dw) of every contact as a linear map of (q, Delta), built from
# contact.normal_shear / relative_rotation evaluated on unit displacements (they are linear).
# ----------------------------------------------------------------------------------------------

def _disc_dofs(rotations):
    """Index of each unknown and of Delta in the 18 disc DOFs (ux, uy, w) of discs 1..6."""
    idx = {}
    for d in range(1, 7):
        for j, name in enumerate(("ux", "uy", "w")):
            idx[f"{name}{d}"] = 3 * (d - 1) + j
    return [idx[n] for n in Q_NAMES[rotations]], idx["uy4"]


def _contact_matrix(c, R):
    """3 x 18 matrix G with (du_n, du_s, dw) = G z for the disc DOFs z of contact c."""
    G = np.zeros((3, 18))
    n = c.normal()
    for j in range(18):
        z = np.zeros(18)
        z[j] = 1.0
        ua, ub = (z[3 * (c.a - 1)], z[3 * (c.a - 1) + 1]), (z[3 * (c.b - 1)], z[3 * (c.b - 1) + 1])
        wa, wb = z[3 * (c.a - 1) + 2], z[3 * (c.b - 1) + 2]
        du_n, du_s = cl.normal_shear(ua, ub, wa, wb, n, R)
        G[:, j] = (du_n, du_s, cl.relative_rotation(wa, wb))
    return G


# ----------------------------------------------------------------------------------------------
# results
# ----------------------------------------------------------------------------------------------

@dataclass
class Curve:
    """Force-displacement curve and everything recorded per point.

    Points: Delta_push = k dmax / steps (k = 0..steps) plus, if the grain breaks, two points at
    Delta_b (just before and just after breakage; indices breakage['index_before'], ['index_after']).
    Arrays per point: q (unknowns, names q_names; rotations in rad), contact forces (F^n, F^s, M)
    per contact (names contacts), flags per contact: broken (bond broken), sliding (shear cap active),
    rolling (moment cap active), open (separated: (du)^n > 0; a lateral contact then carries
    nothing), capped_lateral (lateral cap reached); residual (max |equilibrium residual| / force scale);
    energies (cumulative W, E, D, E_rel; imbalance per step W - E - D - E_rel increment); Newton
    iterations and the condition number of the consistent tangent at each converged point.
    breakage: Delta_b, F_b, F_after (positive magnitudes), criterion, contact (first bond, in CONTACTS
    order, at which it is met), met (every bond:criterion met there), step, index_before/after,
    sliding/rolling/open_after, E_before, E_after, D_drop, E_released; None if no breakage by dmax.
    """

    rotations: str
    broken_tension: str
    broken_history: str
    params: dict
    q_names: tuple
    contacts: tuple
    Delta_push: np.ndarray
    F: np.ndarray
    q: np.ndarray
    forces: np.ndarray
    broken: np.ndarray
    sliding: np.ndarray
    rolling: np.ndarray
    open: np.ndarray
    capped_lateral: np.ndarray
    residual: np.ndarray
    W_ext: np.ndarray
    E_stored: np.ndarray
    D_friction: np.ndarray
    E_released: np.ndarray
    imbalance: np.ndarray
    iterations: np.ndarray
    tangent_cond: np.ndarray
    breakage: dict | None = None
    notes: list = field(default_factory=list)

    def column(self, name):
        """q column by name, e.g. curve.column('w3')."""
        return self.q[:, self.q_names.index(name)]

    def state_names(self, i, flag):
        """Names of the contacts with a flag ('sliding', 'open', ...) at point i."""
        return [n for n, f in zip(self.contacts, getattr(self, flag)[i]) if f]

    def to_dict(self):
        return {k: jsonable(getattr(self, k)) for k in self.__dataclass_fields__}


@dataclass
class _State:
    """Converged (or trial) state at one Delta."""

    Delta: float
    q: np.ndarray            # scaled unknowns (rotations multiplied by R)
    g: np.ndarray            # (NC, 3) relative displacements (du_n, du_s, dw)
    f: np.ndarray            # (NC, 3) forces (F^n, F^s, M)
    sp: np.ndarray           # (NC,) plastic slip
    wp: np.ndarray           # (NC,) plastic rotation
    broken: bool
    sliding: np.ndarray
    rolling: np.ndarray
    open: np.ndarray
    capped_lateral: np.ndarray
    F: float = 0.0           # compressive force on disc 4
    cond: float = 1.0        # condition number of the consistent tangent at this state
    residual: float = 0.0
    iterations: int = 0


# ----------------------------------------------------------------------------------------------
# the solver
# ----------------------------------------------------------------------------------------------

def _validate(p, dmax, steps, rotations, broken_tension):
    if not isinstance(p, dict):
        raise ValueError(f"p must be a dict of the model parameters ({', '.join(PARAMETERS)})")
    missing = [k for k in PARAMETERS if k not in p]
    if missing:
        raise ValueError(f"p: missing parameter(s) {', '.join(missing)}")
    clean = {k: check_value(k, p[k], "solve") for k in PARAMETERS}  # ParamError is a ValueError
    if isinstance(steps, bool) or not isinstance(steps, (int, np.integer)) or steps < 1:
        raise ValueError(f"steps = {steps!r}: must be an integer >= 1")
    if isinstance(dmax, bool):
        raise ValueError(f"dmax = {dmax!r}: must be a finite number > 0 (m)")
    try:
        d = float(dmax)
    except (TypeError, ValueError):
        raise ValueError(f"dmax = {dmax!r}: must be a finite number > 0 (m)") from None
    if not (math.isfinite(d) and d > 0):
        raise ValueError(f"dmax = {dmax!r}: must be a finite number > 0 (m)")
    if rotations not in ROTATIONS:
        raise ValueError(f"rotations = {rotations!r}: must be one of {', '.join(ROTATIONS)}")
    if broken_tension not in BROKEN_TENSION:
        raise ValueError(f"broken_tension = {broken_tension!r}: must be one of {', '.join(BROKEN_TENSION)}")
    return clean, d, int(steps)


class _Assembly:
    def __init__(self, p, rotations, broken_tension):
        self.p = p
        self.rotations = rotations
        self.broken_tension = broken_tension
        R = p["R"]
        qi, di = _disc_dofs(rotations)
        self.q_names = Q_NAMES[rotations]
        self.scale = np.array([R if n.startswith("w") else 1.0 for n in self.q_names])
        G = np.array([_contact_matrix(c, R) for c in CONTACTS])        # (NC, 3, 18)
        self.B = G[:, :, qi] / self.scale                                # (NC, 3, nq), scaled unknowns
        self.b = G[:, :, di]                                             # (NC, 3)
        self.nq = len(qi)
        self.step = 0

    # --- contact laws ---------------------------------------------------------------------------
    def _law(self, i, g, sp0, wp0, broken):
        """Forces, tangent d f / d g, updated history and flags of contact i at relative displacement g."""
        p, c = self.p, CONTACTS[i]
        R = p["R"]
        du_n, du_s, dw = g
        D = np.zeros((3, 3))
        flags = dict(sliding=False, rolling=False, open=False, capped_lateral=False)
        if c.kind == "lateral":
            comp = cl.lateral_compression(du_n)
            cap = R * p["muL_sigmaL"]
            if comp >= 0:
                FL = float(cl.lateral_force(comp, p["kL"], cap))
                capped = p["kL"] * comp >= cap
                D[0, 0] = 0.0 if capped else p["kL"]   # dFn/d du_n = -dF^L/dcomp * dcomp/d du_n
                flags["capped_lateral"] = bool(capped and comp > 0)
            else:
                FL = 0.0
                flags["open"] = True
            D_el = D.copy()
            if comp >= 0:
                D_el[0, 0] = p["kL"]
            return np.array([-FL, 0.0, 0.0]), D, D_el, sp0, wp0, flags
        stage = "post" if (broken or c.kind == "base") else "pre"
        kn_, ks_, km_ = (p[k] for k in STIFFNESS[(c.kind, stage)])
        if stage == "pre":  # intact bond: linear springs (13), (16)
            Fn, Fs, M = cl.spring_forces(du_n, du_s, dw, kn_, ks_, km_, R)
            D[0, 0], D[1, 1], D[2, 2] = kn_, ks_, km_ * R**2
            return np.array([Fn, Fs, M], dtype=float), D, D.copy(), sp0, wp0, flags
        # frictional contact: (14), (15), (17)
        if c.kind == "bond" and self.broken_tension == "none" and du_n > 0:
            Fn, dFn = 0.0, 0.0
        else:
            Fn, dFn = kn_ * du_n, kn_
        flags["open"] = bool(du_n > 0)
        dlim = -dFn if -Fn > 0 else 0.0      # d max(-Fn, 0) / d du_n
        D[0, 0] = dFn
        Fs_tr = ks_ * (du_s - sp0)
        Fs = float(cl.capped_shear(Fs_tr, Fn, p["mu_s"]))
        lim_s = p["mu_s"] * max(-Fn, 0.0)
        tol_s = 1e-13 * ks_ * (abs(du_s) + abs(sp0) + abs(du_n))  # roundoff of the trial force
        if abs(Fs_tr) > lim_s + tol_s:
            flags["sliding"] = True
            D[1, 0] = math.copysign(1.0, Fs_tr) * p["mu_s"] * dlim if Fs_tr != 0 else 0.0
        else:
            D[1, 1] = ks_
        kr = km_ * R**2
        M_tr = kr * (dw - wp0)
        M = float(cl.capped_moment(M_tr, Fn, p["mu_m"], R))
        lim_m = p["mu_m"] * R * max(-Fn, 0.0)
        tol_m = 1e-13 * kr * (abs(dw) + abs(wp0) + abs(du_n) / R)
        if abs(M_tr) > lim_m + tol_m:
            flags["rolling"] = True
            D[2, 0] = math.copysign(1.0, M_tr) * p["mu_m"] * R * dlim if M_tr != 0 else 0.0
        else:
            D[2, 2] = kr
        # return mapping: the plastic slip / rotation change only where the cap is active (sticking
        # contacts keep theirs exactly, so no roundoff "slip" is booked as dissipation)
        sp1 = du_s - Fs / ks_ if flags["sliding"] else sp0
        wp1 = dw - M / kr if flags["rolling"] else wp0
        D_el = np.diag([dFn, ks_, kr])  # the stick predictor: fallback when D makes K singular
        return np.array([Fn, Fs, M]), D, D_el, sp1, wp1, flags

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
            stage = "post" if (st.broken or c.kind == "base") else "pre"
            kn_, ks_, km_ = (p[k] for k in STIFFNESS[(c.kind, stage)])
            if stage == "pre":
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
        flags = {k: np.zeros(NC, bool) for k in ("sliding", "rolling", "open", "capped_lateral")}
        for i in range(NC):
            f[i], Dt[i], De[i], sp[i], wp[i], fl = self._law(i, g[i], base.sp[i], base.wp[i], broken)
            for k, v in fl.items():
                flags[k][i] = v
        r = np.einsum("cij,ci->j", self.B, f)
        K = np.einsum("cki,ckl,clj->ij", self.B, Dt, self.B)
        K_el = np.einsum("cki,ckl,clj->ij", self.B, De, self.B)
        Fsigned = float(np.einsum("ci,ci->", self.b, f))
        st = _State(Delta, q.copy(), g, f, sp, wp, broken, F=-Fsigned, **flags)
        # every row of r is a force (rotation unknowns are R w); scale: the largest contact force,
        # moment / R or F (all zero only at q = 0, Delta = 0, where r = 0 as well)
        scale = max(np.max(np.abs(f[:, :2])), np.max(np.abs(f[:, 2])) / self.p["R"], abs(Fsigned))
        rmax = float(np.max(np.abs(r)))
        st.residual = rmax / scale if scale > 0 else (0.0 if rmax == 0.0 else math.inf)
        return st, r, K, K_el

    def _suspects(self, st, K=None):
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

    def equilibrate(self, base, Delta, guess, broken):
        """Newton with the consistent tangent from `guess`, safeguarded for the non-smooth laws.

        Each iteration tries the consistent tangent K (or, where K is singular, K + eps K_el with the
        stick-predictor tangent K_el and eps = 1e-10 ... 1), with backtracking on max |residual|; if no
        candidate decreases it, the full consistent step is taken anyway (an active-set change often
        needs one non-monotone step), at most NONMONO times."""
        q = guess.copy()
        best = None
        nonmono = 0
        for it in range(MAXIT + 1):
            st, r, K, K_el = self.evaluate(q, Delta, base, broken)
            cond = np.linalg.cond(K)
            st.cond = float(cond) if math.isfinite(cond) else float("inf")
            st.iterations = it
            if not np.all(np.isfinite(st.f)) or not math.isfinite(st.residual):
                raise SolverError(self.step, self._suspects(st), "non-finite contact forces", Delta)
            if best is None or st.residual < best.residual:
                best = st
            if st.residual <= RES_TOL:
                return st
            if it == MAXIT:
                break
            singular = not math.isfinite(cond) or cond > COND_MAX
            if singular:
                # e.g. disc 4 when both its contacts slide and roll: a kink of the return mapping (a
                # perturbation makes one of them stick) rather than a mechanism -- unless the stick
                # predictor is singular too
                cond_el = np.linalg.cond(K_el)
                if not math.isfinite(cond_el) or cond_el > COND_MAX:
                    raise SolverError(self.step, self._suspects(st, K),
                                      f"singular tangent (condition number {cond:.3g}, stick predictor "
                                      f"{cond_el:.3g}): the assembly is a mechanism for these contact states",
                                      Delta)
                tangents = [K + eps * K_el for eps in (1e-10, 1e-6, 1e-3, 1e-1, 1.0)]
            else:
                tangents = [K, K + 1e-3 * K_el, K_el]
            merit = np.max(np.abs(r))
            step = None
            # trust region: an increment far beyond the displacement scale (say a rotation R w of 10 x
            # the push) is a near-singular direction, not small-displacement physics -- shorten it
            radius = 10.0 * (np.max(np.abs(q)) + abs(Delta))
            for Kt in tangents:
                dq = _shorten(np.linalg.solve(Kt, -r), radius)
                if not np.all(np.isfinite(dq)):
                    continue
                lam = 1.0
                for _ in range(12):
                    r_t = self.evaluate(q + lam * dq, Delta, base, broken)[1]
                    if np.max(np.abs(r_t)) < merit * (1 - 1e-4 * lam):
                        step = lam * dq
                        break
                    lam *= 0.5
                if step is not None:
                    break
            if step is None:
                nonmono += 1
                if nonmono > NONMONO:
                    break
                step = _shorten(np.linalg.solve(tangents[0], -r), radius)
                if not np.all(np.isfinite(step)):
                    raise SolverError(self.step, self._suspects(st), "non-finite Newton increment", Delta)
            q = q + step
        if best is not None and best.residual <= RES_ACCEPT:
            return best
        how = "singular" if best.cond > COND_MAX else f"condition number {best.cond:.3g}"
        raise SolverError(self.step, self._suspects(best),
                          f"Newton did not converge in {it} iterations (best residual "
                          f"{best.residual:.3g} x force scale, consistent tangent {how} there)", Delta)

    def equilibrate_robust(self, base, Delta, guess, broken):
        """equilibrate() from `guess`; on failure retry from guess with the rotations zeroed, from
        half of guess and from the base state (the non-smooth Newton can wander off into states where
        everything slides and rolls); re-raise the first error if every start fails."""
        try:
            return self.equilibrate(base, Delta, guess, broken)
        except SolverError as first:
            rot = self.scale != 1.0
            for g in (np.where(rot, 0.0, guess), 0.5 * guess, base.q.copy()):
                try:
                    return self.equilibrate(base, Delta, g, broken)
                except SolverError:
                    continue
            raise first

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

    def locate(self, st0, st1):
        """Delta in (st0.Delta, st1.Delta] at which the first criterion is met, and the state there."""
        a, ga = st0, self.criterion_values(st0)[0]
        b, gb = st1, self.criterion_values(st1)[0]
        labels = self.criterion_values(st1)[1]
        slow = 0
        for _ in range(200):
            width = b.Delta - a.Delta
            met = gb >= 0
            with np.errstate(divide="ignore", invalid="ignore"):
                t = np.where(met & (gb > ga), ga / (ga - gb), np.inf)
            t = np.clip(t, 0.0, 1.0)
            j = int(np.argmin(t))
            frac = float(t[j]) if math.isfinite(t[j]) else 0.5
            if slow >= 2:
                frac, slow = 0.5, 0
            D = a.Delta + frac * width
            guess = a.q + frac * (b.q - a.q)
            st = self.equilibrate_robust(st0, D, guess, False)
            g = self.criterion_values(st)[0]
            if g.max() <= CRIT_TOL and g.max() >= -CRIT_TOL:
                return st, g, labels
            if g.max() > CRIT_TOL:
                new = (a.Delta, st.Delta)
                b, gb = st, g
            else:
                new = (st.Delta, b.Delta)
                a, ga = st, g
            if abs(new[1] - new[0]) > 0.5 * abs(width):
                slow += 1
            else:
                slow = 0
            if abs(b.Delta - a.Delta) <= 1e-15 * abs(b.Delta):
                return a, ga, labels
        raise SolverError(self.step, "bonds", "breakage point not located to 1e-15 in 200 iterations", b.Delta)


def _shorten(dq, radius):
    size = np.max(np.abs(dq))
    return dq * (radius / size) if size > radius > 0 else dq


def _zero_state(nq):
    z = np.zeros(NC, bool)
    return _State(0.0, np.zeros(nq), np.zeros((NC, 3)), np.zeros((NC, 3)), np.zeros(NC), np.zeros(NC),
                  False, z.copy(), z.copy(), z.copy(), z.copy())


def solve(p: dict, *, dmax: float, steps: int = 200, rotations: str = "free",
          broken_tension: str = "spring", broken_history: str = "reference") -> Curve:
    """Push disc 4 down from Delta = 0 to -dmax in `steps` equal steps; see the module docstring.

    p: the 14 model parameters (params.resolve).  Raises ValueError (naming the key) on bad input and
    SolverError on a singular tangent or non-convergence."""
    p, dmax, steps = _validate(p, dmax, steps, rotations, broken_tension)
    if broken_history not in BROKEN_HISTORY:
        raise ValueError(f"broken_history = {broken_history!r}: must be one of {', '.join(BROKEN_HISTORY)}")
    asm = _Assembly(p, rotations, broken_tension)
    st0 = _zero_state(asm.nq)
    points = [st0]
    kinds = ["step"]
    breakage = None
    q_prev = None
    grid = -dmax * np.arange(steps + 1) / steps
    for k in range(1, steps + 1):
        asm.step = k
        D1 = float(grid[k])
        if q_prev is not None and st0.Delta != q_prev[0]:
            guess = st0.q + (st0.q - q_prev[1]) * (D1 - st0.Delta) / (st0.Delta - q_prev[0])
        else:
            guess = st0.q.copy()
        st1 = asm.equilibrate_robust(st0, D1, guess, st0.broken)
        if not st0.broken and asm.any_met(st1):
            stb, gb, labels = asm.locate(st0, st1)
            met = [labels[i] for i in np.argsort(-gb) if gb[i] >= -1e-9]
            j = int(np.flatnonzero(gb >= gb.max() - 1e-9)[0])  # ties (4-3 / 4-2 by symmetry): first
            # switch the bonds to the post-breakage laws at the same Delta (broken_history: springs from
            # the reference configuration, s^p = w^p = 0, or unstretched at breakage)
            base = _State(stb.Delta, stb.q, stb.g, stb.f, stb.sp.copy(), stb.wp.copy(), True,
                          stb.sliding, stb.rolling, stb.open, stb.capped_lateral)
            for i in BONDS:
                fresh = broken_history == "breakage"
                base.sp[i] = stb.g[i, 1] if fresh else 0.0
                base.wp[i] = stb.g[i, 2] if fresh else 0.0
            sta = asm.equilibrate_robust(base, stb.Delta, stb.q, True)
            points += [stb, sta]
            kinds += ["before", "after"]
            breakage = {"Delta_b": -stb.Delta, "F_b": stb.F, "F_after": sta.F,
                        "criterion": labels[j][1], "contact": labels[j][0],
                        "met": [f"{c}:{crit}" for c, crit in dict.fromkeys(met)],
                        "step": k, "index_before": len(points) - 2, "index_after": len(points) - 1,
                        "sliding_after": [CONTACT_NAMES[i] for i in range(NC) if sta.sliding[i]],
                        "rolling_after": [CONTACT_NAMES[i] for i in range(NC) if sta.rolling[i]],
                        "open_after": [CONTACT_NAMES[i] for i in range(NC) if sta.open[i]],
                        "_reset": (base.sp.copy(), base.wp.copy())}
            q_prev = None
            st0 = sta
            if D1 == stb.Delta:
                continue
            st1 = asm.equilibrate_robust(st0, D1, st0.q, True)
        q_prev = (st0.Delta, st0.q)
        points.append(st1)
        kinds.append("step")
        st0 = st1
    return _curve(asm, points, kinds, breakage, broken_history)


def _curve(asm, points, kinds, breakage, broken_history):
    n = len(points)
    W = np.zeros(n)
    E = np.array([asm.energy(s) for s in points])
    Dfr = np.zeros(n)
    Erel = np.zeros(n)
    imb = np.zeros(n)
    for i in range(1, n):
        s0, s1 = points[i - 1], points[i]
        if kinds[i] == "after":  # the drop at fixed Delta_b: no external work
            W[i] = W[i - 1]
            sp0, wp0 = breakage.pop("_reset")  # history after the switch of laws (not slip)
            d_drop = float(np.sum(s1.f[:, 1] * (s1.sp - sp0) + s1.f[:, 2] * (s1.wp - wp0)))
            Dfr[i] = Dfr[i - 1] + d_drop
            Erel[i] = Erel[i - 1] + (E[i - 1] - E[i] - d_drop)
            breakage.update(E_before=float(E[i - 1]), E_after=float(E[i]), D_drop=d_drop,
                            E_released=float(E[i - 1] - E[i] - d_drop))
        else:
            W[i] = W[i - 1] + 0.5 * (s0.F + s1.F) * (s0.Delta - s1.Delta)
            Dfr[i] = Dfr[i - 1] + float(np.sum(0.5 * (s0.f[:, 1] + s1.f[:, 1]) * (s1.sp - s0.sp)
                                               + 0.5 * (s0.f[:, 2] + s1.f[:, 2]) * (s1.wp - s0.wp)))
            Erel[i] = Erel[i - 1]
        imb[i] = (W[i] - W[i - 1]) - (E[i] - E[i - 1]) - (Dfr[i] - Dfr[i - 1]) - (Erel[i] - Erel[i - 1])
    broken = np.array([[s.broken and CONTACTS[c].kind == "bond" for c in range(NC)] for s in points])
    notes = []
    if asm.broken_tension == "none":
        notes.append("broken_tension='none' applies to the broken bonds only; contacts with disc 1 follow (14)")
    return Curve(
        rotations=asm.rotations, broken_tension=asm.broken_tension, broken_history=broken_history,
        params=dict(asm.p),
        q_names=asm.q_names, contacts=CONTACT_NAMES,
        Delta_push=np.array([-s.Delta for s in points]),
        F=np.array([s.F for s in points]),
        q=np.array([s.q / asm.scale for s in points]),
        forces=np.array([s.f for s in points]),
        broken=broken,
        sliding=np.array([s.sliding for s in points]),
        rolling=np.array([s.rolling for s in points]),
        open=np.array([s.open for s in points]),
        capped_lateral=np.array([s.capped_lateral for s in points]),
        residual=np.array([s.residual for s in points]),
        W_ext=W, E_stored=E, D_friction=Dfr, E_released=Erel, imbalance=imb,
        iterations=np.array([s.iterations for s in points]),
        tangent_cond=np.array([s.cond for s in points]),
        breakage=breakage, notes=notes,
    )
