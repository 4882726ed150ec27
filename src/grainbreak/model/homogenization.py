"""Sec. 3: the continuum element through the centre of disc 3 (Fig. 4) -- strains, internal
variables and stresses of the assembly's loading path.

Strains (44)-(45): eps1 = u_x(3)/2R, eps2 = u_y(3)/2R (tension positive; `eps1_sign` chooses the
other reading of (44), lateral expansion positive).  The internal variables follow the paper's
steps, written with the *elastic* contact displacements of the path (force / current stiffness,
separation positive as (8) and (20)):

  (50)        eps1 - eps1^pn = du^en(5-3) / 2R                         (theta = pi/2: contact with 5)
  (51)        eps2 - eps2^pn = [du^en(4-3)/2R - (eps1 - eps1^pn) sin^2 t43] / cos^2 t43
  (52), (54)  X = (eps2 - eps2^pt) - (eps1 - eps1^pt) = [du^et(4-3) - R dw^e(4-3)] / (R sin 2 t43)
  (53), (55)  the same from the contact with disc 1 (choice `tangential_from`)

with t43 = -arcsin((R - u_x(3))/2R) (51) and t13 = pi + arcsin((R - u_x(3))/2R) (53).  (54)-(55)
fix only the combination X, which is all that sigma_d needs.  The stress of (56) in principal axes,
with Phi = N/(2 pi):

  sigma_1 = C [kn (3 e1 + e2) - kt X],  sigma_2 = C [kn (e1 + 3 e2) + kt X],  C = N R^2 / (4 V)

(e_i = eps_i - eps_i^pn).  Beside it, the micromechanical average stress of disc 3's cell as DEM codes
compute it, sigma_ij = (1/V) sum_c f_i l_j over the contacts of disc 3 (f on disc 3, l from its centre
to the contact point).  N, V and which stiffness enters (56) are named choices (config `sec3`).
"""

from __future__ import annotations

import math

import numpy as np

from ..core.errors import NumericalError
from . import contact as cl
from .geometry import CONTACTS
from .stiffness import STIFFNESS, stage

__all__ = ["cell_area", "contact_displacements", "element", "along_curve", "along_events", "closed_form_path"]


def cell_area(sec3, R):
    return 2 * math.sqrt(3) * R**2 if sec3["cell_area"] == "hexagonal" else float(sec3["cell_area"])


def contact_displacements(disp, R):
    """(du_n, du_s, dw) of every contact for disc displacements disp[d] = (ux, uy, w) ((19)-(22))."""
    out = {}
    for c in CONTACTS:
        (uxa, uya, wa), (uxb, uyb, wb) = disp[c.a], disp[c.b]
        du_n, du_s = cl.normal_shear((uxa, uya), (uxb, uyb), wa, wb, c.normal(), R)
        out[c.name] = (du_n, du_s, cl.relative_rotation(wa, wb))
    return out


def _stiff(c, broken, p):
    """(kn, ks, km) of contact c (grainbreak.model.stiffness); 1 where the law has no such spring."""
    return tuple(p[k] if k else 1.0 for k in STIFFNESS[(c.kind, stage(broken))])


