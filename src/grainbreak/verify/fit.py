"""Calibration from a measured force-displacement curve through breakage: the model's parameters
fitted to (Delta, F) data on the exact event path (grainbreak.solve.events) with
scipy.optimize.least_squares.

The free parameters are the user's (model symbols or the shortcuts alpha, beta, kL_over_k2s; default
k2s, alpha, beta); every other one is fixed at its value in the chosen parameter set.  They are fitted
in log space (all are positive), so the Jacobian's columns are relative sensitivities dF/dln(x).

The breakage point.  The data's breakage is its largest force drop between consecutive points (at least
DROP_MIN of the largest force; else "no breakage in the data"): Delta_b^data is the last point before
it, the points up to it form the pre-breakage branch, the rest the post-breakage branch.  The strength
of the governing criterion ("C_S or C_N", `derive`: auto = the criterion met first at Delta_b^data with
the set's strengths) is not fitted but derived: at each evaluation it is the criterion's value at
Delta_b^data on the unbroken path (times 1 - 1e-12), so the model breaks where the data does.  The
pre-breakage points are compared with the unbroken path, the post-breakage points with the path through
breakage (the state after re-equilibration, side 'right' of the drop).

Statistics (grainbreak.verify.fit_stats): intervals from the Jacobian, a profile check of each interval,
identifiability from the singular values of the scaled Jacobian and the correlation matrix.
"""

from __future__ import annotations

import csv
import math
import time

import numpy as np
from scipy.optimize import least_squares

from ..core.errors import GrainbreakError, InputError
from ..model.geometry import BONDS
from ..model.parameters import SHORTCUTS, SPEC, resolve
from ..model.stiffness import STIFFNESS
from ..solve.events import solve_events
from ..solve.kinematics import kinematics
from .fit_stats import report

__all__ = ["DEFAULT_FREE", "DROP_MIN", "STRENGTH", "read_curve", "split", "Problem", "fit"]

DEFAULT_FREE = ("k2s", "alpha", "beta")
DROP_MIN = 0.05  # a breakage: F drops by at least this share of the largest force between two points
#: criterion -> the strength derived from it
STRENGTH = {"tension": "C_N", "shear": "C_S", "moment": "M_C"}
HUGE = 1e30
SPAN = math.log(30.0)  # the search stays within a factor 30 of the starting values (a wall)
MAX_NFEV = 60         # least-squares iterations (each with a Jacobian of len(free) more evaluations)


def read_curve(path):
    """The curve of a CSV file with columns Delta (m, the push, >= 0, non-decreasing) and F (N); lines
    starting with '#' are comments.  InputError (one line, naming the file and the row) on bad data."""
    try:
        with open(path, newline="") as fh:
            lines = [ln for ln in fh if not ln.lstrip().startswith("#") and ln.strip()]
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror})") from None
    if not lines:
        raise InputError(f"{path}: empty file (needs a header with columns Delta and F)")
    rows = list(csv.DictReader(lines))
    head = [h.strip() for h in (csv.DictReader(lines).fieldnames or [])]
    missing = [c for c in ("Delta", "F") if c not in head]
    if missing:
        raise InputError(f"{path}: missing column {', '.join(missing)} (the header has: {', '.join(head) or 'nothing'})")
    D, F = [], []
    for k, r in enumerate(rows, start=2):
        r = {(a or "").strip(): b for a, b in r.items()}
        for name, out in (("Delta", D), ("F", F)):
            text = (r.get(name) or "").strip()
            try:
                x = float(text)
            except ValueError:
                raise InputError(f"{path}: row {k}: {name} = {text!r} is not a number") from None
            if not math.isfinite(x):
                raise InputError(f"{path}: row {k}: {name} = {text!r} is not a finite number")
            out.append(x)
    D, F = np.array(D), np.array(F)
    if len(D) and D.min() < 0:
        raise InputError(f"{path}: row {int(np.argmin(D)) + 2}: Delta = {D.min()!r} < 0 (Delta is the push, >= 0, in m)")
    back = np.flatnonzero(np.diff(D) < 0)
    if back.size:
        raise InputError(f"{path}: row {back[0] + 3}: Delta decreases ({D[back[0]]!r} -> {D[back[0] + 1]!r}): it must "
                         "not decrease along the curve")
    return D, F


def split(D, F, where="data"):
    """(index of the last point before the breakage drop, the drop) or InputError if there is none."""
    if len(F) < 3:
        raise InputError(f"{where}: {len(F)} points: a curve through breakage needs at least 3")
    drops = F[:-1] - F[1:]
    j = int(np.argmax(drops))
    scale = float(np.max(np.abs(F)))
    if not drops[j] >= DROP_MIN * scale:
        raise InputError(f"{where}: no breakage in the data: F never drops by {100 * DROP_MIN:g} % of its largest "
                         f"value ({scale:.4g} N) between two points (largest drop {max(drops[j], 0.0):.3g} N)")
    return j, float(drops[j])


def bond_forces(p, path, rotations):
    """(F^n, |F^s|, |M|) maxima over the intact bonds at the last point of an unbroken event path."""
    kin = kinematics(float(p["R"]), rotations)
    q = path.q[-1] * kin.scale
    g = np.einsum("cij,j->ci", kin.B, q) + kin.b * -path.Delta_push[-1]
    out = {"tension": -math.inf, "shear": 0.0, "moment": 0.0}
    for i in BONDS:
        kn, ks, km = (p[k] for k in STIFFNESS[("bond", "pre")])
        out["tension"] = max(out["tension"], kn * g[i, 0])
        out["shear"] = max(out["shear"], abs(ks * g[i, 1]))
        out["moment"] = max(out["moment"], abs(km * p["R"] ** 2 * g[i, 2]))
    return out


