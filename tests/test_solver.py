"""Physics of the numerical solver (grainbreak.solver) against the closed form and first principles.

Tolerances.  The laws are piecewise linear and the solver converges to max|residual| <= 1e-12 x force
scale, so anything the closed form also gives (stiffness, u/Delta, v/Delta, breakage point) must
agree to roundoff: 1e-12 for ratios evaluated at a grid point, 1e-10 for the breakage point, which
goes through an interpolation and a re-solve.  The work-energy balance uses the trapezoidal rule for
the external work and for the dissipation; it is an exact identity (up to roundoff, 1e-12 of the
total work) in every step over which every contact law is linear (elastic, or sliding in a fixed
direction, since the caps are linear in F^n).  Where a non-linear elastic law has a kink inside a
step (a lateral contact reaching its cap), the trapezoidal rule misses the area of the kink, at most
|s1 - s0| h^2 / 8 for a slope change s1 - s0 of F(Delta) in a step h: that is the bound tested.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from grainbreak.generated import cache as artefacts
from grainbreak.solve import closedform
from grainbreak.symbolic import derivation
from grainbreak.model import parameters as params
from grainbreak.config import validate as config
from grainbreak.core.errors import SolverError
from grainbreak.solve import incremental as solver
from grainbreak.solve import newton
from grainbreak.model.geometry import CONTACTS

# beta = 1: rn_32 = 0 (3-2 neither opens nor closes) and the closed form divides by zero for the
# tension Delta_b, which it then reports unreachable -- expected, not a solver matter.

CHOICES = {"theta_b_energy": "paper_38", "broken_contact_tension": "spring"}
STIFF = ("k1n", "k1s", "k1m", "k2n", "k2s", "k2m", "kL")
BASE, LATERAL = [3, 4], [5, 6]          # indices of 3-1, 2-1 and 5-3, 6-2 in CONTACTS
I43, I42, I32 = 0, 1, 2


@pytest.fixture(scope="module")
def cfg():
    return config.load_config("config/config.yaml")


@pytest.fixture(scope="module")
def mod():
    return artefacts.derived_module()


def pset(cfg, name=None, **over):
    return params.resolve(cfg, name, over or None)


def closed(mod, p):
    return closedform.breakage(mod, p, CHOICES)


def call(mod, name, p):
    f, args = mod.FUNCTIONS[name]
    return float(f(*[p[a] for a in args]))


def run(p, dmax, steps=200, rotations="locked", broken_tension="spring"):
    c = solver.solve(p, dmax=dmax, steps=steps, rotations=rotations, broken_tension=broken_tension)
    for name in ("Delta_push", "F", "q", "forces", "residual", "W_ext", "E_stored", "D_friction", "E_released"):
        assert np.all(np.isfinite(getattr(c, name))), name   # never NaN
    return c


def rel(a, b):
    return abs(a - b) / abs(b)


# --- 1. locked rotations = the paper's kinematics: the closed form to roundoff -----------------------

# fig5 (alpha 3, beta 2), fig6 alpha 1.5, and sets chosen so that the closed form is valid up to
# breakage (nothing slides, no lateral spring pulls): alpha 2 / beta 3, beta 1, and beta 10 where the
# tension criterion at 3-2 governs.
VALID_SETS = [("fig5", {}), ("fig6_alpha1.5", {}), (None, dict(alpha=2.0, beta=3.0, k2s=5.25e5)),
              (None, dict(alpha=3.0, beta=1.0, k2s=5.25e5)), (None, dict(alpha=3.0, beta=10.0, k2s=5.25e5))]


@pytest.mark.parametrize("name,over", VALID_SETS)
def test_locked_elastic_stage_and_breakage_equal_closed_form(cfg, mod, name, over):
    p = pset(cfg, name, **over)
    b = closed(mod, p)
    assert b.criterion in ("shear", "tension")
    assert not [v for v in b.validity if "after breakage" not in v], b.validity  # closed form valid
    c = run(p, dmax=1.3 * b.Delta_b, steps=200)
    ib = c.breakage["index_before"]
    pre = slice(1, ib + 1)
    D = -c.Delta_push[pre]                                  # signed Delta < 0
    np.testing.assert_allclose(c.F[pre] / c.Delta_push[pre], b.k_pre, rtol=1e-12, atol=0)
    np.testing.assert_allclose(c.column("ux2")[pre] / D, b.K1e, rtol=1e-12, atol=0)   # u = K1e Delta
    np.testing.assert_allclose(c.column("uy2")[pre] / D, b.K2e, rtol=1e-12, atol=0)   # v = K2e Delta
    assert rel(c.breakage["Delta_b"], b.Delta_b) <= 1e-10
    assert rel(c.breakage["F_b"], b.F_b) <= 1e-10
    assert c.breakage["criterion"] == b.criterion
    # the governing contact is where the closed form says: 3-2 in tension, 4-3 / 4-2 in shear
    assert c.breakage["contact"] == ("3-2" if b.criterion == "tension" else "4-3")


def test_beta06_closed_form_is_not_the_model(cfg, mod):
    """beta = 0.6 (Fig. 7): the closed form's linear solution has the base contacts beyond the Coulomb
    cap and the lateral springs in tension.  The solver applies the caps and the no-tension law:
    the base contacts slide at exactly mu_s |F^n|, the lateral contacts open, the assembly is softer."""
    p = pset(cfg, "fig7_beta0.6")
    b = closed(mod, p)
    assert any("3-1 slides" in v for v in b.validity) and any("would pull" in v for v in b.validity)
    c = run(p, dmax=1.3 * b.Delta_b)
    ib = c.breakage["index_before"]
    for i in range(1, ib + 1):
        assert c.state_names(i, "sliding") == ["3-1", "2-1"]
        assert c.state_names(i, "open") == ["5-3", "6-2"]
    Fn, Fs = c.forces[1:ib + 1, BASE, 0], c.forces[1:ib + 1, BASE, 1]
    np.testing.assert_allclose(np.abs(Fs), p["mu_s"] * -Fn, rtol=1e-12)
    assert np.all(c.forces[:, LATERAL, 0] == 0.0)
    k_pre = c.F[1] / c.Delta_push[1]
    assert k_pre < b.k_pre * (1 - 1e-3)
    assert rel(c.breakage["Delta_b"], b.Delta_b) > 1e-3


def test_breakage_located_inside_the_step(cfg, mod):
    """The breakage Delta does not depend on the step size, and the criterion is met exactly there."""
    p = pset(cfg, "fig5")
    b = closed(mod, p)
    Db = [run(p, dmax=1.3 * b.Delta_b, steps=n).breakage["Delta_b"] for n in (3, 7, 13)]
    assert max(Db) - min(Db) <= 1e-12 * b.Delta_b
    for rot in ("locked", "free"):
        c = run(p, dmax=1.3 * b.Delta_b, steps=7, rotations=rot)
        ib = c.breakage["index_before"]
        assert abs(abs(c.forces[ib, I43, 1]) / p["C_S"] - 1) <= 1e-12
        assert np.all(np.abs(c.forces[ib - 1, :3, 1]) < p["C_S"])   # not met at the previous point


@pytest.mark.parametrize("rotations", ["locked", "free"])
def test_post_breakage_springs_start_from_reference(cfg, mod, rotations):
    """History convention: after breakage F = k2 (du) with du from the reference configuration.  For
    fig5 nothing slides after breakage, so the assembly is then the all-k2 linear system: its force is
    the closed-form k_pre of the set with k1 := k2, times Delta, from the drop onwards."""
    p = pset(cfg, "fig5")
    b = closed(mod, p)
    k_post = closed(mod, {**p, "k1n": p["k2n"], "k1s": p["k2s"], "k1m": p["k2m"]}).k_pre
    c = run(p, dmax=1.5 * b.Delta_b, rotations=rotations)
    ia = c.breakage["index_after"]
    assert not np.any(c.sliding[ia:, [0, 1, 3, 4]]) and not np.any(c.rolling[ia:])
    np.testing.assert_allclose(c.F[ia:] / c.Delta_push[ia:], k_post, rtol=1e-12)
    assert rel(c.breakage["F_after"], k_post * c.breakage["Delta_b"]) <= 1e-12
    # a broken contact that carries no tension can only make the broken assembly softer
    cn = run(p, dmax=1.5 * b.Delta_b, rotations=rotations, broken_tension="none")
    assert c.state_names(ia, "open") == ["3-2"] and cn.forces[ia, I32, 0] == 0.0 < c.forces[ia, I32, 0]
    assert cn.breakage["F_after"] < c.breakage["F_after"] * (1 - 1e-3)
    assert cn.breakage["F_b"] == c.breakage["F_b"]


# --- 2. free rotations -------------------------------------------------------------------------------

def test_free_rotations_change_the_response_when_disc3_wants_to_rotate(cfg, mod):
    p = pset(cfg, "fig5")
    b = closed(mod, p)
    torque3 = call(mod, "torque_3", p)             # d psi / d w3 / (R Delta) at the omega = 0 solution
    assert abs(torque3) > 1e-3 * p["k2s"]
    lk = run(p, dmax=1.3 * b.Delta_b, rotations="locked")
    fr = run(p, dmax=1.3 * b.Delta_b, rotations="free")
    k_l, k_f = lk.F[1] / lk.Delta_push[1], fr.F[1] / fr.Delta_push[1]
    dk = (k_f - k_l) / k_l
    dD = (fr.breakage["Delta_b"] - lk.breakage["Delta_b"]) / lk.breakage["Delta_b"]
    print(f"fig5: k_pre free/locked - 1 = {dk:.4g}, Delta_b free/locked - 1 = {dD:.4g}")
    assert abs(dk) > 1e-5 and abs(dD) > 1e-3
    assert k_f < k_l                    # one more free DOF can only soften an elastic system
    ib = fr.breakage["index_before"]
    scale = fr.Delta_push[1:ib + 1] / p["R"]
    w1, w2, w3, w4 = (fr.column(n)[1:ib + 1] for n in ("w1", "w2", "w3", "w4"))
    assert np.max(np.abs(w1) / scale) <= 1e-12 and np.max(np.abs(w4) / scale) <= 1e-12   # symmetry
    assert np.max(np.abs(w2 + w3) / scale) <= 1e-12                                      # w2 = -w3
    assert np.min(np.abs(w3) / scale) > 1e-3
    # disc 3 turns the way that lowers the energy: sign(w3) = -sign(d psi / d w3) with Delta < 0
    dpsi_dw3 = torque3 * p["R"] * (-fr.Delta_push[1:ib + 1])
    assert np.all(w3 * dpsi_dw3 < 0)


def test_free_equals_locked_when_no_torque(cfg, mod):
    """beta = 1 with k2m = k2s: the closed-form torque on disc 3 vanishes, so freeing the rotations
    changes nothing."""
    p = pset(cfg, None, alpha=3.0, beta=1.0, k2s=5.25e5)
    assert abs(call(mod, "torque_3", p)) <= 1e-12 * p["k2s"]
    b = closed(mod, p)
    lk = run(p, dmax=1.3 * b.Delta_b, steps=50, rotations="locked")
    fr = run(p, dmax=1.3 * b.Delta_b, steps=50, rotations="free")
    np.testing.assert_allclose(fr.F, lk.F, rtol=1e-10, atol=1e-12 * lk.F.max())
    assert rel(fr.breakage["Delta_b"], lk.breakage["Delta_b"]) <= 1e-10
    assert np.max(np.abs(fr.q[:, 4:])) <= 1e-12 * fr.Delta_push.max() / p["R"]


# --- 3. equilibrium and work-energy balance ----------------------------------------------------------

@pytest.mark.parametrize("rotations", ["locked", "free"])
@pytest.mark.parametrize("tension", ["spring", "none"])
def test_equilibrium_and_energy_fig5(cfg, mod, rotations, tension):
    p = pset(cfg, "fig5")
    b = closed(mod, p)
    c = run(p, dmax=1.5 * b.Delta_b, rotations=rotations, broken_tension=tension)
    assert np.max(c.residual) <= 1e-9
    W = c.W_ext[-1]
    ib, ia = c.breakage["index_before"], c.breakage["index_after"]
    # elastic stage: all external work is stored, nothing dissipated
    assert np.all(c.D_friction[:ib + 1] == 0.0)
    np.testing.assert_allclose(c.W_ext[:ib + 1], c.E_stored[:ib + 1], rtol=1e-12, atol=1e-14 * W)
    if rotations == "locked":  # and equals the closed-form energy F Delta / 2 = k_pre Delta^2 / 2
        assert rel(c.W_ext[ib], b.k_pre * b.Delta_b**2 / 2) <= 1e-10
    # overall, step by step and in total
    assert np.max(np.abs(c.imbalance)) <= 1e-12 * W
    assert abs(W - c.E_stored[-1] - c.D_friction[-1] - c.E_released[-1]) <= 1e-12 * W
    # breakage releases energy: the stored energy drops at fixed Delta (psi_after < psi_before)
    bk = c.breakage
    assert bk["E_released"] > 0.1 * bk["E_before"]
    assert abs(bk["E_before"] - bk["E_after"] - bk["D_drop"] - bk["E_released"]) <= 1e-15 * W
    assert c.E_stored[ia] < c.E_stored[ib]
    assert c.F[ia] < c.F[ib]                                  # the force drops


@pytest.mark.parametrize("rotations", ["locked", "free"])
def test_energy_balance_with_friction(cfg, mod, rotations):
    """beta = 0.6: base contacts slide from the start, 4-3 / 4-2 slide after breakage.  Without the
    dissipation term the balance would be off by D (a few % of the work, 1e10 x the tolerance)."""
    p = pset(cfg, "fig7_beta0.6")
    b = closed(mod, p)
    c = run(p, dmax=1.5 * b.Delta_b, rotations=rotations)
    assert np.max(c.residual) <= 1e-9
    W = c.W_ext[-1]
    assert c.D_friction[-1] > 0.01 * W
    assert np.all(np.diff(c.D_friction) >= -1e-14 * W)         # dissipation never negative
    assert np.max(np.abs(c.imbalance)) <= 1e-12 * W
    assert abs(W - c.E_stored[-1] - c.D_friction[-1] - c.E_released[-1]) <= 1e-12 * W


def test_energy_balance_kink_is_second_order(cfg, mod):
    """A lateral cap reached inside a step (mu^L sigma^L = 30 N/m: cap 0.034 N < 0.06 N at breakage)."""
    p = pset(cfg, "fig5", muL_sigmaL=30.0)
    totals = []
    for steps in (25, 50, 100):
        c = run(p, dmax=4e-6, steps=steps)
        h = 4e-6 / steps
        W = c.W_ext[-1]
        kink = np.flatnonzero(np.any(c.capped_lateral[1:] != c.capped_lateral[:-1], axis=1)) + 1
        assert len(kink) == 1 and kink[0] < c.breakage["index_before"] - 1
        k = kink[0]
        s0 = (c.F[k - 1] - c.F[k - 2]) / h
        s1 = (c.F[k + 1] - c.F[k]) / h
        bound = abs(s1 - s0) * h**2 / 8
        assert 0 < -c.imbalance[k] <= bound * (1 + 1e-6)      # F is concave at the kink
        assert np.max(np.abs(np.delete(c.imbalance, kink))) <= 1e-12 * W
        totals.append(abs(c.imbalance.sum()))
    assert totals[2] < totals[0] / 4                          # second order in the step


# --- 4. mirror symmetry ------------------------------------------------------------------------------

@pytest.mark.parametrize("rotations", ["locked", "free"])
@pytest.mark.parametrize("tension", ["spring", "none"])
def test_mirror_symmetry(cfg, mod, rotations, tension):
    p = pset(cfg, "fig5")
    b = closed(mod, p)
    c = run(p, dmax=1.5 * b.Delta_b, steps=60, rotations=rotations, broken_tension=tension)
    scale = np.max(np.abs(c.q[:, :4]))
    assert np.max(np.abs(c.column("ux2") + c.column("ux3"))) <= 1e-12 * scale
    assert np.max(np.abs(c.column("uy2") - c.column("uy3"))) <= 1e-12 * scale
    assert np.min(np.abs(c.column("ux2")[1:])) > 1e-3 * scale   # not trivially zero
    # contact forces mirror: 4-3 <-> 4-2, 3-1 <-> 2-1, 5-3 <-> 6-2 (F^n equal, F^s and M opposite)
    f = c.forces
    fs = np.max(np.abs(f[:, :, :2]))
    for a, bb in ((0, 1), (3, 4), (5, 6)):
        assert np.max(np.abs(f[:, a, 0] - f[:, bb, 0])) <= 1e-12 * fs
        assert np.max(np.abs(f[:, a, 1] + f[:, bb, 1])) <= 1e-12 * fs
    assert np.all(c.broken[:, :3] == c.broken[:, [0]])          # the bonds break together


# --- 5. scaling law ----------------------------------------------------------------------------------

@pytest.mark.parametrize("rotations", ["locked", "free"])
def test_stiffness_scaling(cfg, mod, rotations):
    """Strengths and caps are forces: multiplying every stiffness by c divides the displacements by c
    and leaves every force unchanged."""
    p = pset(cfg, "fig5")
    b = closed(mod, p)
    c0 = run(p, dmax=1.4 * b.Delta_b, steps=40, rotations=rotations)
    for cfac in (7.3, 0.042):
        ps = {**p, **{k: p[k] * cfac for k in STIFF}}
        cs = run(ps, dmax=1.4 * b.Delta_b / cfac, steps=40, rotations=rotations)
        assert rel(cs.breakage["Delta_b"] * cfac, c0.breakage["Delta_b"]) <= 1e-10
        assert rel(cs.breakage["F_b"], c0.breakage["F_b"]) <= 1e-10
        assert rel(cs.breakage["F_after"], c0.breakage["F_after"]) <= 1e-10
        np.testing.assert_allclose(cs.F, c0.F, rtol=1e-10, atol=1e-12 * c0.F.max())
        np.testing.assert_allclose(cs.q * cfac, c0.q, rtol=1e-9, atol=1e-12 * np.abs(c0.q).max())


# --- 6. bad input; errors ----------------------------------------------------------------------------

@pytest.mark.parametrize("key,value", [("k1n", -1.0), ("k2s", 0.0), ("kL", float("nan")), ("mu_s", -0.1),
                                       ("C_S", "x")])
def test_bad_parameter_names_the_key(cfg, key, value):
    p = pset(cfg, "fig5")
    p[key] = value
    with pytest.raises(ValueError, match=key):
        solver.solve(p, dmax=1e-6)


def test_missing_parameter_names_the_key(cfg):
    p = pset(cfg, "fig5")
    del p["M_C"]
    with pytest.raises(ValueError, match="M_C"):
        solver.solve(p, dmax=1e-6)


@pytest.mark.parametrize("kw,key", [(dict(steps=0), "steps"), (dict(steps=-3), "steps"), (dict(steps=2.5), "steps"),
                                    (dict(dmax=0.0), "dmax"), (dict(dmax=-1e-6), "dmax"),
                                    (dict(dmax=float("inf")), "dmax"), (dict(rotations="some"), "rotations"),
                                    (dict(broken_tension="glue"), "broken_tension")])
def test_bad_options_name_the_key(cfg, kw, key):
    args = dict(dmax=1e-6, steps=10)
    args.update(kw)
    with pytest.raises(ValueError, match=key):
        solver.solve(pset(cfg, "fig5"), **args)


def test_non_convergence_raises_solver_error(cfg, monkeypatch):
    monkeypatch.setattr(newton, "MAXIT", 0)
    with pytest.raises(SolverError, match=r"step 1 .*contact .*did not converge") as err:
        solver.solve(pset(cfg, "fig5"), dmax=1e-6, steps=5, rotations="free")
    assert err.value.step == 1


# --- bookkeeping --------------------------------------------------------------------------------------


def test_to_dict_is_json(cfg):
    c = solver.solve(pset(cfg, "fig5"), dmax=4e-6, steps=10, rotations="locked")
    d = json.loads(json.dumps(c.to_dict()))
    assert len(d["Delta_push"]) == len(d["F"]) == len(d["q"]) == 13      # 11 grid points + before/after
    assert d["breakage"]["criterion"] == "shear" and d["breakage"]["contact"] == "4-3"
    assert math.isclose(d["breakage"]["Delta_b"], c.breakage["Delta_b"])
    assert d["q_names"] == ["ux2", "uy2", "ux3", "uy3"]


# --- the work of Newton: each point evaluated once ----------------------------------------------------

@pytest.mark.parametrize("rotations", ["locked", "free"])
def test_newton_evaluates_each_iterate_once(cfg, mod, monkeypatch, rotations):
    """The line search's accepted trial is the next iterate (grainbreak.solve.newton.equilibrate): its
    evaluation is used, not made again.  So within one solve of Newton no unknowns are evaluated twice
    at the same Delta and base state, and every state returned is the evaluation at its own unknowns."""
    from grainbreak.solve.assembly import Assembly

    seen, repeats = {}, []
    evaluate = Assembly.evaluate

    def recording(self, q, Delta, base, broken):
        key = (q.tobytes(), float(Delta), id(base), bool(broken))
        if key in seen.setdefault(newton_call[0], set()):
            repeats.append(key)
        seen[newton_call[0]].add(key)
        return evaluate(self, q, Delta, base, broken)

    newton_call, iterations = [0], []
    equilibrate = newton.equilibrate

    def counting(asm, base, Delta, guess, broken):
        newton_call[0] += 1
        st = equilibrate(asm, base, Delta, guess, broken)
        iterations.append(st.iterations)
        again = evaluate(asm, st.q, Delta, base, broken)[0]
        assert again.f.tobytes() == st.f.tobytes() and again.residual == st.residual
        return st

    monkeypatch.setattr(Assembly, "evaluate", recording)
    monkeypatch.setattr(newton, "equilibrate", counting)
    p = pset(cfg, "fig7_beta0.6")   # slides, opens and rolls: Newton takes several iterations
    run(p, dmax=3 * closed(mod, p).Delta_b, steps=40, rotations=rotations)
    assert newton_call[0] > 40 and sum(iterations) >= 3  # the line search was used
    assert not repeats


def test_condition_number_is_numpys():
    """newton.condition_number gives np.linalg.cond's float, bit for bit, for matrices well and badly
    conditioned, singular and zero, and NaN where np.linalg.cond gives NaN."""
    rng = np.random.default_rng(3)
    mats = []
    for n in (3, 6, 9, 12):
        A = rng.standard_normal((n, n))
        mats += [A, A @ A.T, A @ np.diag(10.0 ** -np.arange(n)) @ A.T]
        S = A.copy()
        S[-1] = S[0]  # singular: rank n - 1
        mats += [S, np.zeros((n, n)), np.diag([1.0] * (n - 1) + [1e-320])]
    for K in mats:
        want = np.linalg.cond(K)
        got = newton.condition_number(K)
        assert isinstance(got, float)
        assert got == float(want) or (math.isinf(got) and math.isinf(want)), (K, got, want)
    K = np.eye(4)
    K[1, 2] = np.nan
    try:
        want = np.linalg.cond(K)
    except np.linalg.LinAlgError:
        with pytest.raises(np.linalg.LinAlgError):
            newton.condition_number(K)
    else:
        assert math.isnan(want) and math.isnan(newton.condition_number(K))


@pytest.mark.parametrize("rotations", ["locked", "free"])
def test_solve_is_the_same_with_numpys_condition_number(cfg, mod, monkeypatch, rotations):
    """A solve that slides, opens and rolls gives the same bytes (every recorded array, the tangent's
    condition numbers included) whether Newton reads newton.condition_number or np.linalg.cond."""
    p = pset(cfg, "fig7_beta0.6")
    dmax = 3 * closed(mod, p).Delta_b
    ours = run(p, dmax=dmax, steps=40, rotations=rotations)
    monkeypatch.setattr(newton, "condition_number", lambda K: float(np.linalg.cond(K)))
    numpys = run(p, dmax=dmax, steps=40, rotations=rotations)
    for name in ("Delta_push", "F", "q", "forces", "residual", "iterations", "tangent_cond", "sliding",
                 "rolling", "open"):
        assert getattr(ours, name).tobytes() == getattr(numpys, name).tobytes(), name
    assert np.isfinite(ours.tangent_cond).any()
