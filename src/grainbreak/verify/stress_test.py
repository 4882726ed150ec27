"""Stress test of the float64 closed form against the mpmath reference (grainbreak.precision).

`run(n, seed, ...)` draws n parameter sets log-uniformly over `decades` decades of every stiffness
ratio (k1n/k2n, k1s/k2s, k2n/k2s, kL/k2s, k1m/k2m, k2m/k2s) and of the stiffness level (k2s, hence
kL), appends the named edge cases of grainbreak.verify.stress_cases, and for every set and output
(K1e, K2e, k_pre, Delta_b, F_b, theta_b, F_after) records

  * the float64 value (closedform.evaluate with the generated numpy module),
  * the mpmath value at 50 digits (precision.reference_breakage, the same equations),
  * the relative error |f64 - ref| / |ref| (computed in mpmath),
  * a condition number kappa = max over parameters x of |d ln f / d ln x|, by forward finite
    differences in mpmath (cond="mp", h = 1e-20 at 50 digits) or by the complex step on the
    generated numpy functions with the branch (criterion, root) fixed by the reference and |f|
    taken from the reference (cond="cs", vectorized; the default for n > 5000),
  * an explicit status per set ('ok', 'unreachable', 'imaginary', 'no_root', 'singular') on both
    sides, and per output ('ok', 'undefined', 'exact_zero', 'mismatch', 'nonfinite') -- relative
    errors are NaN only where the output's status is not 'ok', and every such case is counted.

`primitive_errors()` attributes lost digits to the generated expressions themselves.
"""

from __future__ import annotations

import math
import multiprocessing as mproc
import time

import mpmath
import numpy as np

from ..generated.loader import load_module
from ..solve import closedform
from . import precision
from .stress_cases import edge_cases, sample

__all__ = ["OUTPUTS", "COND_PARAMS", "run", "summarize", "cs_sensitivity", "primitive_errors", "float_side"]

OUTPUTS = ("K1e", "K2e", "k_pre", "Delta_b", "F_b", "theta_b", "F_after")
#: parameters the closed form depends on (k1m, M_C, mu_s, mu_m, muL_sigmaL only enter the
#: validity checks, not the breakage point)
COND_PARAMS = ("k1n", "k1s", "k2n", "k2s", "kL", "k2m", "R", "C_N", "C_S")
EPS = float(np.finfo(float).eps)
# ---------------------------------------------------------------------------------------------
# one set: float64 and mpmath
# ---------------------------------------------------------------------------------------------

def _status(res):
    if res.status in ("unreachable", "singular"):
        return res.status
    if res.status == "imaginary":
        return "no_root" if res.theta_status.startswith("no root") else "imaginary"
    return "ok"


def float_side(mod, p, choices):
    """The float64 side of one set: (status, governing criterion, {output: value}); a NaN discriminant from
    overflow or underflow is named 'overflow', a singular system 'singular'."""
    try:
        res = closedform.evaluate(mod, p, choices)
    except ArithmeticError:  # NumericalError: a singular system
        return "singular", None, {k: None for k in OUTPUTS}
    st = _status(res)
    if st in ("no_root", "imaginary"):
        # closedform reads a NaN discriminant as "no root": name overflow / underflow explicitly
        key = f"{choices['theta_b_energy']}__{choices['broken_contact_tension']}"
        abc = [closedform.call(mod, f"theta_quad_{x}__{key}", p) for x in "abc"]
        if not all(math.isfinite(v) for v in abc) or abc[0] == 0:
            st = "overflow"
    return st, res.criterion, {k: getattr(res, k) for k in OUTPUTS}


_WORKER = {}


def _worker_init(f64_py, mp_py):
    _WORKER["f64"] = load_module(f64_py)
    _WORKER["mp"] = load_module(mp_py)


def _ref_values(p, choices, mpmod):
    r = precision.reference_breakage(p, choices, mpmod)
    return _status(r), r.criterion, {k: getattr(r, k) for k in OUTPUTS}


