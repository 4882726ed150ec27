"""What the LAMMPS driver reads back after each increment: positions and rotations of the discs,
the force on disc 4, the bond forces split as contact.py splits them (F^n tension positive, F^s,
M), the paper's criteria, the lateral springs' force, and the average-stress sum of disc 3's cell
from the DEM's own contact forces.

Disc 3's cell (Sec. 3): S = sum_c l_c (x) f_c over the contacts of disc 3, f_c the force on disc 3
(bonds and unbonded contacts alike), l_c from the centre of disc 3 to the contact point, half the
current branch vector (equal discs).  It is LAMMPS's own per-atom virial of disc 3 with the pair and
bond terms only (`compute stress/atom NULL pair bond`, which tallies S = -W = sum_j (x_j - x_3)/2 (x)
f_3j; summed by `compute reduce` over the group of disc 3 and made current at the last step of
every run by the thermo output).  It is passive: tallying the virial changes no force (compute
pair/local is not: pair_style granular's single() re-applies the Coulomb rescale of a sliding
contact's history, which moved the beta = 0.6 run by 3e-7).  Divided by the cell area V of (56),
S_xx and S_yy are the micromechanical average stress (1/V) sum f l that
grainbreak.model.homogenization computes from the solver's forces.
"""

from __future__ import annotations

import numpy as np

from ...model.geometry import CONTACTS, DISC_CENTRES, SQRT3
from .errors import CrosscheckError

__all__ = ["BONDS", "CELL_DISC", "Probe", "criterion_values", "lateral_force"]

BONDS = tuple(c for c in CONTACTS if c.kind == "bond")
#: the disc whose cell Sec. 3 homogenizes (Fig. 4: the element through the centre of disc 3)
CELL_DISC = 3


class Probe:
    """Reads the state the driver needs from LAMMPS after each increment (computes defined by the
    engine's setup: bforce, batoms, cellsum; fix hold4)."""

    def __init__(self, lmp, p):
        self.lmp, self.p = lmp, p
        from lammps import LMP_STYLE_GLOBAL, LMP_STYLE_LOCAL, LMP_TYPE_ARRAY, LMP_TYPE_VECTOR

        self.G, self.Lo, self.A, self.V = LMP_STYLE_GLOBAL, LMP_STYLE_LOCAL, LMP_TYPE_ARRAY, LMP_TYPE_VECTOR
        self.y4_0 = DISC_CENTRES[4][1] * SQRT3 * p["R"]
        self.Kb = p["k1m"] * p["R"] ** 2

    def atoms(self):
        n = self.lmp.extract_global("nlocal")
        if n != 6:
            raise CrosscheckError(f"LAMMPS lost atoms: {n} of 6 left (unstable time step?)")
        ids = np.array(self.lmp.numpy.extract_atom("id")[:n])
        order = np.argsort(ids)
        x = np.array(self.lmp.numpy.extract_atom("x")[:n])[order]
        q = np.array(self.lmp.numpy.extract_atom("quat")[:n])[order]
        theta = 2.0 * np.arctan2(q[:, 3], q[:, 0])   # rotation about z (2D)
        if not np.all(np.isfinite(x)):
            raise CrosscheckError("LAMMPS positions are not finite (unstable time step?)")
        return {i + 1: x[i, :2] for i in range(6)}, {i + 1: float(theta[i]) for i in range(6)}

    def state(self, bonded):
        x, th = self.atoms()
        Delta = self.y4_0 - float(x[4][1])
        F = float(self.lmp.extract_fix("hold4", self.G, self.V, 1))
        out = {"Delta": Delta, "F": F, "x": x, "theta": th, "cell_sum_lf": self.cell_sum()}
        if bonded:
            out["bonds"] = self.bonds(x, th)
        return out

    def bonds(self, x, th):
        f = self.lmp.numpy.extract_compute("bforce", self.Lo, self.A)
        ab = self.lmp.numpy.extract_compute("batoms", self.Lo, self.A)
        if f is None or ab is None or len(f) != len(BONDS):
            raise CrosscheckError(f"expected {len(BONDS)} bonds, LAMMPS reports {0 if f is None else len(f)}")
        f, ab = np.atleast_2d(np.array(f)), np.atleast_2d(np.array(ab)).astype(int)
        res = {}
        for c in BONDS:
            row = [k for k in range(len(ab)) if {ab[k, 0], ab[k, 1]} == {c.a, c.b}]
            if len(row) != 1:
                raise CrosscheckError(f"bond {c.name} not found in LAMMPS's bond list")
            k = row[0]
            d = x[c.a] - x[c.b]
            n = d / np.linalg.norm(d)
            t = np.array([n[1], -n[0]])
            sign = -1.0 if ab[k, 0] == c.a else 1.0   # the vector is the force on the bond's first atom
            Fn = sign * float(f[k, :2] @ n)            # tension positive (contact.py)
            Fs = sign * float(f[k, :2] @ t)
            M = self.Kb * (th[c.a] - th[c.b])
            res[c.name] = (Fn, Fs, M)
        return res

    def cell_sum(self):
        """[S_xx, S_yy, S_xy] of disc 3's cell, S = sum_c l_c (x) f_c (N m; the module docstring)."""
        v = self.lmp.extract_compute("cellsum", self.G, self.V)
        return [float(v[i]) for i in range(3)]


def criterion_values(bonds, p):
    """g = value / strength - 1 of each criterion at each bond (met when g >= 0), Sec. 2.2."""
    out = {}
    for name, (Fn, Fs, M) in bonds.items():
        out[(name, "tension")] = Fn / p["C_N"] - 1.0
        out[(name, "shear")] = abs(Fs) / p["C_S"] - 1.0
        out[(name, "moment")] = abs(M) / p["M_C"] - 1.0
    return out


def lateral_force(s, p):
    """Compressive force kL (du)^L of the lateral springs, from LAMMPS's overlaps (the cap check)."""
    R, x = p["R"], s["x"]
    out = 0.0
    for a, b in ((5, 3), (6, 2)):
        overlap = 2 * R - float(np.linalg.norm(x[a] - x[b]))
        out = max(out, p["kL"] * max(overlap, 0.0))
    return out
