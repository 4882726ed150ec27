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

from .geometry import CONTACTS, DISC_CENTRES, SQRT3

BONDS = tuple(c for c in CONTACTS if c.kind == "bond")
LIBMPI = "libmpi.so.12"
#: LAMMPS atom type of each disc: 1 = grain (2, 3, 4), 2 = base (1), 3 = lateral (5, 6)
ATOM_TYPE = {1: 2, 2: 1, 3: 1, 4: 1, 5: 3, 6: 3}
UNBREAKABLE = 1e30

DEFAULTS = {
    "parameter_set": "fig5",
    "dmax_over_delta_b": 1.6,
    "loading_steps": 400000,
    "checks": 400,
    "relax_steps": 20000,
    "timestep_fraction": 0.025,
    "cundall_damping": 0.7,
    "density": 2650.0,
    "solver_steps": 400,
    "rate_check": True,
    "scaling_factor": 10.0,
}


def _f(x):
    """A number for a LAMMPS command: the shortest repr of the float (round-trips exactly)."""
    return repr(float(x))


#: config key -> (type, low, high, low end open?, meaning) of the crosscheck section
SETTINGS = {
    "parameter_set": (str, None, None, False, "a parameter set of parameter_sets"),
    "dmax_over_delta_b": (float, 1.0, 10.0, True, "final push as a multiple of the solver's Delta_b"),
    "loading_steps": (int, 1000, 10**8, False, "LAMMPS time steps from Delta = 0 to dmax"),
    "checks": (int, 10, 10**6, False, "criterion checks (recorded points) over the loading"),
    "relax_steps": (int, 0, 10**8, False, "time steps at fixed Delta after the bonds are deleted"),
    "timestep_fraction": (float, 0.0, 0.1, True, "dt / shortest period 2 pi sqrt(m / k_max)"),
    "cundall_damping": (float, 0.0, 1.0, True, "fix damping/cundall coefficient (forces and torques)"),
    "density": (float, 0.0, 1e6, True, "kg/m^3; the mass only sets the time scale"),
    "solver_steps": (int, 10, 100000, False, "steps of grainbreak.solver on the same push"),
    "rate_check": (bool, None, None, False, "repeat the LAMMPS run at half the loading rate"),
    "scaling_factor": (float, 0.0, 1e6, False, "repeat with every stiffness x this (0: off)"),
}


def check_settings(cfg, where="config"):
    """The crosscheck section with defaults filled in; one-line errors naming the key and the range."""
    sec = cfg.get("crosscheck")
    if sec is None:
        return dict(DEFAULTS)
    if not isinstance(sec, dict):
        raise ValueError(f"{where}: crosscheck must be a mapping of {', '.join(SETTINGS)}")
    out = dict(DEFAULTS)
    for k, v in sec.items():
        if k not in SETTINGS:
            raise ValueError(f"{where}: crosscheck.{k}: unknown key; allowed: {' '.join(SETTINGS)}")
        typ, lo, hi, open_lo, what = SETTINGS[k]
        if typ is str:
            sets = cfg.get("parameter_sets") or {}
            if not isinstance(v, str) or v not in sets:
                raise ValueError(f"{where}: crosscheck.{k} = {v!r}: must name one of parameter_sets ({', '.join(sets)})")
        elif typ is bool:
            if not isinstance(v, bool):
                raise ValueError(f"{where}: crosscheck.{k} = {v!r}: must be true or false ({what})")
        else:
            num = (int, float) if typ is float else int
            ok = not isinstance(v, bool) and isinstance(v, num) and math.isfinite(v)
            ok = ok and (lo < v if open_lo else lo <= v) and v <= hi
            if not ok:
                kind = "a whole number" if typ is int else "a number"
                rng = f"{'(' if open_lo else '['}{lo}, {hi}]"
                raise ValueError(f"{where}: crosscheck.{k} = {v!r}: must be {kind} in {rng} ({what})")
        out[k] = v
    if out["checks"] > out["loading_steps"]:
        raise ValueError(f"{where}: crosscheck.checks = {out['checks']!r}: must not exceed "
                         f"crosscheck.loading_steps ({out['loading_steps']})")
    return out


