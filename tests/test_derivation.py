"""Physics of the derivation: equilibrium, symmetry, energy, limits, and the generated code."""

import math

import numpy as np
import pytest
import sympy as sp

from grainbreak.generated import cache as artefacts
from grainbreak.solve import closedform
from grainbreak.symbolic import derivation
from grainbreak.model import geometry
from grainbreak.model import contact as cl
from grainbreak.symbolic.symbols import S

STIFF = ("k1n", "k1s", "k1m", "k2n", "k2s", "k2m", "kL")


@pytest.fixture(scope="module")
def der():
    return derivation.derive()


@pytest.fixture(scope="module")
def mod():
    return artefacts.derived_module()


def random_params(rng, decades=3):
    p = {k: 10 ** rng.uniform(4, 4 + decades) for k in STIFF}
    p.update(R=10 ** rng.uniform(-4, -2), C_N=rng.uniform(0.5, 5), C_S=rng.uniform(0.1, 2), M_C=1e-2,
             mu_s=0.7, mu_m=0.02, muL_sigmaL=1e3)
    return p


def numeric_equilibrium(p, Delta=-1e-6):
    """Independent of sympy: minimise the contact energy over the translations of discs 2 and 3
    (rotations locked, as the paper assumes) by a numerical Hessian of the same contact laws."""
    R = p["R"]

    def energy(x):
        q = {d: ((0.0, 0.0), 0.0) for d in range(1, 7)}
        q[2] = ((x[0], x[1]), 0.0)
        q[3] = ((x[2], x[3]), 0.0)
        q[4] = ((0.0, Delta), 0.0)
        e = 0.0
        for c in geometry.CONTACTS:
            kn, ks, km = derivation.stiffness(c, "pre")
            kn, ks, km = (p[str(k)] if k != 0 else 0.0 for k in (kn, ks, km))
            (ua, wa), (ub, wb) = q[c.a], q[c.b]
            du_n, du_s = cl.normal_shear(ua, ub, wa, wb, c.normal(), R)
            e += cl.spring_energy(du_n, du_s, cl.relative_rotation(wa, wb), kn, ks, km, R)
        return e

    h = 1e-7
    n = 4
    H = np.zeros((n, n))
    g = np.zeros(n)
    z = np.zeros(n)
    for i in range(n):
        ei = np.eye(n)[i] * h
        g[i] = (energy(z + ei) - energy(z - ei)) / (2 * h)
        for j in range(n):
            ej = np.eye(n)[j] * h
            H[i, j] = (energy(z + ei + ej) - energy(z + ei - ej) - energy(z - ei + ej) + energy(z - ei - ej)) / (4 * h * h)
    x = np.linalg.solve(H, -g)
    return x, energy(x), energy


def test_symmetric_solution_is_the_numerical_equilibrium(mod):
    rng = np.random.default_rng(1)
    for _ in range(5):
        p = random_params(rng)
        x, _, _ = numeric_equilibrium(p, Delta=-1e-6)
        res = closedform.evaluate(mod, p, {"theta_b_energy": "paper_38", "broken_contact_tension": "spring"})
        # (23): u_x(2) = u = -u_x(3), u_y(2) = u_y(3) = v
        assert x[0] == pytest.approx(-x[2], rel=1e-6)
        assert x[1] == pytest.approx(x[3], rel=1e-6)
        assert x[0] == pytest.approx(res.K1e * -1e-6, rel=1e-5)
        assert x[1] == pytest.approx(res.K2e * -1e-6, rel=1e-5)


def test_equilibrium_residual_is_zero(der):
    u, v, Delta = S("u"), S("v"), S("Delta")
    sol = {u: der["K1e"] * Delta, v: der["K2e"] * Delta}
    for x in (u, v):
        assert sp.simplify(sp.diff(der["psi_pre"], x).subs(sol)) == 0


def test_force_is_energy_derivative_and_clapeyron(der):
    """F = d psi / d Delta (24)-(25); at equilibrium psi = F Delta / 2 (linear elasticity)."""
    u, v, Delta = S("u"), S("v"), S("Delta")
    sol = {u: der["K1e"] * Delta, v: der["K2e"] * Delta}
    psi_eq = der["psi_pre"].subs(sol)
    assert sp.simplify(sp.diff(psi_eq, Delta) - der["k_pre"] * Delta) == 0
    assert sp.simplify(psi_eq - der["k_pre"] * Delta**2 / 2) == 0


def test_mirror_symmetry_of_contacts(der):
    for a, b in (("43", "42"), ("31", "21"), ("53", "62")):
        assert sp.simplify(der[f"du_n_{a}"] - der[f"du_n_{b}"]) == 0
        assert sp.simplify(der[f"du_s_{a}"] + der[f"du_s_{b}"]) == 0
    # discs on the symmetry axis feel no torque; the lower grain discs feel opposite torques
    assert der["torque_1"] == 0 and der["torque_4"] == 0
    assert sp.simplify(der["torque_2"] + der["torque_3"]) == 0


def at_infinity(expr, sym):
    """lim expr as sym -> oo for a rational function (substitute 1/e, cancel, e = 0)."""
    e = sp.Symbol("e", positive=True)
    return sp.cancel(sp.together(expr.subs(sym, 1 / e))).subs(e, 0)


