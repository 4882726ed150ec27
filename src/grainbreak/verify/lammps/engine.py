"""Independent cross-check: the six-disc assembly simulated by LAMMPS (issue #7).

Our derivation, closed form and solvers share `geometry` and `contact`; this module runs the same
assembly in a DEM engine we did not write (LAMMPS, PyPI wheel `lammps`, MPI from PyPI `mpich`) and
compares it with `solver.solve`.

The LAMMPS model (every coefficient from the 14 model parameters, see `lammps_coefficients`):

* 2D (`dimension 2`, `fix enforce2d`), six discs of radius R exactly touching in the reference
  configuration of `geometry.DISC_CENTRES`; atom style bpm/sphere, integrated by
  `fix nve/bpm/sphere disc` (discs 1-4; 5 and 6 are not integrated: fixed, no rotation).
* the grain 2-3-4: `bond_style bpm/rotational smooth no` (Wang 2009): Kr = k1n (normal), Ks = k1s
  (shear; the bond shear displacement is r (phi - (w_a + w_b)/2) ~ (19)'s (du)^s), Kb = k1m R^2
  (bending torque Kb (w_a - w_b) = (16)), Kt = Kb (twist, unused in 2D), no bond damping, breaking
  thresholds 1e30 (LAMMPS's own rule sums the ratios of the criteria; the paper's C_N, C_S, M_C are
  checked here, in the driver, after every increment, and all three bonds are deleted there with
  `delete_bonds ... remove special`, so the pair style takes over).
* unbonded contacts: `pair_style granular`, `hooke k2n 0` (F^n = k2n overlap, no tension),
  `tangential linear_history k2s 0 mu_s` ((15): Coulomb cap mu_s |F^n|), `rolling sds 4 k2m 0 2 mu_m`:
  LAMMPS's rolling displacement and lever arm use the effective radius R_eff = R R/(R+R) = R/2, so
  its torque is k_roll R_eff^2 dw = k2m R^2 dw (17) for k_roll = 4 k2m, and its cap
  R_eff mu_roll |F^n| = mu_m R |F^n| for mu_roll = 2 mu_m.  Lateral contacts 5-3, 6-2: `hooke kL`,
  no friction, no rolling ((18) without its cap: LAMMPS has none; the driver reports whether the cap
  R mu^L sigma^L would have been reached).
* loading: disc 4's centre is driven down by a constant velocity (`velocity`, its force zeroed by
  `fix setforce`, so its rotation stays free and the tangential histories are kept); disc 1's centre
  is held by `fix setforce 0 0 0` at zero velocity.  The force F is the y-force of the contacts on
  disc 4, read from `fix setforce` (defined before the damping fix, so it is the undamped contact
  force).  Quasi-static: non-viscous (Cundall) local damping of forces and torques
  (`fix damping/cundall`), which vanishes at equilibrium; the loading time is thousands of the
  shortest periods, and the driver repeats the run at half the rate to show the rate sensitivity.
* breakage: after each increment the bond forces (compute bond/local, LAMMPS's force on the bond's
  first atom, split into F^n (tension positive) and F^s along the current n, t of `geometry`) and
  the moments Kb (w_a - w_b) from the discs' orientations are tested against C_N, C_S, M_C; the
  increment length is shortened as the criterion approaches (it is linear in Delta before
  breakage), so the bonds are deleted within one time step of the crossing.  Disc 4 is then held
  for `relax_steps` (F after breakage) and the push resumes.

What LAMMPS cannot represent, and the solver is therefore run with: a new contact's tangential and
rolling history starts at zero when the bond is deleted (`broken_history="breakage"`), an unbonded
contact carries no tension (`broken_tension="none"`), and the discs rotate (`rotations="free"`).
Differences of order Delta/R come from LAMMPS's finite-displacement geometry (current normals,
current lever arms) against the paper's small-displacement kinematics.
"""

from __future__ import annotations

import ctypes
import glob
import math
import os
import sys
import time

import numpy as np

from ...model.geometry import DISC_CENTRES, SQRT3
from .errors import CrosscheckError, CrosscheckUnavailable
from .probe import BONDS, CELL_DISC, Probe, criterion_values, lateral_force

