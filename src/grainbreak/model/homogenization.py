"""Sec. 3: the continuum element through the centre of disc 3 (Fig. 4) -- strains, internal
variables and stresses of the assembly's loading path.

Strains (44)-(45): eps1 = u_x(3)/2R, eps2 = u_y(3)/L (tension positive; `eps1_sign` chooses the
other reading of (44), lateral expansion positive; `eps2_gauge` the gauge L = 2R as printed or
sqrt(3) R, the vertical centre spacing of discs 3 and 4); eps_v = (eps1 + eps2)/2 as Sec. 4 defines it
or the areal strain eps1 + eps2 (`volumetric_strain`).  The elastic strain entering (56)
(`internal_variables`), written with the *elastic* contact displacements of the path (force / current
stiffness, separation positive as (8) and (20)):

paper_50_51 -- the paper's steps:
  (50)        eps1 - eps1^pn = f^L / (2 R k^L)      (theta = pi/2: contact with 5; `fL_sign`: f^L the
              separation-positive normal force of 5-3 as (8) needs for the printed sign, or F^L of (18))
  (51)        eps2 - eps2^pn = [du^en(4-3)/2R - (eps1 - eps1^pn) sin^2 t43] / cos^2 t43
  (52), (54)  X = (eps2 - eps2^pt) - (eps1 - eps1^pt) = [du^et(4-3) - c R dw^e(4-3)] / (R sin 2 t43)
  (53), (55)  the same from the contact with disc 1 (choice `tangential_from`)
zero -- eps^p = 0: e1 = eps1, e2 = eps2, X = eps2 - eps1.
least_squares -- the homogeneous field (e1, e2, X) that fits all four contacts of disc 3 best
  (du^en / 2R = e1 sin^2 th + e2 cos^2 th, du^et - c R dw^e = R X sin 2 th at each contact angle th);
  eps^p = the same fit of the total minus that of the elastic contact displacements (0 where nothing slides).

with t43 = -arcsin((R - u_x(3))/2R) (51), t13 = pi + arcsin((R - u_x(3))/2R) (53), and c = 1 - 2 s the
factor of the 2 R^2 kappa.n term of (9) when omega is taken the fraction s of the way from the centre of
b to that of a (`omega_at`: c = 1 at the centre of b, as printed).  (54)-(55) fix only the combination X,
which is all that sigma_d needs.  The stress of (56) in principal axes, with Phi = N/(2 pi):

  sigma_1 = C [kn (3 e1 + e2) - kt X],  sigma_2 = C [kn (e1 + 3 e2) + kt X],  C = N R^2 / (4 V)

or (`fabric` disc3) the stress of (11) with Phi the four Dirac masses of disc 3's contacts (N is then
4 by construction), with the term a non-centrosymmetric Phi adds, (2 R^3 kt / V) kappa^e_k sum t_i n_j
n_k, kappa^e from (52)-(53).  Beside it, the micromechanical average stress of disc 3's cell as DEM
codes compute it, sigma_ij = (1/V) sum_c f_i l_j over the contacts of disc 3 (f on disc 3, l from its
centre to the contact point).  N, V and which stiffness enters (56) are named choices (config `sec3`).
"""

from __future__ import annotations

import math

import numpy as np

from ..core.errors import NumericalError
from .choices import OMEGA_AT_FACTOR
from .geometry import CONTACTS
from .route import contact_displacements, contact_stiffness, states

__all__ = ["cell_area", "contact_displacements", "disc3_view", "element", "along_curve", "along_events",
           "closed_form_path", "gauge_2", "kappa_elastic", "fabric_stress"]


def cell_area(sec3, R):
    """V of (56): the hexagonal cell 2 sqrt(3) R^2, or the area (m^2) given as config `sec3.cell_area`."""
    return 2 * math.sqrt(3) * R**2 if sec3["cell_area"] == "hexagonal" else float(sec3["cell_area"])


def gauge_2(sec3, R):
    """The gauge length of (45): 2R as printed, or sqrt(3) R (choice eps2_gauge)."""
    return 2 * R if sec3["eps2_gauge"] == "2R" else math.sqrt(3) * R


def _elastic(forces, broken, p):
    """Elastic (du_n, du_s, dw) of every contact: force / current stiffness (0 where no spring)."""
    R = p["R"]
    out = {}
    for c in CONTACTS:
        kn, ks, km = contact_stiffness(c, broken, p)
        Fn, Fs, M = forces[c.name]
        out[c.name] = (Fn / kn if kn else 0.0, Fs / ks if ks else 0.0, M / (km * R**2) if km else 0.0)
    return out


def disc3_view(rel, u3x, R):
    """Disc 3's contacts seen from disc 3, as Sec. 3 writes them: {neighbour: (theta, du_n, du_s, dw)}
    with n = (-sin theta, cos theta) from the centre of 3 and dw = omega_neighbour - omega_3 ((22))."""
    s = (R - u3x) / (2 * R)
    t43, t13 = -math.asin(s), math.pi + math.asin(s)
    return {"4": (t43, *rel["4-3"]), "1": (t13, rel["3-1"][0], rel["3-1"][1], -rel["3-1"][2]),
            "5": (math.pi / 2, rel["5-3"][0], 0.0, 0.0),
            "2": (-math.pi / 2, rel["3-2"][0], rel["3-2"][1], -rel["3-2"][2])}


