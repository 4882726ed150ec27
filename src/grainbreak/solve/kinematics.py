"""Kinematics of the assembly for the solvers: (du_n, du_s, dw) of every contact as a linear map of
the unknowns q and the prescribed Delta, built from contact.normal_shear / relative_rotation
evaluated on unit displacements (they are linear).

Disc 4's centre is fixed in x and moved by Delta in y, disc 1's centre is fixed, the lateral discs
5 and 6 are fixed and do not rotate (Sec. 2.1).  Unknowns:

    q = (ux2, uy2, ux3, uy3)                  rotations="locked" (the paper's kinematics, omega = 0)
    q = (ux2, uy2, ux3, uy3, w1, w2, w3, w4)  rotations="free"   (boundary condition 3 of Sec. 2.1)

Rotation unknowns are scaled by R (every row of the residual is then a force).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..model import contact as cl
from ..model.geometry import CONTACTS

__all__ = ["Q_NAMES", "disc_dofs", "contact_matrix", "Kinematics", "kinematics"]

Q_NAMES = {"locked": ("ux2", "uy2", "ux3", "uy3"),
           "free": ("ux2", "uy2", "ux3", "uy3", "w1", "w2", "w3", "w4")}


def disc_dofs(rotations):
    """Index of each unknown and of Delta in the 18 disc DOFs (ux, uy, w) of discs 1..6."""
    idx = {}
    for d in range(1, 7):
        for j, name in enumerate(("ux", "uy", "w")):
            idx[f"{name}{d}"] = 3 * (d - 1) + j
    return [idx[n] for n in Q_NAMES[rotations]], idx["uy4"]


def contact_matrix(c, R):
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


class Kinematics:
    """B (NC, 3, nq) and b (NC, 3) with g = B q + b Delta for scaled unknowns q; scale per unknown."""

    def __init__(self, R, rotations):
        qi, di = disc_dofs(rotations)
        self.q_names = Q_NAMES[rotations]
        self.scale = np.array([R if n.startswith("w") else 1.0 for n in self.q_names])
        G = np.array([contact_matrix(c, R) for c in CONTACTS])        # (NC, 3, 18)
        self.B = G[:, :, qi] / self.scale                               # (NC, 3, nq), scaled unknowns
        self.b = G[:, :, di]                                            # (NC, 3)
        self.BT = np.ascontiguousarray(self.B.transpose(0, 2, 1))
        self.nq = len(qi)
        for a in (self.B, self.b, self.BT, self.scale):
            a.setflags(write=False)


@lru_cache(maxsize=64)
def kinematics(R: float, rotations: str) -> Kinematics:
    """The kinematic matrices depend on (R, rotations) only: built once per pair (read-only)."""
    return Kinematics(R, rotations)
