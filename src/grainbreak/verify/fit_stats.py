"""The statistics of a curve fit (grainbreak.verify.fit): confidence intervals from the Jacobian, a
profile check of each interval, identifiability.

With residuals r(theta) (theta = ln x of the free parameters), n points and p free parameters:
s^2 = |r|^2 / (n - p), covariance s^2 (J^T J)^+ (pseudo-inverse over the identifiable directions),
95 % intervals theta_i +- t_{0.975, n-p} se_i, reported as [x e^{-t se}, x e^{+t se}].

Profile check: theta_i fixed at each end of its interval, the others refitted; for a model linear in
theta near the optimum the residual sum of squares rises by exactly t^2 s^2 there, so
dRSS / (t^2 s^2) ~ 1 confirms the Jacobian interval, far from 1 says it is not to be trusted.

Identifiability: the singular values of the scaled Jacobian J / rms(F) (columns dF/dln x / rms(F),
dimensionless); a singular value below IDENT_TOL of the largest is a direction in parameter space the
curve does not determine, named in a sentence (one parameter the curve does not depend on, or a
combination of parameters of which only the product of powers is fixed).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import least_squares
# Student's t quantile: what scipy.stats.t.ppf computes (its _ppf is this function), without importing
# scipy.stats and its hundred distributions into the fit's job (the same values, bit for bit, for every
# dof 1-99999: tests/test_fit.py)
from scipy.special import stdtrit

__all__ = ["IDENT_TOL", "report", "identifiability"]

IDENT_TOL = 1e-6   # singular value / largest below which a direction is not identifiable
CORR_HIGH = 0.99


def identifiability(J, names, scale):
    """Singular values of the scaled Jacobian, their right vectors, and sentences for the directions
    (and the single parameters) the curve does not determine."""
    Js = J / scale
    _, sv, vt = np.linalg.svd(Js, full_matrices=False)
    rel = sv / sv[0] if sv[0] > 0 else np.zeros_like(sv)
    sentences, null = [], []
    for k in np.flatnonzero(rel < IDENT_TOL):
        v = vt[k] / np.max(np.abs(vt[k]))
        v = v * np.sign(v[np.argmax(np.abs(v))])
        involved = [(n, c) for n, c in zip(names, v) if abs(c) > 0.05]
        null.append({n: float(c) for n, c in zip(names, v)})
        if len(involved) == 1:
            sentences.append(f"{involved[0][0]} is not identifiable from this curve: the curve does not change with "
                             f"it (the norm of its column of the scaled Jacobian is "
                             f"{np.linalg.norm(Js[:, names.index(involved[0][0])]) / max(sv[0], 1e-300):.1e} of the "
                             "largest singular value)")
        else:
            combo = " * ".join(f"{n}^{c:+.3g}" for n, c in involved)
            sentences.append(f"{', '.join(n for n, _ in involved)} are not separately identifiable from this curve: "
                             f"changing them together so that the product {combo} changes leaves the curve unchanged "
                             "(only the combinations orthogonal to that direction are determined)")
    return {"singular_values": sv.tolist(), "relative": rel.tolist(), "right_vectors": vt.tolist(),
            "null_directions": null, "sentences": sentences, "tolerance": IDENT_TOL}


def _profile(problem, theta, i, value, others0):
    """RSS with theta_i fixed at value, the others refitted from others0."""
    idx = [k for k in range(len(theta)) if k != i]

    def r(sub):
        full = theta.copy()
        full[i] = value
        full[idx] = sub
        return problem.residuals(full)

    if not idx:
        return float(np.sum(r(np.array([])) ** 2))
    res = least_squares(r, others0, method="trf", diff_step=1e-7, xtol=1e-12, ftol=1e-12, gtol=1e-12, max_nfev=60)
    return float(2 * res.cost)


def report(problem, res, check="profile"):
    """Fitted values, intervals, residual, identifiability, correlation, profile check, the model's
    breakage against the data's."""
    theta = res.x
    names = problem.free
    n, p = len(problem.F), len(names)
    r = res.fun
    rss = float(np.sum(r**2))
    dof = n - p
    s2 = rss / dof
    J = res.jac
    F_model, params, path = problem.model(theta)
    ident = identifiability(J, names, max(float(np.sqrt(np.mean(problem.F**2))), 1e-300))
    # covariance over the identifiable directions (pseudo-inverse), infinite along the others
    _, sv, vt = np.linalg.svd(J, full_matrices=False)
    keep = sv > IDENT_TOL * sv[0] if sv[0] > 0 else np.zeros_like(sv, bool)
    JtJ_pinv = (vt[keep].T / sv[keep] ** 2) @ vt[keep]
    cov = s2 * JtJ_pinv
    se = np.sqrt(np.maximum(np.diag(cov), 0.0))
    unident = [any(abs(d[nm]) > 0.05 for d in ident["null_directions"]) for nm in names]
    tq = float(stdtrit(dof, 0.975))
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = cov / np.outer(se, se)
    values = {}
    for k, nm in enumerate(names):
        x = math.exp(theta[k])
        if unident[k]:
            lo, hi, rse = None, None, None
        else:
            lo, hi, rse = x * math.exp(-tq * se[k]), x * math.exp(tq * se[k]), float(se[k])
        values[nm] = {"value": x, "ci95": [lo, hi], "se_log": rse, "identifiable": not unident[k]}
    lo_b, hi_b = problem.bounds
    for k, nm in enumerate(names):
        if min(theta[k] - lo_b[k], hi_b[k] - theta[k]) < 1e-6:
            ident["sentences"].append(f"{nm} ended at the edge of the search ({math.exp(theta[k]):.4g}, a factor "
                                      f"{math.exp(hi_b[k] - lo_b[k]) ** 0.5:.3g} from its start): the curve does not "
                                      "pin it down")
    for k, nm in enumerate(names):
        high = [names[m] for m in range(p) if m != k and not unident[k] and not unident[m] and abs(corr[k, m]) > CORR_HIGH]
        if high:
            ident["sentences"].append(f"{nm} is strongly correlated with {', '.join(high)} (|r| > {CORR_HIGH}): "
                                      "their intervals are wide together")
    prof = None
    if check == "profile" and s2 > 0:
        prof = {}
        for k, nm in enumerate(names):
            if unident[k]:
                continue
            others = np.delete(theta, k)
            ratios = [_profile(problem, theta, k, theta[k] + sgn * tq * se[k], others) - rss for sgn in (-1, 1)]
            ratios = [d / (tq**2 * s2) for d in ratios]
            prof[nm] = {"dRSS_over_t2s2": ratios, "confirmed": all(0.5 <= q <= 2.0 for q in ratios)}
    b = path.breakage or {}
    return {
        "free": names, "values": values, "derived": {problem.derive: params.get(problem.derive)}
        if problem.derive != "none" else {}, "parameters": params,
        "residual": {"rss": rss, "rms": math.sqrt(rss / n), "s": math.sqrt(s2), "n": n, "dof": dof,
                     "max_abs": float(np.max(np.abs(r)))},
        "correlation": [[None if not math.isfinite(c) else float(c) for c in row] for row in corr],
        "identifiability": ident, "profile_check": prof, "t_quantile": tq,
        "breakage": {"data_Delta_b": problem.Db, "model": {k: b.get(k) for k in ("Delta_b", "F_b", "F_after", "criterion")}},
        "fit": {"status": int(res.status), "message": res.message, "nfev": int(res.nfev),
                "evaluations": problem.evaluations, "failed_evaluations": problem.failures,
                "optimality": float(res.optimality)},
        "options": problem.opt, "parameter_set": problem.set, "derive": problem.derive,
        "curve": {"Delta": problem.D.tolist(), "F": problem.F.tolist(), "F_model": F_model.tolist(),
                  "path_Delta": path.Delta_push.tolist(), "path_F": path.F.tolist()},
    }