def _fit(view, R, c):
    """Least-squares homogeneous (e1, e2, X) over disc 3's contacts (see the module docstring)."""
    rows = [(math.sin(th) ** 2, math.cos(th) ** 2) for th, *_ in view.values()]
    rhs = [dn / (2 * R) for _, dn, _, _ in view.values()]
    (e1, e2), *_ = np.linalg.lstsq(np.array(rows), np.array(rhs), rcond=None)
    w = [math.sin(2 * th) for th, *_ in view.values()]
    X = sum(wi * (ds - c * R * dw) / R for wi, (_, _, ds, dw) in zip(w, view.values())) / sum(wi * wi for wi in w)
    return float(e1), float(e2), float(X)


def kappa_elastic(view, R):
    """kappa - kappa^p from the elastic rotations of 4-3 and 1-3 ((52), (53))."""
    (t43, _, _, w4), (t13, _, _, w1) = view["4"], view["1"]
    A = np.array([[-math.sin(t43), math.cos(t43)], [-math.sin(t13), math.cos(t13)]]) * 2 * R
    return np.linalg.solve(A, np.array([w4, w1]))


def fabric_stress(thetas, e1, e2, X, kn, kt, R, V, c=0.0, kappa=(0.0, 0.0)):
    """(11) with Phi = Dirac masses at the contact angles `thetas` (n = (-sin, cos), t = (cos, sin)): the
    2 x 2 stress for elastic strains e1, e2 (principal axes) and tangential combination X, plus the
    coupling (2 R^3 kt / V) c kappa_k sum t_i n_j n_k that a non-centrosymmetric Phi adds."""
    sig = np.zeros((2, 2))
    kap = np.asarray(kappa, dtype=float)
    for th in thetas:
        n, t = np.array((-math.sin(th), math.cos(th))), np.array((math.cos(th), math.sin(th)))
        sig += 2 * R**2 / V * (kn * (e1 * n[0] ** 2 + e2 * n[1] ** 2) * np.outer(n, n)
                               + kt * X * math.sin(2 * th) / 2 * np.outer(t, n))
        sig += 2 * R**3 / V * kt * c * float(kap @ n) * np.outer(t, n)
    return sig


def element(p, sec3, u3x, u3y, forces, broken, Delta_push, total=None):
    """Strains and stresses of the element at one point of a path.

    forces: {contact: (F^n, F^s, M)} (separation-positive F^n); broken: bonds broken at this point;
    total: {contact: (du_n, du_s, dw)} the total contact displacements (for the plastic part of the
    least-squares reading; elastic = total where not given).  Returns a dict of eps1, eps2, eps_v, the
    elastic combinations e1_n, e2_n, X_t, the internal variables eps1_p, eps2_p, X_p (strain minus
    elastic part), sigma (56) and sigma_avg."""
    R = p["R"]
    V = cell_area(sec3, R)
    N = sec3["contacts_per_particle"]
    iv = sec3["internal_variables"]
    if p["kL"] == 0 and iv != "zero":
        raise NumericalError("Sec. 3 (50) needs k^L > 0: eps1^pn = eps1 - f^L / (2 R k^L) is undefined without a "
                             "lateral spring (kL = 0); the closed form and the solvers are defined there, Sec. 3 is not")
    el = _elastic(forces, broken, p)
    sign = 1.0 if sec3["eps1_sign"] == "literal" else -1.0
    eps1, eps2 = sign * u3x / (2 * R), u3y / gauge_2(sec3, R)
    c = OMEGA_AT_FACTOR[sec3["omega_at"]]
    view = disc3_view(el, u3x, R)
    (t43, _, s43, w43), (t13, _, s13, w13) = view["4"], view["1"]
    X43 = (s43 - c * R * w43) / (R * math.sin(2 * t43))  # (52), (54)
    X13 = (s13 - c * R * w13) / (R * math.sin(2 * t13))  # (53), (55)
    p1 = p2 = pX = 0.0
    if iv == "paper_50_51":
        fL_over_kL = el["5-3"][0] if sec3["fL_sign"] == "separation_positive" else -el["5-3"][0]
        e1 = fL_over_kL / (2 * R)  # (50)
        e2 = (el["4-3"][0] / (2 * R) - e1 * math.sin(t43) ** 2) / math.cos(t43) ** 2  # (51)
        X = {"4-3": X43, "1-3": X13, "mean": (X43 + X13) / 2}[sec3["tangential_from"]]
        p1, p2, pX = eps1 - e1, eps2 - e2, (eps2 - eps1) - X
    elif iv == "zero":
        e1, e2, X = eps1, eps2, eps2 - eps1
    else:
        e1, e2, X = _fit(view, R, c)
        if total is not None:
            f1, f2, fX = _fit(disc3_view(total, u3x, R), R, c)
            p1, p2, pX = f1 - e1, f2 - e2, fX - X
    if sec3["stiffness_in_56"] == "current" and not broken:
        kn, kt = p["k1n"], p["k1s"]
    else:
        kn, kt = p["k2n"], p["k2s"]
    if sec3["fabric"] == "isotropic":
        C = N * R**2 / (4 * V)
        s1 = C * (kn * (3 * e1 + e2) - kt * X)
        s2 = C * (kn * (e1 + 3 * e2) + kt * X)
    else:
        sf = fabric_stress([v[0] for v in view.values()], e1, e2, X, kn, kt, R, V, c, kappa_elastic(view, R))
        s1, s2 = float(sf[0, 0]), float(sf[1, 1])
    # micromechanical average stress of disc 3's cell
    sig = np.zeros((2, 2))
    for cn in CONTACTS:
        if 3 not in (cn.a, cn.b):
            continue
        n = np.array(cn.normal())
        t = np.array((n[1], -n[0]))
        Fn, Fs, _ = forces[cn.name]
        f_on_b = Fn * n + Fs * t
        f, l = (f_on_b, R * n) if cn.b == 3 else (-f_on_b, -R * n)
        sig += np.outer(f, l) / V
    eps_v = (eps1 + eps2) / 2 if sec3["volumetric_strain"] == "half_trace" else eps1 + eps2
    return {"Delta": Delta_push, "eps1": eps1, "eps2": eps2, "eps_v": eps_v,
            "e1_n": e1, "e2_n": e2, "X_t": X, "X_t_43": X43, "X_t_13": X13,
            "eps1_p": p1, "eps2_p": p2, "X_p": pX,
            "sigma1": s1, "sigma2": s2, "sigma_d": (s2 - s1) / 2,
            "sigma_avg": sig.tolist(), "sigma_d_avg": (sig[1, 1] - sig[0, 0]) / 2}