class CrosscheckUnavailable(RuntimeError):
    """LAMMPS (or the MPI library it links) cannot be loaded."""


class CrosscheckError(RuntimeError):
    """The LAMMPS run went wrong (lost atoms, no breakage where the solver has one, ...)."""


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


class _Probe:
    """Reads the state the driver needs from LAMMPS after each increment."""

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
        out = {"Delta": Delta, "F": F, "x": x, "theta": th}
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


def criterion_values(bonds, p):
    """g = value / strength - 1 of each criterion at each bond (met when g >= 0), Sec. 2.2."""
    out = {}
    for name, (Fn, Fs, M) in bonds.items():
        out[(name, "tension")] = Fn / p["C_N"] - 1.0
        out[(name, "shear")] = abs(Fs) / p["C_S"] - 1.0
        out[(name, "moment")] = abs(M) / p["M_C"] - 1.0
    return out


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
        probe = _Probe(lmp, p)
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
            lateral_max = max(lateral_max, _lateral_force(s, p))
            rec = {"Delta": s["Delta"], "F": s["F"], "steps": done, "kind": "step"}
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
                    pts.append({"Delta": sa["Delta"], "F": sa["F"], "steps": done, "kind": "after"})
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


def _lateral_force(s, p):
    """Compressive force kL (du)^L of the lateral springs, from LAMMPS's overlaps (the cap check)."""
    R, x = p["R"], s["x"]
    out = 0.0
    for a, b in ((5, 3), (6, 2)):
        overlap = 2 * R - float(np.linalg.norm(x[a] - x[b]))
        out = max(out, p["kL"] * max(overlap, 0.0))
    return out


# ----------------------------------------------------------------------------------------------
# the comparison
# ----------------------------------------------------------------------------------------------

SOLVER_OPTIONS = {"rotations": "free", "broken_tension": "none", "broken_history": "breakage"}


def run_solver(p, *, dmax, steps):
    from .solver import solve

    t = time.perf_counter()
    curve = solve(p, dmax=dmax, steps=steps, **SOLVER_OPTIONS)
    return curve, time.perf_counter() - t


def _rel(a, b):
    return (a - b) / b if b else float("nan")


def _solver_branches(curve):
    """(pre, post) branches of the solver curve as (Delta, F) arrays (post starts at F_after)."""
    D, F = curve.Delta_push, curve.F
    if curve.breakage is None:
        return (D, F), None
    ib, ia = curve.breakage["index_before"], curve.breakage["index_after"]
    return (D[: ib + 1], F[: ib + 1]), (D[ia:], F[ia:])


