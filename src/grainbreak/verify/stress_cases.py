"""The parameter sets of the stress test: a log-uniform sample over many decades of every stiffness
ratio and of the stiffness level, and named edge cases (cancellations, singular determinants,
extreme scales) around a parameter set of the config."""

from __future__ import annotations

import numpy as np

__all__ = ["from_ratios", "sample", "edge_cases", "constants_of", "edge_sets"]


def constants_of(config) -> dict:
    """The non-stiffness parameters of the config: the paper's constants and our numeric choices."""
    return {**{k: float(v) for k, v in config["paper_constants"].items()},
            "mu_m": float(config["choices"]["mu_m"]), "muL_sigmaL": float(config["choices"]["muL_sigmaL"])}


def edge_sets(config, names) -> dict:
    """{name: (alpha, beta, k2s, kL_over_k2s)} of config parameter sets given by alpha, beta and k2s."""
    out = {}
    for name in names:
        s = config["parameter_sets"][name]
        out[name] = (float(s["alpha"]), float(s["beta"]), float(s["k2s"]),
                     float(s.get("kL_over_k2s", config["choices"]["kL_over_k2s"])))
    return out


def from_ratios(constants, alpha_n, alpha_s, alpha_m, beta, kL_over_k2s, k2s, k2m_over_k2s=1.0, **extra):
    """A parameter set from separate stiffness ratios (more general than the Sec. 4 rules, which tie
    alpha_n = alpha_s = alpha_m and k2m = k2s) and the non-stiffness `constants`."""
    k2n = beta * k2s
    k2m = k2m_over_k2s * k2s
    p = {**constants, "k2s": k2s, "k2n": k2n, "k2m": k2m, "k1n": alpha_n * k2n, "k1s": alpha_s * k2s,
         "k1m": alpha_m * k2m, "kL": kL_over_k2s * k2s}
    p.update(extra)
    return p


def sample(n, seed, constants, decades=12):
    """n parameter sets, log-uniform over `decades` decades centred on 1 for each stiffness ratio,
    k2s log-uniform over [1, 10^decades] N/m, R over [1e-6, 1e-1] m, C_N, C_S over 2 decades around
    the constants' (the paper's, from config)."""
    rng = np.random.default_rng(seed)
    h = decades / 2

    def lu(lo, hi):
        return 10.0 ** rng.uniform(lo, hi, n)

    cols = {"alpha_n": lu(-h, h), "alpha_s": lu(-h, h), "alpha_m": lu(-h, h), "beta": lu(-h, h),
            "kL_over_k2s": lu(-h, h), "k2m_over_k2s": lu(-h, h), "k2s": lu(0, decades),
            "R": lu(-6, -1), "C_N": constants["C_N"] * lu(-1, 1), "C_S": constants["C_S"] * lu(-1, 1)}
    return [(f"random{i}", from_ratios(constants, **{k: float(v[i]) for k, v in cols.items()})) for i in range(n)]


def edge_cases(constants, sets):
    """Named degenerate parameter sets (label, p) around the first of `sets` {name: (alpha, beta, k2s,
    kL_over_k2s)} (config parameter sets given by alpha, beta, k2s), which join the list as they are."""
    (name0, (a0, b0, k0, r0)), = list(sets.items())[:1]
    base = dict(alpha_n=a0, alpha_s=a0, alpha_m=a0, beta=b0, kL_over_k2s=r0, k2s=k0)
    out = [(name, from_ratios(constants, alpha_n=a, alpha_s=a, alpha_m=a, beta=b, kL_over_k2s=r, k2s=k))
           for name, (a, b, k, r) in sets.items()]
    for d in (1e-12, -1e-12, 1e-8, 1e-4):
        a = 1 + d
        out.append((f"alpha-1={d:g} (k1-k2 cancels)", from_ratios(constants, **{**base, "alpha_n": a, "alpha_s": a, "alpha_m": a})))
    out.append(("alpha=1 exactly", from_ratios(constants, **{**base, "alpha_n": 1.0, "alpha_s": 1.0, "alpha_m": 1.0})))
    for a in (0.5, 0.99):
        out.append((f"alpha={a} (<1: theta imaginary)", from_ratios(constants, **{**base, "alpha_n": a, "alpha_s": a, "alpha_m": a})))
    for d in (1e-12, -1e-12, 1e-6):
        out.append((f"beta-1={d:g} (K1e -> 0)", from_ratios(constants, **{**base, "beta": 1 + d})))
    out.append(("beta=1 exactly (K1e = 0)", from_ratios(constants, **{**base, "beta": 1.0})))
    # nearly singular determinant of the elastic system (denominator of K1e, K2e)
    out.append(("near-singular: k1n,k1s,k2s,kL << k2n",
                {**constants, "k2n": 1e6, "k1n": 1e-7, "k1s": 1e-7, "k2s": 1e-7, "kL": 1e-7, "k1m": 1e-7, "k2m": 1e-7}))
    out.append(("near-singular: k1s,k2s,kL << k1n,k2n",
                {**constants, "k2n": 1e6, "k1n": 3e6, "k1s": 1e-6, "k2s": 1e-6, "kL": 1e-6, "k1m": 1e-6, "k2m": 1e-6}))
    out.append(("near-singular: k1n,k1s,kL << k2n,k2s",
                {**constants, "k2n": 1e6, "k2s": 5e5, "k1n": 1e-6, "k1s": 1e-6, "kL": 1e-6, "k1m": 1e-6, "k2m": 5e5}))
    for R in (1e-15, 1e-9, 1e3, 1e9):
        out.append((f"R={R:g}", from_ratios(constants, **base, R=R)))
    out.append(("huge stiffness 1e100", from_ratios(constants, **{**base, "k2s": 1e100})))
    out.append(("tiny stiffness 1e-100", from_ratios(constants, **{**base, "k2s": 1e-100})))
    return out