def _one(args):
    """Everything about one parameter set that needs mpmath (run in a worker)."""
    p, choices, cond = args
    mod, mpmod = _WORKER["f64"], _WORKER["mp"]
    fst, fcrit, fv = float_side(mod, p, choices)
    rst, rcrit, rv = _ref_values(p, choices, mpmod)
    rel, ost, ref = {}, {}, {}
    with mpmath.workdps(precision.DPS):
        for k in OUTPUTS:
            x, y = fv[k], rv[k]
            ref[k] = None if y is None else float(y)
            if y is None and x is None:
                ost[k], rel[k] = "undefined", math.nan
            elif y is None or x is None or (k in ("Delta_b", "F_b", "theta_b", "F_after") and fcrit != rcrit):
                ost[k], rel[k] = "mismatch", math.nan
            elif not math.isfinite(x):
                ost[k], rel[k] = "nonfinite", math.nan
            elif y == 0:
                ost[k], rel[k] = ("ok", 0.0) if x == 0 else ("exact_zero", math.nan)
            else:
                ost[k], rel[k] = "ok", float(abs((mpmath.mpf(x) - y) / y))
        kappa = {k: math.nan for k in OUTPUTS}
        if cond == "mp" and rst != "singular":
            h = mpmath.mpf(10) ** -20
            for q in COND_PARAMS:
                pq = dict(p)
                pq[q] = mpmath.mpf(p[q]) * (1 + h)
                _, qcrit, qv = _ref_values(pq, choices, mpmod)
                for k in OUTPUTS:
                    y, yq = rv[k], qv[k]
                    if y is None or yq is None or y == 0:
                        continue
                    s = float(abs((yq - y) / (h * y))) if qcrit == rcrit else math.inf
                    kappa[k] = s if math.isnan(kappa[k]) else max(kappa[k], s)
    return {"f_status": fst, "r_status": rst, "f_crit": fcrit, "r_crit": rcrit, "rel": rel,
            "out_status": ost, "ref": ref, "f64": fv, "kappa": kappa}


# ---------------------------------------------------------------------------------------------
# vectorized float64 closed form (and its complex-step sensitivities)
# ---------------------------------------------------------------------------------------------

def _f(mod, name, P):
    f, args = mod.FUNCTIONS[name]
    return f(*[P[a] for a in args])


def cs_sensitivity(mod, P, crit, theta_ref, choices, h=1e-20):
    """max over COND_PARAMS of |d f / d ln x| for each output, by the complex step
    (x -> x (1 + i h)) on the generated numpy functions; the branch is fixed by the reference:
    crit[i] in {'tension', 'shear', None}; theta_b picks the root nearest theta_ref[i]."""
    key = f"{choices['theta_b_energy']}__{choices['broken_contact_tension']}"
    n = len(crit)
    ist = np.array([c == "tension" for c in crit])
    theta_ref = np.array([np.nan if t is None else t for t in theta_ref], dtype=float)
    out = {k: np.zeros(n) for k in OUTPUTS}
    bad = {k: np.zeros(n, dtype=bool) for k in OUTPUTS}
    with np.errstate(all="ignore"):
        for q in COND_PARAMS:
            Z = {k: np.asarray(v, dtype=complex) for k, v in P.items()}
            Z[q] = Z[q] * (1 + 1j * h)
            v = {k: _f(mod, k, Z) for k in ("K1e", "K2e", "k_pre")}
            Dt, Ds = _f(mod, "Delta_b_tension", Z), _f(mod, "Delta_b_shear", Z)
            Db = np.where(ist, -Dt, Ds * np.sign(Ds.real))
            v["Delta_b"], v["F_b"] = Db, v["k_pre"] * Db
            a = _f(mod, f"theta_quad_a__{key}", Z) + 0 * Db
            b = _f(mod, f"theta_quad_b__{key}", Z) * (-Db)
            c = _f(mod, f"theta_quad_c__{key}", Z) * Db**2
            sq = np.sqrt(b * b - 4 * a * c)
            r1, r2 = (-b - sq) / (2 * a), (-b + sq) / (2 * a)
            th = np.where(np.abs(r1.real - theta_ref) <= np.abs(r2.real - theta_ref), r1, r2)
            v["theta_b"] = th
            f0 = _f(mod, f"F_after0__{key}", Z)
            f1 = _f(mod, f"F_after_theta__{key}", Z)
            v["F_after"] = f0 * Db - f1 * Z["R"] * np.where(np.isnan(theta_ref), 0, th)
            for k in OUTPUTS:
                d = np.abs(np.imag(v[k])) / h
                bad[k] |= ~np.isfinite(d)
                out[k] = np.fmax(out[k], d)
    for k in OUTPUTS:  # an overflow in the complex evaluation: no estimate, not a silent 0
        out[k][bad[k]] = np.nan
    return out


# ---------------------------------------------------------------------------------------------
# the run
# ---------------------------------------------------------------------------------------------

