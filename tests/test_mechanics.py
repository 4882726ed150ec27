"""The breakage step and Sec. 3 checked against mechanics (issue #17): each test fails if its
evidence changes sign (an equilibrium residual, a dissipation, a 'plastic' strain, a factor)."""

import math

import pytest
import sympy as sp

from grainbreak.audit import mechanics, micropolar
from grainbreak.audit.claims import evaluate_claims, load_claims
from grainbreak.audit.indices import ctx_sec3
from grainbreak.audit.mechanics_impact import elastic_stage_numbers, energy_numbers, equilibrium_numbers
from grainbreak.audit.sec3 import OMEGA_AT_S, sec3_effect
from grainbreak.core.paths import PAPER_DIR
from grainbreak.generated import cache as artefacts
from grainbreak.model import homogenization as H
from grainbreak.model import parameters as params
from grainbreak.model.choices import OMEGA_AT_FACTOR
from grainbreak.model.route import disc_balance, states
from grainbreak.solve import closedform
from grainbreak.symbolic import derivation
from grainbreak.symbolic.symbols import S


@pytest.fixture(scope="module")
def derived(derivation_json):
    return derivation.load(derivation_json)


@pytest.fixture(scope="module")
def setup(cfg):
    return artefacts.derived_module(), params.resolve_choices(cfg)


@pytest.fixture(scope="module")
def claims(cfg):
    return {c["id"]: c for c in evaluate_claims(load_claims(PAPER_DIR), artefacts.derived_module(),
                                                artefacts.printed_module(), cfg)}


# --- (1) (42)-(43): not an equilibrium; F_after / F_b = 1/alpha by construction ------------------
def test_state_after_breakage_carries_an_unbalanced_force(cfg, setup):
    rows = equilibrium_numbers(*setup[:1], cfg, setup[1])["per_set"]
    for name, r in rows.items():
        drop = r["F_b_N"] - r["F_after_N"]
        assert drop > 0, name
        assert r["before_max_residual_N"] < 1e-9 * r["F_b_N"], name  # the elastic state is an equilibrium
        # discs 2 and 3 together: exactly the drop, upwards (positive y), half each by symmetry
        assert r["after_Fy_discs23_N"] == pytest.approx(drop, rel=1e-9), name
        assert r["after_Fy_disc3_N"] == pytest.approx(drop / 2, rel=1e-9), name
        assert r["alpha_F_after_over_F_b"] == pytest.approx(1.0, abs=1e-12), name


def test_equilibrium_residual_is_the_drop_symbolically(derived):
    eq = mechanics.equilibrium_facts(derived)
    assert eq["Rv_minus_drop"] == 0
    assert sp.simplify(eq["ratio_sec4"] - 1 / S("alpha")) == 0
    # the horizontal residual vanishes only for alpha = 1 or k2n = k2s
    Ru = eq["Ru_sec4"]
    assert sp.simplify(Ru.subs(S("alpha"), 1)) == 0 and sp.simplify(Ru.subs(S("k2n"), S("k2s"))) == 0
    assert Ru.subs({S("alpha"): 3, S("k2n"): 2, S("k2s"): 1, S("kL"): 1}) != 0


def test_the_residual_is_simplified_as_sympy_does_and_zero_only_when_it_cancels_to_zero():
    """The shortcut of equilibrium_facts: 0 for a rational function that is identically zero (over the
    rationals, tested in sympy's field of rational functions, or with sqrt(3) in it), sympy's simplify
    for any other."""
    x, y = S("k1n"), S("k2n")
    zero = sp.expand(x / (x + y) + y / (x + y) - 1)
    assert zero != 0 and mechanics._simplified(zero) == 0
    assert mechanics._simplified(x / (x + y) - 1 + y / (x + y)) is sp.S.Zero  # not expanded first
    zero_sqrt3 = sp.sqrt(3) * (x + y) ** 2 / y - sp.sqrt(3) * (x**2 + 2 * x * y + y**2) / y
    assert zero_sqrt3 != 0 and mechanics._simplified(zero_sqrt3) is sp.S.Zero
    assert mechanics._simplified(sp.sqrt(3) * (x + y) ** 2 / y) == sp.simplify(sp.expand(sp.sqrt(3) * (x + y) ** 2 / y))
    for e in (sp.expand(x / (x + y) + y / (x + y)), sp.sin(x) ** 2 + sp.cos(x) ** 2 - x, (x**2 - y**2) / (x - y)):
        assert mechanics._simplified(e) == sp.simplify(e) != 0


