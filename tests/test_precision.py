"""The mpmath reference (grainbreak.verify.precision) and the float64 stress test (verify.stress_test)."""

import math
import os

import mpmath
import numpy as np
import pytest

from grainbreak.generated.loader import load_module
from grainbreak.model import parameters as params
from grainbreak.solve import closedform
from grainbreak.verify import precision, stress_cases, stress_test

CHOICE_SETS = [{"theta_b_energy": e, "broken_contact_tension": t}
               for e in ("paper_38", "all_contacts") for t in ("spring", "none")]
EPS = np.finfo(float).eps


@pytest.fixture(scope="module")
def mpmod(mp_py):
    return load_module(mp_py)


@pytest.fixture(scope="module")
def f64(f64_py):
    return load_module(f64_py)


@pytest.fixture(scope="module")
def choices(cfg):
    return params.resolve_choices(cfg)


@pytest.fixture(scope="module")
def edges(cfg):
    return stress_cases.edge_cases(stress_cases.constants_of(cfg),
                                   stress_cases.edge_sets(cfg, cfg["benchmarks"]["stress_test_sets"]))


def test_mp_module_is_loaded_once_and_needs_no_sympy(mp_py, mpmod):
    text = open(mp_py).read()
    assert "import sympy" not in text and "SOURCE_SHA256" in text and "INPUTS_KEY" in text
    mtime = os.stat(mp_py).st_mtime_ns
    again = load_module(mp_py)
    assert again is mpmod and os.stat(mp_py).st_mtime_ns == mtime  # once per process and file content
    with mpmath.workdps(50):
        v = again.FUNCTIONS["K1e"][0](*[mpmath.mpf(3)] * 5)
        assert isinstance(v, mpmath.mpf)


@pytest.mark.parametrize("choices", CHOICE_SETS, ids=lambda c: "-".join(c.values()))
def test_reference_agrees_with_closedform_at_fig5(choices, mpmod, f64, cfg):
    p = params.resolve(cfg, cfg["figures"]["fig5"]["parameter_set"])
    a = closedform.evaluate(f64, p, choices)
    b = precision.reference_breakage(p, choices, mpmod)
    assert (a.status, a.criterion, a.theta_status) == (b.status, b.criterion, b.theta_status)
    for k in stress_test.OUTPUTS:
        x, y = getattr(a, k), getattr(b, k)
        assert isinstance(y, mpmath.mpf), k
        assert abs((mpmath.mpf(x) - y) / y) < 1e-13, (k, x, y)
    for k, c in a.criteria.items():
        assert c["reachable"] == b.criteria[k]["reachable"] and c["reason"] == b.criteria[k]["reason"], k


def test_edge_statuses_are_explicit(mpmod, f64, edges, choices, cfg):
    E = dict(edges)
    ch = choices
    # alpha < 1: psi_after > psi_before -> theta_b imaginary, on both sides
    for lab in ("alpha=0.5 (<1: theta imaginary)", "alpha=0.99 (<1: theta imaginary)"):
        r = precision.reference_breakage(E[lab], ch, mpmod)
        assert r.status == "imaginary" and r.theta_b is None and r.theta_status.startswith("imaginary")
        assert closedform.evaluate(f64, E[lab], ch).status == "imaginary"
    # K1e > 0: the 3-2 contact closes, tension unreachable, shear governs
    low_beta = min(cfg["figures"]["fig7"]["parameter_sets"], key=lambda n: cfg["parameter_sets"][n]["beta"])
    assert cfg["parameter_sets"][low_beta]["beta"] < 1
    r = precision.reference_breakage(params.resolve(cfg, low_beta), ch, mpmod)
    assert r.K1e > 0 and not r.criteria["tension"]["reachable"] and "K1e > 0" in r.criteria["tension"]["reason"]
    assert r.criterion == "shear" and r.status == "ok"
    # K1e = 0 exactly (beta = 1): tension never met (division by an exact zero in the reference)
    r = precision.reference_breakage(E["beta=1 exactly (K1e = 0)"], ch, mpmod)
    assert r.K1e == 0 and "K1e = 0" in r.criteria["tension"]["reason"]
    # stiffness levels of 1e+-100: closedform evaluates at stiffnesses / k2s (homogeneity), so float64
    # neither overflows nor underflows and agrees with the reference
    for lab in ("huge stiffness 1e100", "tiny stiffness 1e-100"):
        if lab not in E:
            continue
        st, _, _ = stress_test.float_side(f64, E[lab], ch)
        ref = precision.reference_breakage(E[lab], ch, mpmod)
        assert st == ref.status == "ok", lab
        got = closedform.evaluate(f64, E[lab], ch)
        assert abs(got.Delta_b / float(ref.Delta_b) - 1) < 1e-12