def along_curve(curve, sec3):
    """element() at every point of a solver Curve."""
    p = curve.params
    names = list(curve.q_names)
    out = []
    for i in range(len(curve.F)):
        forces = {c: tuple(curve.forces[i][k]) for k, c in enumerate(curve.contacts)}
        q = dict(zip(names, curve.q[i]))
        disp = {d: (q.get(f"ux{d}", 0.0), q.get(f"uy{d}", 0.0), q.get(f"w{d}", 0.0)) for d in range(1, 7)}
        disp[4] = (0.0, -float(curve.Delta_push[i]), q.get("w4", 0.0))
        out.append(element(p, sec3, q["ux3"], q["uy3"], forces, bool(curve.broken[i].any()),
                           float(curve.Delta_push[i]), total=contact_displacements(disp, p["R"])))
    return out


def along_events(path, sec3, per_segment=0):
    """element() along an event-driven path (grainbreak.solve.events.EventPath): exact at every event
    point, from the path's own state (disc 3's displacement, every contact's forces); with
    per_segment > 0 also at that many equally spaced points inside each segment between two points of
    different Delta, where q and the forces are affine in Delta (the contact modes are fixed), so the
    state there is exact too.  The breakage point appears twice (before / after re-equilibration).
    Returns (points, index): index[k] is the position in points of the path's k-th point."""
    p = path.params
    names = list(path.q_names)
    ix, iy = names.index("ux3"), names.index("uy3")
    out, index = [], []

    def at(D, q, f, broken):
        forces = {c: tuple(float(v) for v in f[k]) for k, c in enumerate(path.contacts)}
        qd = dict(zip(names, (float(x) for x in q)))
        disp = {d: (qd.get(f"ux{d}", 0.0), qd.get(f"uy{d}", 0.0), qd.get(f"w{d}", 0.0)) for d in range(1, 7)}
        disp[4] = (0.0, -float(D), qd.get("w4", 0.0))
        out.append(element(p, sec3, float(q[ix]), float(q[iy]), forces, bool(broken), float(D),
                           total=contact_displacements(disp, p["R"])))

    D, Q, Fc, B = path.Delta_push, path.q, path.forces, path.broken
    for k in range(len(D)):
        if k and per_segment and D[k] > D[k - 1]:
            for j in range(1, per_segment + 1):
                w = j / (per_segment + 1)
                at(D[k - 1] + w * (D[k] - D[k - 1]), Q[k - 1] + w * (Q[k] - Q[k - 1]),
                   Fc[k - 1] + w * (Fc[k] - Fc[k - 1]), B[k])
        index.append(len(out))
        at(D[k], Q[k], Fc[k], B[k])
    return out, index


def closed_form_path(p, sec3, res, per_segment=0):
    """The paper's route (closed form; grainbreak.model.route.states) through the element: the elastic
    rise (per_segment points inside it), and at Delta_b the post-breakage springs at the same
    displacements plus the energy-balance rotations of (38).  res: a closedform.Breakage.  Points: the
    origin, the rise, Delta_b before and after breakage."""
    return [element(p, sec3, -st["u"], st["v"], st["forces"], st["broken"], st["Delta_push"], total=st["total"])
            for st in states(p, res, per_segment)]
