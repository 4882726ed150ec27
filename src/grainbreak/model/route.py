"""The paper's route through breakage as disc states (Sec. 2.4): the elastic rise u = K1e Delta,
v = K2e Delta of (35), then at Delta_b the post-breakage springs at the *same* displacements (42) plus
the energy-balance rotations of (38) (discs 4, 1 clockwise by theta_b, disc 3 counter-clockwise),
which the paper counts in the moment springs of 4-3 and 3-1 only (choice paper_38 of (40)).

Beside the states: the net generalized force every disc receives from its contacts (the equilibrium
residual of a state; zero on a free disc in equilibrium) and the stored energy of a state.  Used by
the Sec. 3 homogenization (grainbreak.model.homogenization) and the mechanics audit.
"""

from __future__ import annotations

from . import contact as cl
from .geometry import CONTACTS, tangent
from .stiffness import STIFFNESS, stage

__all__ = ["contact_displacements", "contact_stiffness", "states", "disc_balance", "stored_energy"]


def contact_displacements(disp, R):
    """(du_n, du_s, dw) of every contact for disc displacements disp[d] = (ux, uy, w) ((19)-(22))."""
    out = {}
    for c in CONTACTS:
        (uxa, uya, wa), (uxb, uyb, wb) = disp[c.a], disp[c.b]
        du_n, du_s = cl.normal_shear((uxa, uya), (uxb, uyb), wa, wb, c.normal(), R)
        out[c.name] = (du_n, du_s, cl.relative_rotation(wa, wb))
    return out


def contact_stiffness(c, broken, p):
    """(kn, ks, km) of contact c (grainbreak.model.stiffness); 0 where the law has no such spring."""
    return tuple(p[k] if k else 0.0 for k in STIFFNESS[(c.kind, stage(broken))])


def states(p, res, per_segment=0):
    """The points of the paper's route: the origin, per_segment points inside the (linear) rise, just
    before and just after breakage.

    res: a closedform.Breakage with Delta_b.  Each point: Delta_push, broken, theta, u, v, disp (disc
    displacements), total (every contact's (du_n, du_s, dw) as the route counts them: translations
    frozen, the (38) rotations in 4-3 and 3-1 only) and forces (F^n separation positive, F^s, M)."""
    if res.Delta_b is None:
        return []
    R = p["R"]
    out = []
    rise = [(res.Delta_b * j / (per_segment + 1), False) for j in range(per_segment + 1)]
    for D_push, broken in rise + [(res.Delta_b, False), (res.Delta_b, True)]:
        D = -D_push
        u, v = res.K1e * D, res.K2e * D
        th = (res.theta_b or 0.0) if broken else 0.0
        disp = {1: (0.0, 0.0, 0.0), 2: (u, v, 0.0), 3: (-u, v, 0.0), 4: (0.0, D, 0.0), 5: (0.0, 0.0, 0.0),
                6: (0.0, 0.0, 0.0)}
        rel = contact_displacements(disp, R)  # translations only, as (39)-(43) keep them
        dw38 = {"4-3": -2 * th, "3-1": 2 * th}  # (38): the only relative rotations the paper counts
        total, forces = {}, {}
        for c in CONTACTS:
            kn, ks, km = contact_stiffness(c, broken, p)
            du_n, du_s, _ = rel[c.name]
            dw = dw38.get(c.name, 0.0)
            total[c.name] = (du_n, du_s if c.kind != "lateral" else 0.0, dw)
            forces[c.name] = cl.spring_forces(du_n, total[c.name][1], dw, kn, ks, km, R)
        out.append({"Delta_push": D_push, "broken": broken, "theta": th, "u": u, "v": v, "disp": disp,
                    "total": total, "forces": forces})
    return out


def disc_balance(forces, R):
    """Net force and moment {disc: (F_x, F_y, M)} that each disc receives from its contacts: minus the
    gradient of the stored energy in the disc's (u_x, u_y, omega), i.e. F^n n + F^s t and -R F^s + M on
    disc b of a contact a-b, the opposite force and -R F^s - M on disc a (n from b towards a)."""
    net = {d: [0.0, 0.0, 0.0] for d in range(1, 7)}
    for c in CONTACTS:
        Fn, Fs, M = forces[c.name]
        n = c.normal()
        t = tangent(n)
        fx, fy = Fn * n[0] + Fs * t[0], Fn * n[1] + Fs * t[1]
        for d, sgn, moment in ((c.b, 1.0, -R * Fs + M), (c.a, -1.0, -R * Fs - M)):
            net[d][0] += sgn * fx
            net[d][1] += sgn * fy
            net[d][2] += moment
    return {d: tuple(v) for d, v in net.items()}


def stored_energy(p, total, broken):
    """Free energy of the linear springs at contact displacements total (the route's psi, (39)/(40))."""
    E = 0.0
    for c in CONTACTS:
        kn, ks, km = contact_stiffness(c, broken, p)
        E += cl.spring_energy(*total[c.name], kn, ks, km, p["R"])
    return float(E)