def test_disc_balance_is_minus_the_energy_gradient(cfg, setup):
    """disc_balance's signs, against a finite difference of the route's stored energy (disc 3, after)."""
    from grainbreak.model.route import contact_displacements, stored_energy

    mod, ch = setup
    p = params.resolve(cfg, "fig6_alpha3")
    after = states(p, closedform.breakage(mod, p, ch))[2]
    net = disc_balance(after["forces"], p["R"])
    h = 1e-12
    for k in (0, 1):
        moved = {d: list(v) for d, v in after["disp"].items()}
        moved[3][k] += h
        tot = contact_displacements({d: tuple(v) for d, v in moved.items()}, p["R"])
        base = contact_displacements(after["disp"], p["R"])
        dE = stored_energy(p, tot, True) - stored_energy(p, base, True)
        assert net[3][k] == pytest.approx(-dE / h, rel=1e-4)


# --- (2) (39) = (40): zero dissipation; psi_after smallest at theta = 0 ---------------------------
def test_constant_free_energy_dissipates_nothing_while_the_mechanical_route_releases_energy(cfg, setup):
    rows = energy_numbers(setup[0], cfg, setup[1])["per_set"]
    for name, r in rows.items():
        assert abs(r["dissipation_paper"]) < 1e-9 * r["psi_before_J"], name
        assert r["parked_in_rotation_percent"] > 0, name
        assert r["moment_8k2mR2theta_b_Nm"] > 0, name
        assert r["solver_released_percent"] > 0, name
        assert r["solver_E_before"] - r["solver_E_after"] > 0, name


def test_psi_after_is_smallest_at_theta_zero(derived):
    ds = mechanics.dissipation_facts(derived)
    th = S("theta")
    assert ds["moment"].subs(th, 0) == 0 and ds["convex"]
    assert ds["gap_minus_bonds"] == 0


# --- (3) (50)-(51): 'plastic' strain in the elastic stage --------------------------------------
def test_internal_variables_are_nonzero_where_nothing_slides(cfg, setup):
    rows = elastic_stage_numbers(setup[0], cfg, setup[1])["per_set"]
    for name, r in rows.items():
        assert r["paper_50_51"]["eps2_pn_over_eps2"] > 0.1, name  # same sign as eps2, a sizeable part of it
        for iv in ("zero", "least_squares"):
            assert r[iv]["eps2_pn"] == 0 and r[iv]["eps1_pn"] == 0 and r[iv]["X_p"] == 0, (name, iv)


def test_two_contacts_fix_one_combination_with_different_values(derived):
    es = mechanics.elastic_stage_facts(derived)
    assert es["ratio_32_53"] == -2
    assert es["sin2"][0] == es["sin2"][1] and es["sin2"][2] == es["sin2"][3] == 1


def test_least_squares_plastic_part_is_zero_on_the_solver_route_before_breakage(cfg, setup):
    from grainbreak.solve import incremental

    mod, ch = setup
    p = params.resolve(cfg, "fig6_alpha3")
    res = closedform.breakage(mod, p, ch)
    curve = incremental.solve(p, dmax=1.2 * res.Delta_b, steps=12, rotations="free")
    pts = H.along_curve(curve, {**cfg["sec3"], "internal_variables": "least_squares"})
    for pt in pts[:curve.breakage["index_before"] + 1]:
        assert abs(pt["eps2_p"]) < 1e-12 and abs(pt["eps1_p"]) < 1e-12


# --- (4) (45) gauge, (5) volumetric strain, (6) sign of f^L ----------------------------------------
def test_gauge_sqrt3R_scales_eps2_by_2_over_sqrt3(cfg, setup):
    mod, ch = setup
    dy, dx, ratio = micropolar.gauge_spacing()
    assert dy == sp.sqrt(3) * S("R") and dx == 2 * S("R") and ratio == 2 / sp.sqrt(3)
    p = params.resolve(cfg, "fig6_alpha3")
    res = closedform.breakage(mod, p, ch)
    a = H.closed_form_path(p, cfg["sec3"], res)[1]
    b = H.closed_form_path(p, {**cfg["sec3"], "eps2_gauge": "sqrt3R"}, res)[1]
    assert b["eps2"] / a["eps2"] == pytest.approx(2 / math.sqrt(3), rel=1e-12)
    assert b["sigma_d"] == pytest.approx(a["sigma_d"], rel=1e-12)  # (51) absorbs it into eps2^pn


def test_volumetric_reading_doubles_eps_v_and_keeps_the_verdicts(cfg, setup, claims):
    full, first = micropolar.areal_strain()
    e1, e2 = sp.symbols("eps1 eps2", real=True)
    assert sp.simplify(first / ((e1 + e2) / 2)) == 2
    for cid in ("C8-alpha-contraction", "C11-beta-contraction"):
        r = claims[cid]["readings"]["volumetric_strain=trace"]
        assert r["verdict"] == claims[cid]["verdict"]["derived"]
        assert r["effect_percent"] == pytest.approx(claims[cid]["effect_percent"]["derived"], abs=1e-9)