class Problem:
    """The fit of one curve: data, base parameters, free names, solver options; residuals(log x)."""

    def __init__(self, D, F, cfg, parameter_set, overrides=None, free=DEFAULT_FREE, derive="auto",
                 options=None, where="data"):
        self.D, self.F = np.asarray(D, float), np.asarray(F, float)
        self.free = list(free)
        for name in self.free:
            if name not in SPEC and name not in SHORTCUTS:
                raise InputError(f"--free {name}: not a parameter; allowed: {' '.join(list(SPEC) + list(SHORTCUTS))}")
        if len(set(self.free)) != len(self.free) or not self.free:
            raise InputError(f"--free {','.join(self.free)}: name each free parameter once (at least one)")
        if len(self.D) <= len(self.free):
            raise InputError(f"{where}: {len(self.D)} points for {len(self.free)} free parameters: a fit needs more "
                             "points than free parameters")
        self.j, self.drop = split(self.D, self.F, where)
        self.Db = float(self.D[self.j])
        if not self.Db > 0:
            raise InputError(f"{where}: the breakage drop is at Delta = 0: no loading branch before it")
        self.cfg, self.set, self.over = cfg, parameter_set, dict(overrides or {})
        self.opt = {"rotations": "free", "broken_tension": "spring", "broken_history": "reference",
                    "breakage_release": "instantaneous", "release_substeps": 100, **(options or {})}
        self.base = resolve(cfg, parameter_set, self.over)
        self.x0 = np.array([self._initial(n) for n in self.free])
        self.derive = derive
        if derive == "auto":
            pre = self._unbroken(self.base)
            ratios = {c: v / self.base[STRENGTH[c]] for c, v in bond_forces(self.base, pre, self.opt["rotations"]).items()}
            self.derive = STRENGTH[max(ratios, key=ratios.get)]
        if self.derive != "none" and self.derive in self.free:
            raise InputError(f"--derive {self.derive}: it is also free; derive it or fit it, not both")
        self.evaluations = 0
        self.failures = 0
        self.bounds = (np.log(self.x0) - SPAN, np.log(self.x0) + SPAN)

    def _initial(self, name):
        if name in SHORTCUTS:
            p = self.base
            return {"alpha": p["k1s"] / p["k2s"], "beta": p["k2n"] / p["k2s"], "kL_over_k2s": p["kL"] / p["k2s"]}[name]
        return self.base[name]

    def params(self, logx):
        """The 14 model parameters at free values exp(logx) (derived strength not yet set)."""
        over = {**self.over, **{n: float(math.exp(v)) for n, v in zip(self.free, logx)}}
        if "kL" not in self.free and "kL" not in self.over and "kL_over_k2s" not in self.free:
            over.setdefault("kL_over_k2s", self.base["kL"] / self.base["k2s"])  # kL keeps its ratio unless free
        return resolve(self.cfg, self.set, over, where="fit")

    def _unbroken(self, p):
        return solve_events({**p, "C_N": HUGE, "C_S": HUGE, "M_C": HUGE}, dmax=self.Db, rotations=self.opt["rotations"],
                            broken_tension=self.opt["broken_tension"])

    def model(self, logx):
        """(F at the data's Delta, the parameters used, the path through breakage)."""
        self.evaluations += 1
        p = self.params(logx)
        pre = self._unbroken(p)
        if self.derive != "none":
            crit = {v: k for k, v in STRENGTH.items()}[self.derive]
            p[self.derive] = bond_forces(p, pre, self.opt["rotations"])[crit] * (1 - 1e-12)
        path = solve_events(p, dmax=float(self.D[-1]) * (1 + 1e-12) + 1e-300, **self.opt)
        out = np.empty_like(self.F)
        out[: self.j + 1] = pre.F_at(np.minimum(self.D[: self.j + 1], pre.Delta_push[-1]), side="left")
        out[self.j + 1:] = path.F_at(self.D[self.j + 1:], side="right")
        return out, p, path

    def residuals(self, logx):
        """model - data; where the parameters leave the model's domain (the event path fails, a value
        overflows) a large constant, so that the trust region steps back."""
        try:
            lo, hi = self.bounds
            if np.any(logx < lo) or np.any(logx > hi):  # a wall, not a bound: the unbounded trust region
                raise InputError("outside the search range")
            return self.model(logx)[0] - self.F
        except GrainbreakError:
            self.failures += 1
            return np.full_like(self.F, 10.0 * float(np.max(np.abs(self.F))) + 1.0)


def fit(problem, *, check="profile"):
    """Fit `problem`; the result dict of grainbreak.verify.fit_stats.report (values, intervals, residual,
    identifiability, the profile check, the model's breakage, the wall time)."""
    t = time.perf_counter()
    x0 = np.log(problem.x0)
    res = least_squares(problem.residuals, x0, method="trf", x_scale=1.0, diff_step=1e-7,
                        xtol=1e-14, ftol=1e-14, gtol=1e-14, max_nfev=MAX_NFEV)
    out = report(problem, res, check=check)
    out["wall_time_s"] = time.perf_counter() - t
    return out