def test_limits_by_hand(der):
    K1e, K2e = der["K1e"], der["K2e"]
    kL = S("kL")
    # rigid lateral support: no lateral motion; then one equation in v (worked by hand):
    # (3k1n + k1s + 3k2n + k2s) v = (3k1n + k1s) Delta
    k1n, k1s, k2n, k2s = (S(n) for n in ("k1n", "k1s", "k2n", "k2s"))
    assert at_infinity(K1e, kL) == 0
    assert sp.simplify(at_infinity(K2e, kL) - (3 * k1n + k1s) / (3 * k1n + k1s + 3 * k2n + k2s)) == 0
    # a rigid grain moves with disc 4: v -> Delta, u -> 0
    c = sp.Symbol("c", positive=True)
    rigid = {k1n: c * k1n, k1s: c * k1s}
    assert at_infinity(K2e.subs(rigid), c) == 1
    assert at_infinity(K1e.subs(rigid), c) == 0


def test_energy_balance_holds_at_theta_b(der):
    """psi_after(theta_b) = psi_before at breakage, for every choice (38)-(41)."""
    u, v, Delta, theta = S("u"), S("v"), S("Delta"), S("theta")
    rng = np.random.default_rng(3)
    p = random_params(rng, decades=1)
    p.update(k1n=3 * p["k2n"], k1s=3 * p["k2s"])  # alpha > 1 so that theta_b is real
    m = artefacts.derived_module()
    for choice in derivation.THETA_B_ENERGY:
        for tension in derivation.BROKEN_CONTACT_TENSION:
            res = closedform.evaluate(m, p, {"theta_b_energy": choice, "broken_contact_tension": tension})
            D = -res.Delta_b
            vals = {S(k): val for k, val in p.items()}
            vals.update({u: res.K1e * D, v: res.K2e * D, Delta: D})
            before = float(der["psi_before"].subs(vals))
            after = float(der[f"psi_after__{choice}__{tension}"].subs({**vals, theta: res.theta_b}))
            assert after == pytest.approx(before, rel=1e-9)


def test_generated_code_matches_sympy(der, mod):
    rng = np.random.default_rng(7)
    for _ in range(3):
        p = random_params(rng)
        extra = dict(u=1e-7, v=-3e-7, Delta=-1e-6, theta=2e-4, K1e=0.1, K2e=0.5, Delta_b=1e-6, theta_b=1e-4)
        vals = {**p, **extra}
        for name, q in der.quantities.items():
            f, args = mod.FUNCTIONS[name]
            with np.errstate(invalid="ignore"):
                got = float(f(*[vals[a] for a in args]))
            want = complex(q.expr.evalf(30, subs={s: vals[str(s)] for s in q.expr.free_symbols}))
            if want.imag:  # a negative radicand: closedform checks theta_rad before any sqrt
                assert math.isnan(got), name
                continue
            assert got == pytest.approx(want.real, rel=1e-9, abs=1e-300), name


def test_shear_criterion_is_met_exactly_at_breakage(mod):
    p = random_params(np.random.default_rng(11))
    res = closedform.breakage(mod, p, {"theta_b_energy": "paper_38", "broken_contact_tension": "spring"})
    fs = abs(res.contacts["4-3"]["Fs"])
    fn = res.contacts["3-2"]["Fn"]
    if res.criterion == "shear":
        assert fs == pytest.approx(p["C_S"], rel=1e-12)
        assert fn < p["C_N"] * (1 + 1e-12)
    else:
        assert fn == pytest.approx(p["C_N"], rel=1e-12)
        assert fs < p["C_S"] * (1 + 1e-12)


def test_tension_unreachable_when_3_2_closes(mod):
    """K1e > 0 (beta < 1 with the Sec. 4 ratios): the 3-2 contact is compressed, tension never met."""
    k2s = 5.25e4
    p = dict(k2s=k2s, k2n=0.6 * k2s, k1s=3 * k2s, k1n=3 * 0.6 * k2s, k1m=3 * k2s, k2m=k2s, kL=k2s,
             R=1.14e-3, C_N=3.58, C_S=0.7756, M_C=5.85e-3, mu_s=0.7, mu_m=0.02, muL_sigmaL=1e3)
    res = closedform.breakage(mod, p, {"theta_b_energy": "paper_38", "broken_contact_tension": "spring"})
    assert res.K1e > 0
    assert not res.criteria["tension"]["reachable"] and res.criteria["tension"]["reason"]
    assert res.criterion == "shear"
    assert not math.isnan(res.F_b)


def test_canonical_form_is_factor_and_computed_once_per_expression(der):
    """canonical() memoizes sympy's factor: the same form as factor gives, each expression factored once
    (the derivation asks again for 18 of its 47 canonical forms)."""
    for name in ("K1e", "k_pre", "theta_quad_c__paper_38__spring"):
        assert derivation.canonical(der[name]) == sp.factor(der[name])
    k1n, k2s, delta = S("k1n"), S("k2s"), S("Delta")
    e = (k1n**2 * delta - k2s**2 * delta) / (k1n * delta + k2s * delta)
    before = derivation.canonical.cache_info()
    assert derivation.canonical(e) == k1n - k2s
    assert derivation.canonical(e) is derivation.canonical(e)
    after = derivation.canonical.cache_info()
    assert after.misses - before.misses <= 1 and after.hits - before.hits >= 2