def run(n, seed, constants, edge, f64_py, mp_py, choices, decades=12, cond="auto", processes=None, chunksize=64):
    """Stress test: n random sets (+ the edge cases around the sets `edge`, see stress_cases) with the
    generated numpy module f64_py and the mpmath module mp_py.  Returns {'labels', 'params', 'records',
    'summary'}."""
    choices = dict(choices)
    cond = ("mp" if n <= 5000 else "cs") if cond == "auto" else cond
    sets = sample(n, seed, constants, decades) + (edge_cases(constants, edge) if edge else [])
    labels = [s[0] for s in sets]
    plist = [s[1] for s in sets]
    t0 = time.perf_counter()
    jobs = [(p, choices, cond) for p in plist]
    processes = processes or min(2, mproc.cpu_count())
    if processes > 1 and len(jobs) > 4 * chunksize:
        with mproc.get_context("fork").Pool(processes, _worker_init, (f64_py, mp_py)) as pool:
            recs = pool.map(_one, jobs, chunksize=chunksize)
    else:
        _worker_init(f64_py, mp_py)
        recs = [_one(j) for j in jobs]
    t_ref = time.perf_counter() - t0
    mod = load_module(f64_py)
    if cond == "cs":
        P = {k: np.array([p[k] for p in plist], dtype=float) for k in plist[0]}
        sens = cs_sensitivity(mod, P, [r["r_crit"] for r in recs], [r["ref"]["theta_b"] for r in recs], choices)
        for i, r in enumerate(recs):
            for k in OUTPUTS:
                y = r["ref"][k]
                r["kappa"][k] = float(sens[k][i] / abs(y)) if (y is not None and y != 0) else math.nan
    summary = summarize(labels, recs)
    summary.update({"n_random": n, "n_edge": len(sets) - n, "seed": seed, "decades": decades, "choices": choices,
                    "cond_method": cond, "seconds_reference": t_ref})
    return {"labels": labels, "params": plist, "records": recs, "summary": summary}


def summarize(labels, recs, flag_ratio=1e3):
    """The summary of the records `recs` of the sets `labels`: status counts on both sides, the mismatches, per
    output the relative errors and their ratio to eps kappa, and the sets whose ratio exceeds flag_ratio."""
    from collections import Counter

    s = {"set_status_f64": dict(Counter(r["f_status"] for r in recs)),
         "set_status_ref": dict(Counter(r["r_status"] for r in recs)),
         "status_mismatch": [labels[i] for i, r in enumerate(recs)
                             if r["f_status"] != r["r_status"] or r["f_crit"] != r["r_crit"]],
         "outputs": {}, "flagged": []}
    for k in OUTPUTS:
        st = Counter(r["out_status"][k] for r in recs)
        ok = [i for i, r in enumerate(recs) if r["out_status"][k] == "ok"]
        rel = np.array([recs[i]["rel"][k] for i in ok])
        kap = np.array([recs[i]["kappa"][k] for i in ok])
        ratio = rel / (EPS * np.fmax(np.nan_to_num(kap, nan=1.0), 1.0))
        o = {"status": dict(st), "n_ok": len(ok)}
        if len(ok):
            j = int(np.argmax(rel))
            o.update({"max_rel": float(rel.max()), "p999_rel": float(np.quantile(rel, 0.999)),
                      "argmax": labels[ok[j]], "kappa_at_max": float(kap[j]),
                      "max_kappa": float(np.nanmax(kap)) if np.isfinite(kap).any() else math.nan,
                      "max_ratio": float(ratio.max()), "p999_ratio": float(np.quantile(ratio, 0.999)),
                      "argmax_ratio": labels[ok[int(np.argmax(ratio))]],
                      "kappa_nan": int(np.isnan(kap).sum())})
            for i, rt in zip(ok, ratio):
                if rt > flag_ratio:
                    s["flagged"].append({"set": labels[i], "output": k, "rel": recs[i]["rel"][k],
                                         "kappa": recs[i]["kappa"][k], "ratio": float(rt)})
        s["outputs"][k] = o
    return s


# ---------------------------------------------------------------------------------------------
# which expression loses digits
# ---------------------------------------------------------------------------------------------

PRIMITIVES = ("K1e", "K2e", "k_pre", "Delta_b_tension", "Delta_b_shear", "theta_quad_a__{key}",
              "theta_quad_b__{key}", "theta_quad_c__{key}", "F_after0__{key}")


def primitive_errors(p, mod, mpmod, choices):
    """For one parameter set: each generated function in float64 (mod) vs mpmath (mpmod), with its own
    mpmath finite-difference condition number (max |d ln f / d ln x|) and err/(eps kappa)."""
    key = f"{choices['theta_b_energy']}__{choices['broken_contact_tension']}"
    out = {}
    with mpmath.workdps(precision.DPS):
        h = mpmath.mpf(10) ** -20
        for name in (n.format(key=key) for n in PRIMITIVES):
            f, args = mod.FUNCTIONS[name]
            g = mpmod.FUNCTIONS[name][0]
            with np.errstate(all="ignore"):
                x = float(f(*[np.float64(p[a]) for a in args]))
            try:
                y = g(*[mpmath.mpf(p[a]) for a in args])
            except ZeroDivisionError:
                out[name] = {"status": "singular", "f64": x}
                continue
            if y == 0:
                out[name] = {"status": "exact_zero", "f64": x}
                continue
            kap = 0.0
            for q in args:
                yq = g(*[mpmath.mpf(p[a]) * (1 + h if a == q else 1) for a in args])
                kap = max(kap, float(abs((yq - y) / (h * y))))
            rel = float(abs((mpmath.mpf(x) - y) / y)) if math.isfinite(x) else math.inf
            out[name] = {"status": "ok", "f64": x, "ref": float(y), "rel": rel, "kappa": kap,
                         "ratio": rel / (EPS * max(kap, 1.0))}
    return out