def compare(lmp_run, curve, p):
    """Relative differences LAMMPS - solver (divided by the solver's value)."""
    R = p["R"]
    pts = lmp_run["points"]
    pre = [q for q in pts if q["kind"] in ("step", "before") and (lmp_run["breakage"] is None
                                                                    or q["steps"] <= lmp_run["breakage"]["step"])]
    (Dp, Fp), post = _solver_branches(curve)
    K_solver = float(Fp[1] / Dp[1])
    out = {"K_solver": K_solver}
    Dl = np.array([q["Delta"] for q in pre])
    Fl = np.array([q["F"] for q in pre])
    db = curve.breakage["Delta_b"] if curve.breakage else Dl.max()
    small = Dl <= 0.1 * db
    if small.sum() < 3:
        small = np.arange(len(Dl)) < 3
    K_l = float(np.sum(Fl[small] * Dl[small]) / np.sum(Dl[small] ** 2))
    out["K_lammps_small_delta"] = K_l
    out["K_rel"] = _rel(K_l, K_solver)
    rel_pre = (Fl / Dl - K_solver) / K_solver
    away = Dl >= 0.1 * db  # the first increments carry the start-up transient of the drive
    out["secant_rel_max"] = float(np.max(np.abs(rel_pre[away]))) if away.any() else None
    out["secant_rel_at_breakage"] = float(rel_pre[-1])
    out["geometric_estimate_at_breakage"] = float(0.1 * Dl.max() / R)
    fit = np.polyfit(Dl[away] / R, rel_pre[away], 1) if away.sum() > 2 else None
    out["secant_rel_slope_per_delta_over_R"] = float(fit[0]) if fit is not None else None
    out["secant_rel_intercept"] = float(fit[1]) if fit is not None else None
    out["pre_curve"] = {"Delta": Dl.tolist(), "rel": rel_pre.tolist()}
    lb, sb = lmp_run["breakage"], curve.breakage
    out["breakage_both"] = bool(lb and sb)
    if lb and sb:
        out["same_criterion"] = lb["criterion"] == sb["criterion"]
        out["same_contact"] = lb["contact"] == sb["contact"] or set(lb["met"]) & set(sb["met"]) != set()
        for k in ("Delta_b", "F_b", "F_after"):
            out[f"{k}_rel"] = _rel(lb[k], sb[k])
        drop_l = (lb["F_b"] - lb["F_after"]) / lb["F_b"]
        drop_s = (sb["F_b"] - sb["F_after"]) / sb["F_b"]
        out["drop_lammps"], out["drop_solver"] = drop_l, drop_s
        out["drop_rel"] = _rel(drop_l, drop_s)
        Dpost, Fpost = post
        q_post = [q for q in pts if q["kind"] == "step" and q["steps"] > lb["step"] and q["Delta"] >= Dpost[0]]
        if q_post:
            Dq = np.array([q["Delta"] for q in q_post])
            Fq = np.array([q["F"] for q in q_post])
            Fs_ = np.interp(Dq, Dpost, Fpost)
            rel = (Fq - Fs_) / Fs_
            out["post_rel_rms"] = float(np.sqrt(np.mean(rel**2)))
            out["post_rel_max"] = float(np.max(np.abs(rel)))
            out["post_F_end_rel"] = float(rel[-1])
            out["post_curve"] = {"Delta": Dq.tolist(), "rel": rel.tolist()}
    return out


def _dmax(p, factor):
    """factor x the breakage displacement of the exact event path (the same before breakage whatever
    broken_history), searched up to 20 x the force scale max(C_N, C_S) / K."""
    from .events import solve_events

    c = run_solver(p, dmax=1e-6 * p["R"], steps=1)[0]
    K = float(c.F[1] / c.Delta_push[1])
    search = 20 * max(p["C_N"], p["C_S"]) / K
    ev = solve_events(p, dmax=search, rotations="free", broken_tension="none")
    if ev.breakage is None:
        raise CrosscheckError(f"the solver finds no breakage up to Delta = {search:.3g} m: nothing to compare")
    return factor * ev.breakage["Delta_b"]


def compare_once(p, s):
    """One LAMMPS run and one solver run on parameters p, settings s: (lammps run, curve, comparison)."""
    dmax = _dmax(p, s["dmax_over_delta_b"])
    curve, t_solver = run_solver(p, dmax=dmax, steps=s["solver_steps"])
    lmp = run_lammps(p, dmax=dmax, **s)
    return dmax, lmp, curve, t_solver, compare(lmp, curve, p)


SCALED = ("secant_rel_at_breakage", "Delta_b_rel", "F_b_rel", "F_after_rel", "drop_rel", "post_rel_rms")
STIFFNESSES = ("k1n", "k1s", "k1m", "k2n", "k2s", "k2m", "kL")