__all__ = ["CrosscheckUnavailable", "CrosscheckError", "import_lammps", "lammps_version", "lammps_coefficients",
           "criterion_values", "run_lammps", "lateral_force", "BONDS"]

LIBMPI = "libmpi.so.12"
#: LAMMPS atom type of each disc: 1 = grain (2, 3, 4), 2 = base (1), 3 = lateral (5, 6)
ATOM_TYPE = {1: 2, 2: 1, 3: 1, 4: 1, 5: 3, 6: 3}
UNBREAKABLE = 1e30

def _f(x):
    """A number for a LAMMPS command: the shortest repr of the float (round-trips exactly)."""
    return repr(float(x))


# ----------------------------------------------------------------------------------------------
# loading LAMMPS
# ----------------------------------------------------------------------------------------------

def _mpi_candidates():
    """Where PyPI's mpich wheel puts libmpi.so.12: <prefix>/lib of the venv (its data files)."""
    dirs = [os.path.join(sys.prefix, "lib"), os.path.join(sys.base_prefix, "lib"),
            os.path.join(sys.exec_prefix, "lib")]
    dirs += [d for d in os.environ.get("LD_LIBRARY_PATH", "").split(os.pathsep) if d]
    seen = []
    for d in dirs:
        path = os.path.join(d, LIBMPI)
        if os.path.exists(path) and path not in seen:
            seen.append(path)
    if not seen:  # a wheel that ships it inside site-packages
        for sp in sys.path:
            if sp.endswith("site-packages") and os.path.isdir(sp):
                seen += sorted(glob.glob(os.path.join(sp, "mpich*", "**", LIBMPI), recursive=True))
    return seen


_LAMMPS = None


def import_lammps():
    """The `lammps` module, with the MPI library it links preloaded (no environment variables)."""
    global _LAMMPS
    if _LAMMPS is not None:
        return _LAMMPS
    errors = []
    for path in _mpi_candidates():
        try:
            ctypes.CDLL(path, mode=ctypes.RTLD_GLOBAL)
            break
        except OSError as exc:
            errors.append(f"{path}: {exc}")
    try:
        import lammps  # noqa: F401
        probe = lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    except (ImportError, OSError) as exc:
        raise CrosscheckUnavailable(
            f"LAMMPS cannot be loaded ({exc}); install the pinned wheels: pip install -r environment.lock "
            f"(packages lammps and mpich){'; tried ' + '; '.join(errors) if errors else ''}") from None
    missing = [f"{k} {s}" for k, s in (("pair", "granular"), ("bond", "bpm/rotational"),
                                        ("fix", "nve/bpm/sphere"), ("fix", "damping/cundall"))
               if not probe.has_style(k, s)]
    version = probe.version()
    probe.close()
    if missing:
        raise CrosscheckUnavailable(f"this LAMMPS ({version}) lacks {', '.join(missing)}")
    _LAMMPS = lammps
    return lammps


def lammps_version():
    """The version of the installed LAMMPS library as a number (e.g. 20230802), from a throw-away instance."""
    lmp = import_lammps().lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        return int(lmp.version())
    finally:
        lmp.close()


# ----------------------------------------------------------------------------------------------
# the parameter map
# ----------------------------------------------------------------------------------------------

def lammps_coefficients(p):
    """LAMMPS coefficients from the model parameters: {name: (value, formula, what it is)}."""
    R = p["R"]
    return {
        "bond Kr": (p["k1n"], "k1n", "bpm/rotational normal stiffness: F^n = Kr (r - r0), (13)"),
        "bond Ks": (p["k1s"], "k1s", "bpm/rotational shear stiffness: F^s = Ks r (phi - (w_a + w_b)/2), (13), (19)"),
        "bond Kb": (p["k1m"] * R**2, "k1m R^2", "bpm/rotational bending: M = Kb (w_a - w_b), (16)"),
        "bond Kt": (p["k1m"] * R**2, "k1m R^2", "bpm/rotational twisting (no twist in 2D)"),
        "bond Fcr Fcs Tct Tcb": (UNBREAKABLE, "1e30",
                                 "LAMMPS's own breaking rule disabled; C_N, C_S, M_C checked by the driver"),
        "pair hooke kn": (p["k2n"], "k2n", "F^n = k2n overlap, (14) without tension"),
        "pair tangential kt": (p["k2s"], "k2s", "linear_history: F^s = k2s xi, (15)"),
        "pair tangential mu": (p["mu_s"], "mu_s", "|F^s| <= mu_s |F^n|, (15)"),
        "pair rolling k_roll": (4 * p["k2m"], "4 k2m",
                                "sds: M = k_roll R_eff^2 dw with R_eff = R/2, i.e. k2m R^2 dw, (17)"),
        "pair rolling mu_roll": (2 * p["mu_m"], "2 mu_m", "sds cap R_eff mu_roll |F^n| = mu_m R |F^n|, (17)"),
        "lateral hooke kn": (p["kL"], "kL", "F^L = kL (du)^L, (18), no cap, no friction"),
        "damping (pair, bond)": (0.0, "0", "no viscous contact damping; fix damping/cundall instead"),
    }