def run(cfg, n, seed, f64_py, mp_py, **kw):
    sets = stress_cases.edge_sets(cfg, cfg["benchmarks"]["stress_test_sets"])
    return stress_test.run(n, seed, stress_cases.constants_of(cfg), sets if kw.pop("edge", True) else None,
                           f64_py, mp_py, params.resolve_choices(cfg), processes=1, **kw)


def test_small_stress_run(cfg, f64_py, mp_py, edges):
    res = run(cfg, 200, 1, f64_py, mp_py, cond="mp")
    recs, s = res["records"], res["summary"]
    assert len(recs) == 200 + len(edges)
    known_set = {"ok", "unreachable", "imaginary", "no_root", "singular", "overflow"}
    known_out = {"ok", "undefined", "exact_zero", "mismatch", "nonfinite"}
    for i, r in enumerate(recs):
        assert r["f_status"] in known_set and r["r_status"] in known_set
        for k in stress_test.OUTPUTS:
            st = r["out_status"][k]
            assert st in known_out
            if st == "ok":
                rel, kap = r["rel"][k], r["kappa"][k]
                assert math.isfinite(rel), (res["labels"][i], k)
                assert math.isfinite(r["f64"][k])
                bound = 1e3 * EPS * max(1.0, kap if math.isfinite(kap) else 1.0)
                assert rel <= bound, (res["labels"][i], k, rel, kap)
            else:
                assert math.isnan(r["rel"][k])
    # the random sets: no NaN anywhere, and the statuses of both sides agree
    for lab, r in zip(res["labels"], recs):
        if lab.startswith("random"):
            assert r["f_status"] == r["r_status"] and r["f_crit"] == r["r_crit"]
            assert all(r["out_status"][k] in ("ok", "undefined") for k in stress_test.OUTPUTS)
    for k, o in s["outputs"].items():
        assert sum(o["status"].values()) == len(recs)
    assert set(s["status_mismatch"]) <= {"huge stiffness 1e100", "tiny stiffness 1e-100"}


def test_complex_step_condition_matches_mpmath(cfg, f64_py, mp_py):
    a = run(cfg, 30, 2, f64_py, mp_py, cond="mp", edge=False)
    b = run(cfg, 30, 2, f64_py, mp_py, cond="cs", edge=False)
    for x, y in zip(a["records"], b["records"]):
        for k in stress_test.OUTPUTS:
            u, v = x["kappa"][k], y["kappa"][k]
            if math.isfinite(u) and u > 1e-6:
                assert v == pytest.approx(u, rel=1e-5), k


def test_vectorized_closed_form_matches_evaluate(f64, cfg, choices):
    sets = [p for _, p in stress_cases.sample(50, 3, stress_cases.constants_of(cfg))]
    P = {k: np.array([p[k] for p in sets]) for k in sets[0]}
    v = closedform.elastic_vector(f64, P)
    for i, p in enumerate(sets):
        r = closedform.evaluate(f64, p, choices)
        for k in ("K1e", "K2e", "k_pre", "Delta_b"):
            # evaluate() works at stiffnesses / k2s, the vector path at face value: equal to rounding
            assert v[k][i] == pytest.approx(getattr(r, k), rel=1e-13, abs=1e-300), k