def test_fL_sign_flips_the_lateral_term(cfg, setup):
    with_f, with_FL = micropolar.fl_sign()
    f, FL, R, kL = sp.Symbol("f", real=True), sp.Symbol("F_L", real=True), S("R"), S("kL")
    assert sp.diff(with_f, f) * 2 * R * kL == -1 and sp.diff(with_FL, FL) * 2 * R * kL == 1
    mod, ch = setup
    p = params.resolve(cfg, "fig6_alpha3")
    res = closedform.breakage(mod, p, ch)
    a = H.closed_form_path(p, cfg["sec3"], res)[1]
    b = H.closed_form_path(p, {**cfg["sec3"], "fL_sign": "compression_positive"}, res)[1]
    assert a["eps1_p"] == 0  # (50) with the separation-positive force: eps1^pn = 0 in the elastic stage
    assert b["eps1_p"] / b["eps1"] == pytest.approx(2.0, rel=1e-12)


# --- (7) Sec. 1: (1), (7) checked; (11)-(12) for a general Phi; disc 3's fabric ----------------------
def test_sec1_items_1_and_7():
    eps, kap, other = micropolar.rigid_rotation()
    assert all(v == 0 for v in eps.values()) and kap == (0, 0) and other != 0
    rest, _ = micropolar.dissipation_7()
    assert rest == 0


def test_11_12_hold_for_centrosymmetric_phi_only():
    pc = micropolar.phi_coupling()
    assert pc["coupling_ok"]
    a, b = pc["harmonics"]
    odd = {a[0]: 0, a[2]: 0, b[0]: 0, b[2]: 0}
    for part in ("sigma", "mu"):
        assert all(sp.expand(v.subs(odd)) == 0 for v in pc[part].values())
        assert any(sp.expand(v.subs({x: 0 for x in a + b if x != a[0]})) != 0 for v in pc[part].values())


@pytest.mark.parametrize("order", [4, 1])
def test_phi_coupling_agrees_with_a_quadrature_of_psi(order):
    """phi_coupling's differences (d psi / d x minus (11) or (12)) against the same differences computed
    another way at random values of every symbol: psi and the printed integrals by an M-point trapezoid
    rule in theta (exact for a trigonometric polynomial of degree < M), d psi / d x by a central
    difference (exact for psi, which is quadratic, up to rounding)."""
    import numpy as np

    pc = micropolar.phi_coupling(order)
    a, b = pc["harmonics"]
    n_s = ctx_sec3()["n"]
    omega = sp.Symbol("omega", real=True)
    du_n = micropolar.homogeneous_contact(n_s, 0, "eps_pn", "kappa_p")[0].subs(omega, 0)
    du_s, dw = (e.subs(omega, 0) for e in micropolar.homogeneous_contact(n_s, 0, "eps_pt", "kappa_p")[1:])
    (thc,) = n_s[1].free_symbols
    names = sorted(set().union(*(v.free_symbols for part in ("sigma", "mu") for v in pc[part].values()),
                               du_n.free_symbols, du_s.free_symbols, dw.free_symbols,
                               {S(k) for k in ("R", "V", "N", "kn", "kt", "kr")}) - {thc}, key=str)
    rng = np.random.default_rng(7)
    val = {s: float(rng.uniform(0.3, 1.7)) for s in names}
    val.update({h: float(rng.uniform(-0.3, 0.3)) for h in a + b})  # the harmonics of Phi, Phi > 0
    M = 64
    theta = 2 * np.pi * np.arange(M) / M
    R, V, N, kn, kt, kr = (val[S(k)] for k in ("R", "V", "N", "kn", "kt", "kr"))
    phi = N / (2 * np.pi) * (1 + sum(val[a[k - 1]] * np.cos(k * theta) + val[b[k - 1]] * np.sin(k * theta)
                                     for k in range(1, order + 1)))
    quad = lambda f: float(np.sum(phi * f) * 2 * np.pi / M)  # noqa: E731
    n = (-np.sin(theta), np.cos(theta))
    t = (np.cos(theta), np.sin(theta))
    fns = [sp.lambdify([thc] + names, e, "numpy") for e in (du_n, du_s, dw)]

    def psi(v):
        args = [v[s] for s in names]
        dn, ds, dr = (np.broadcast_to(f(theta, *args), theta.shape) for f in fns)
        return quad(kn * dn**2 + kt * ds**2 + kr * R**2 * dr**2) / (4 * V)

    def d_psi(x, h=1e-3):
        return (psi({**val, x: val[x] + h}) - psi({**val, x: val[x] - h})) / (2 * h)

    sym = lambda name: val[sp.Symbol(name, real=True)]  # noqa: E731
    ee = {(k, l): sym(f"eps{k}{l}") - sym(f"eps_pn{k}{l}") for k, l in micropolar.IJ}
    et = {(k, l): sym(f"eps{k}{l}") - sym(f"eps_pt{k}{l}") for k, l in micropolar.IJ}
    ke = {k: sym(f"kappa{k}") - sym(f"kappa_p{k}") for k in (1, 2)}
    for i, j in micropolar.IJ:
        printed = 2 * R**2 / V * sum(kn * ee[k, l] * quad(n[i - 1] * n[j - 1] * n[k - 1] * n[l - 1])
                                     + kt * et[k, l] * quad(t[i - 1] * n[j - 1] * t[k - 1] * n[l - 1])
                                     for k, l in micropolar.IJ)
        want = d_psi(sp.Symbol(f"eps{i}{j}", real=True)) - printed
        assert float(pc["sigma"][i, j].subs(val)) == pytest.approx(want, rel=1e-7, abs=1e-9)
    for i in (1, 2):
        printed = 2 * R**4 / V * (kt + kr) * sum(ke[j] * quad(n[i - 1] * n[j - 1]) for j in (1, 2))
        want = d_psi(sp.Symbol(f"kappa{i}", real=True)) - printed
        assert float(pc["mu"][(i,)].subs(val)) == pytest.approx(want, rel=1e-7, abs=1e-9)