# ----------------------------------------------------------------------------------------------
# the LAMMPS run
# ----------------------------------------------------------------------------------------------

def _setup(lmp, p, density):
    R = p["R"]
    L = lmp.command
    L("units si")
    L("dimension 2")
    L("boundary f f p")
    L("atom_style bpm/sphere")
    L("atom_modify map array")
    L("newton on off")
    L(f"region box block {-5 * R} {5 * R} {-4 * R} {4 * R} {-R} {R}")
    L("create_box 3 box bond/types 1 extra/bond/per/atom 3 extra/special/per/atom 6")
    for i in range(1, 7):
        a, b = DISC_CENTRES[i]
        L(f"create_atoms {ATOM_TYPE[i]} single {_f(a * R)} {_f(b * SQRT3 * R)} 0.0")
    L(f"set atom * diameter {_f(2 * R)}")
    L(f"set atom * density {_f(density)}")
    L(f"comm_modify vel yes cutoff {_f(3 * R)}")
    L(f"neighbor {_f(0.3 * R)} bin")
    L("neigh_modify every 1 delay 0 check yes")
    L("special_bonds lj 0 1 1 coul 1 1 1")
    c = {k: v[0] for k, v in lammps_coefficients(p).items()}
    L("bond_style bpm/rotational smooth no")
    B = UNBREAKABLE
    L(f"bond_coeff 1 {_f(c['bond Kr'])} {_f(c['bond Ks'])} {_f(c['bond Kt'])} {_f(c['bond Kb'])} {B} {B} {B} {B} 0 0 0 0")
    for a, b in ((c_.a, c_.b) for c_ in BONDS):
        L(f"create_bonds single/bond 1 {a} {b}")
    L("pair_style granular")
    contact = (f"hooke {_f(c['pair hooke kn'])} 0.0 tangential linear_history {_f(c['pair tangential kt'])} 0.0 "
               f"{_f(c['pair tangential mu'])} rolling sds {_f(c['pair rolling k_roll'])} 0.0 "
               f"{_f(c['pair rolling mu_roll'])} damping mass_velocity")
    lateral = (f"hooke {_f(c['lateral hooke kn'])} 0.0 tangential linear_history 0.0 0.0 0.0 "
               "rolling sds 0.0 0.0 0.0 damping mass_velocity")
    for ti, tj in ((1, 1), (1, 2), (2, 2), (2, 3), (3, 3)):
        L(f"pair_coeff {ti} {tj} {contact}")
    L(f"pair_coeff 1 3 {lateral}")
    L("group base id 1")
    L("group driven id 4")
    L("group mobile id 1 2 3 4")
    L("fix integrate mobile nve/bpm/sphere disc")
    L("fix plane all enforce2d")
    # setforce before the damping: f_hold4 is the undamped contact force on disc 4
    L("fix hold1 base setforce 0.0 0.0 0.0")
    L("fix hold4 driven setforce 0.0 0.0 0.0")
    L("velocity all set 0.0 0.0 0.0")
    L("compute bforce all bond/local b5 b6 b7")
    L("compute batoms all property/local batom1 batom2")
    # disc 3's cell: sum l (x) f over its contacts, LAMMPS's per-atom virial of the pair and bond terms
    # (passive; current at the last step of every run, where thermo output is made: probe.py)
    L(f"group cell id {CELL_DISC}")
    L("compute cellstress cell stress/atom NULL pair bond")
    L("compute cellsum cell reduce sum c_cellstress[1] c_cellstress[2] c_cellstress[4]")
    L("thermo_style custom step c_cellsum[1] c_cellsum[2] c_cellsum[3]")
    L("thermo 0")