def crosscheck(p, settings=None):
    """The full record of results/crosscheck/lammps.json for parameters p (params.resolve)."""
    s = dict(DEFAULTS)
    s.update(settings or {})
    from .events import solve_events
    from .solver import jsonable

    dmax, lmp, curve, t_solver, cmp_ = compare_once(p, s)
    times = [t_solver]
    for _ in range(4):  # the solver is fast: time it five times and report the best
        times.append(run_solver(p, dmax=dmax, steps=s["solver_steps"])[1])
    t_ev = []
    for _ in range(5):
        t = time.perf_counter()
        solve_events(p, dmax=dmax, rotations="free", broken_tension="none")
        t_ev.append(time.perf_counter() - t)
    rate = None
    if s["rate_check"]:
        lmp2 = run_lammps(p, dmax=dmax, **dict(s, loading_steps=2 * s["loading_steps"]))
        rate = _rate_sensitivity(lmp, lmp2)
    scaling = None
    f = s["scaling_factor"]
    if f:
        # every stiffness x f: Delta/R / f at the same forces; a geometric difference scales with it
        ps = dict(p, **{k: p[k] * f for k in STIFFNESSES})
        cs = compare_once(ps, s)[4]
        scaling = {"stiffness_factor": f,
                   "differences": {k: [cmp_.get(k), cs.get(k)] for k in SCALED},
                   "ratio": {k: (cmp_[k] / cs[k] if cs.get(k) else None) for k in SCALED if k in cmp_}}
    rec = {
        "what": "the six-disc assembly in LAMMPS against grainbreak.solver on the same parameters",
        "lammps_version": lmp["version"],
        "parameters": p,
        "settings": s,
        "mapping": {k: {"value": v[0], "formula": v[1], "meaning": v[2]} for k, v in lammps_coefficients(p).items()},
        "solver_options": SOLVER_OPTIONS,
        "dmax": dmax,
        "lammps": {k: lmp[k] for k in ("breakage", "dt", "period", "mass", "velocity", "steps",
                                         "lateral_force_max", "lateral_cap")},
        "lammps_curve": [[q["Delta"], q["F"], q["kind"]] for q in lmp["points"]],
        "solver": {"breakage": {k: v for k, v in (curve.breakage or {}).items()},
                   "lateral_cap_reached": bool(np.any(curve.capped_lateral)),
                   "base_contacts_in_tension": bool(np.any(curve.forces[:, 3:5, 0] > 0))},
        "solver_curve": [[float(d), float(f_)] for d, f_ in zip(curve.Delta_push, curve.F)],
        "comparison": cmp_,
        "rate_sensitivity": rate,
        "scaling": scaling,
        "wall_time_s": {"lammps": lmp["wall_s"], "lammps_run_only": lmp["run_s"],
                        "solver_fixed_step": min(times), "solver_event_path": min(t_ev)},
    }
    rec["speed_ratio"] = {"lammps_over_solver": lmp["wall_s"] / min(times),
                          "lammps_over_event_path": lmp["wall_s"] / min(t_ev)}
    rec["lateral_cap_reached_in_lammps"] = lmp["lateral_force_max"] >= lmp["lateral_cap"]
    rec["choice_effects"] = _choice_effects(p, dmax, s["solver_steps"], lmp["breakage"])
    return jsonable(rec)


def _rate_sensitivity(a, b):
    """How much the result moves when the loading is twice as slow (quasi-static check)."""
    out = {}
    la, lb = a["breakage"], b["breakage"]
    if la and lb:
        for k in ("Delta_b", "F_b", "F_after"):
            out[f"{k}_rel"] = _rel(la[k], lb[k])
    pa = [(q["Delta"], q["F"]) for q in a["points"] if q["kind"] == "step"]
    pb = [(q["Delta"], q["F"]) for q in b["points"] if q["kind"] == "step"]
    if pa and pb:
        Da, Fa = np.array(pa).T
        Db, Fb = np.array(pb).T
        m = (Da >= Db.min()) & (Da <= Db.max())
        if la and lb:  # away from the drop (interpolation across it is meaningless)
            m &= np.abs(Da - la["Delta_b"]) > 0.02 * la["Delta_b"]
        Fi = np.interp(Da[m], Db, Fb)
        scale = la["F_b"] if la else float(np.max(np.abs(Fb)))
        out["F_diff_max_over_F_b"] = float(np.max(np.abs(Fa[m] - Fi)) / scale)
    return out


def _choice_effects(p, dmax, steps, lb):
    """F after breakage of the solver under each of the conventions LAMMPS fixes, against LAMMPS."""
    from .solver import solve

    out = []
    for bh in ("breakage", "reference"):
        for bt in ("none", "spring"):
            c = solve(p, dmax=dmax, steps=steps, rotations="free", broken_tension=bt, broken_history=bh)
            b = c.breakage or {}
            out.append({"broken_history": bh, "broken_tension": bt, "F_after": b.get("F_after"),
                        "F_end": float(c.F[-1]),
                        "F_after_rel_lammps": _rel(lb["F_after"], b["F_after"]) if lb and b else None})
    return out