def test_disc3_fabric_is_anisotropic_and_lowers_the_stress(cfg, setup):
    _, F, T = micropolar.disc3_fabric()
    iso = micropolar.isotropic_fabric()
    assert F[0, 0] > iso[0, 0] > F[1, 1] and F[0, 1] == 0
    assert any(v != 0 for v in T.values())
    imp = sec3_effect(setup[0], cfg, setup[1], "fabric")
    assert all(v["sigma_peak"] < 0 for v in imp["percent"]["fabric=disc3"].values())


def test_fabric_stress_of_a_uniform_ring_is_56():
    M, R, V, kn, kt, e1, e2, X = 12, 1.3, 2.0, 3.0, 1.5, 0.3, -0.7, 0.2
    sg = H.fabric_stress([2 * math.pi * k / M for k in range(M)], e1, e2, X, kn, kt, R, V, 1.0, (0.4, -0.2))
    C = M * R**2 / (4 * V)
    assert sg[0, 0] == pytest.approx(C * (kn * (3 * e1 + e2) - kt * X))
    assert sg[1, 1] == pytest.approx(C * (kn * (e1 + 3 * e2) + kt * X))


# --- (8) where omega is taken in (9) --------------------------------------------------------------
def test_kappa_term_of_9_depends_on_where_omega_is_taken(cfg, setup):
    s, factor = micropolar.kappa_factor()
    assert sp.expand(factor - (1 - 2 * s)) == 0
    for k, sv in OMEGA_AT_S.items():
        assert float(factor.subs(s, sv)) == OMEGA_AT_FACTOR[k]
    assert micropolar.compatibility() == [{sp.Symbol("kappa1", real=True): 0, sp.Symbol("kappa2", real=True): 0}]
    imp = sec3_effect(setup[0], cfg, setup[1], "omega_at")["percent"]["omega_at=contact_point"]
    for v in imp.values():
        assert v["sigma_peak"] == 0 and v["sigma_drop"] != 0  # only where contacts rotate (after breakage)


# --- (9) verdicts with margins ----------------------------------------------------------------------
def test_verdicts_carry_their_size_and_flat_is_within_the_tolerance(cfg, claims):
    tol = cfg["claims"]["flat_tolerance_percent"]
    c8 = claims["C8-alpha-contraction"]
    assert c8["verdict_other_reading_of_44"]["derived"] == "flat"
    assert 0 < c8["effect_other_reading_of_44"]["derived"] < tol
    c5 = claims["C5-alpha-peak"]
    assert c5["verdict"]["derived"] == "fails" and c5["effect_percent"]["derived"] < 0
    assert c5["readings"]["internal_variables=zero"]["verdict"] == "holds"
    assert c5["readings"]["internal_variables=zero"]["effect_percent"] > tol
    for cid in ("C4-fig5-drop", "C7-alpha-drop"):
        assert "by construction" in " ".join(claims[cid]["evidence"])


def test_flat_tolerance_zero_restores_holds(cfg):
    raw = {**cfg, "claims": {"flat_tolerance_percent": 0.0}}
    out = {c["id"]: c for c in evaluate_claims(load_claims(PAPER_DIR), artefacts.derived_module(),
                                               artefacts.printed_module(), raw)}
    assert out["C8-alpha-contraction"]["verdict_other_reading_of_44"]["derived"] == "holds"