def run_lammps(p, *, dmax, loading_steps, checks, relax_steps, timestep_fraction, cundall_damping,
               density, **_ignored):
    """Push disc 4 from 0 to dmax in LAMMPS; the paper's criteria are checked after each increment."""
    lammps = import_lammps()
    t0 = time.perf_counter()
    lmp = lammps.lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        _setup(lmp, p, density)
        mass = float(lmp.numpy.extract_atom("rmass")[0])
        kmax = max(p[k] for k in ("k1n", "k1s", "k1m", "k2n", "k2s", "k2m", "kL"))
        period = 2 * math.pi * math.sqrt(mass / kmax)
        dt = timestep_fraction * period
        v = dmax / (loading_steps * dt)
        lmp.command(f"timestep {_f(dt)}")
        lmp.command(f"fix damp mobile damping/cundall {_f(cundall_damping)} {_f(cundall_damping)}")
        lmp.command(f"velocity driven set 0.0 {_f(-v)} 0.0")
        lmp.command("run 0")
        probe = Probe(lmp, p)
        per = max(1, loading_steps // checks)
        pts, done, bonded, breakage = [], 0, True, None
        t_run = 0.0

        def run(n, setup=False):
            nonlocal t_run
            t = time.perf_counter()
            # pre yes after the topology changed: rebuilds the bond and neighbour lists
            lmp.command(f"run {int(n)} pre {'yes' if setup else 'no'} post no")
            t_run += time.perf_counter() - t

        prev = None
        lateral_max = 0.0
        while done < loading_steps:
            n = min(per, loading_steps - done)
            if bonded and prev is not None and prev["gmax"] < 0 and prev.get("rate", 0) > 0:
                n = min(n, max(1, math.ceil(-prev["gmax"] / prev["rate"])))
            run(n)
            done += n
            s = probe.state(bonded)
            lateral_max = max(lateral_max, lateral_force(s, p))
            rec = {"Delta": s["Delta"], "F": s["F"], "steps": done, "kind": "step", "cell_sum_lf": s["cell_sum_lf"]}
            if bonded:
                g = criterion_values(s["bonds"], p)
                gmax = max(g.values())
                rec.update(bonds={k: list(v) for k, v in s["bonds"].items()}, gmax=gmax)
                if prev is not None:
                    rec["rate"] = (gmax - prev["gmax"]) / n
                if gmax >= 0:
                    met = sorted((k for k in g if g[k] >= -1e-6), key=lambda k: -g[k])
                    first = max(g, key=g.get)
                    rec["kind"] = "before"
                    pts.append(rec)
                    lmp.command("delete_bonds all bond 1 remove special")
                    bonded = False
                    lmp.command("velocity driven set 0.0 0.0 0.0")
                    run(relax_steps, setup=True)
                    sa = probe.state(False)
                    pts.append({"Delta": sa["Delta"], "F": sa["F"], "steps": done, "kind": "after",
                                "cell_sum_lf": sa["cell_sum_lf"]})
                    lmp.command(f"velocity driven set 0.0 {_f(-v)} 0.0")
                    breakage = {"Delta_b": rec["Delta"], "F_b": rec["F"], "F_after": sa["F"],
                                "contact": first[0], "criterion": first[1],
                                "met": [f"{c}:{k}" for c, k in met],
                                "overshoot_g": gmax, "step": done,
                                "step_displacement": v * dt}
                    prev = None
                    continue
            pts.append(rec)
            prev = rec
        wall = time.perf_counter() - t0
        return {"points": pts, "breakage": breakage, "wall_s": wall, "run_s": t_run,
                "dt": dt, "period": period, "mass": mass, "velocity": v, "steps": done,
                "lateral_force_max": lateral_max, "lateral_cap": p["R"] * p["muL_sigmaL"],
                "version": int(lmp.version())}
    finally:
        lmp.close()