def element(p, sec3, u3x, u3y, forces, broken, Delta_push):
    """Strains and stresses of the element at one point of a path.

    forces: {contact: (F^n, F^s, M)} (separation-positive F^n); broken: bonds broken at this point.
    Returns a dict of eps1, eps2, eps_v, the internal-variable combinations, sigma (56) and sigma_avg.
    """
    R = p["R"]
    V = cell_area(sec3, R)
    N = sec3["contacts_per_particle"]
    if p["kL"] == 0:
        raise NumericalError("Sec. 3 (50) needs k^L > 0: eps1^pn = eps1 - f^L / (2 R k^L) is undefined without a "
                             "lateral spring (kL = 0); the closed form and the solvers are defined there, Sec. 3 is not")
    el = {}
    for c in CONTACTS:
        kn, ks, km = _stiff(c, broken, p)
        Fn, Fs, M = forces[c.name]
        el[c.name] = (Fn / kn, Fs / ks, M / (km * R**2))
    sign = 1.0 if sec3["eps1_sign"] == "literal" else -1.0
    eps1, eps2 = sign * u3x / (2 * R), u3y / (2 * R)
    s = (R - u3x) / (2 * R)
    t43, t13 = -math.asin(s), math.pi + math.asin(s)
    e1 = el["5-3"][0] / (2 * R)  # (50)
    e2 = (el["4-3"][0] / (2 * R) - e1 * math.sin(t43) ** 2) / math.cos(t43) ** 2  # (51)
    X43 = (el["4-3"][1] - R * el["4-3"][2]) / (R * math.sin(2 * t43))  # (52), (54)
    # (53), (55): disc 1 seen from disc 3 (a = 1, b = 3): du_s is symmetric in a, b; dw changes sign
    X13 = (el["3-1"][1] - R * -el["3-1"][2]) / (R * math.sin(2 * t13))
    X = {"4-3": X43, "1-3": X13, "mean": (X43 + X13) / 2}[sec3["tangential_from"]]
    if sec3["stiffness_in_56"] == "current" and not broken:
        kn, kt = p["k1n"], p["k1s"]
    else:
        kn, kt = p["k2n"], p["k2s"]
    C = N * R**2 / (4 * V)
    s1 = C * (kn * (3 * e1 + e2) - kt * X)
    s2 = C * (kn * (e1 + 3 * e2) + kt * X)
    # micromechanical average stress of disc 3's cell
    sig = np.zeros((2, 2))
    for c in CONTACTS:
        if 3 not in (c.a, c.b):
            continue
        n = np.array(c.normal())
        t = np.array((n[1], -n[0]))
        Fn, Fs, _ = forces[c.name]
        f_on_b = Fn * n + Fs * t
        f, l = (f_on_b, R * n) if c.b == 3 else (-f_on_b, -R * n)
        sig += np.outer(f, l) / V
    return {"Delta": Delta_push, "eps1": eps1, "eps2": eps2, "eps_v": (eps1 + eps2) / 2,
            "e1_n": e1, "e2_n": e2, "X_t": X, "X_t_43": X43, "X_t_13": X13,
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
        out.append(element(p, sec3, q["ux3"], q["uy3"], forces, bool(curve.broken[i].any()),
                           float(curve.Delta_push[i])))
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
        out.append(element(p, sec3, float(q[ix]), float(q[iy]), forces, bool(broken), float(D)))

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
    """The paper's route (closed form): elastic rise with u = K1e Delta, v = K2e Delta, then at Delta_b
    the post-breakage springs at the same displacements plus the energy-balance rotations of (38)
    (discs 4, 1 clockwise by theta_b, disc 3 counter-clockwise).  res: a closedform.Breakage.
    Points: the origin, per_segment points inside the rise, Delta_b before and after breakage."""
    if res.Delta_b is None:
        return []
    R = p["R"]
    pts = []
    rise = [(res.Delta_b * j / (per_segment + 1), False) for j in range(per_segment + 1)]
    for D_push, broken in rise + [(res.Delta_b, False), (res.Delta_b, True)]:
        D = -D_push
        u, v = res.K1e * D, res.K2e * D
        th = (res.theta_b or 0.0) if broken else 0.0
        disp = {1: (0.0, 0.0, 0.0), 2: (u, v, 0.0), 3: (-u, v, 0.0), 4: (0.0, D, 0.0), 5: (0.0, 0.0, 0.0),
                6: (0.0, 0.0, 0.0)}
        rel = contact_displacements(disp, R)  # translations only, as (39)-(43) keep them
        dw38 = {"4-3": -2 * th, "3-1": 2 * th}  # (38): the only relative rotations the paper counts
        forces = {}
        for c in CONTACTS:
            kn, ks, km = _stiff(c, broken, p)
            du_n, du_s, _ = rel[c.name]
            if c.kind == "lateral":
                forces[c.name] = (kn * du_n, 0.0, 0.0)
            else:
                forces[c.name] = (kn * du_n, ks * du_s, km * R**2 * dw38.get(c.name, 0.0))
        pts.append(element(p, sec3, -u, v, forces, broken, D_push))
    return pts
