"""Property-based tests (hypothesis): the physics holds across parameter space, not at a few points."""

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from grainbreak.generated import cache as artefacts
from grainbreak.solve import closedform
from grainbreak.solve import incremental as solver

CH = {"theta_b_energy": "paper_38", "broken_contact_tension": "spring"}
STIFF = ("k1n", "k1s", "k1m", "k2n", "k2s", "k2m", "kL")
MOD = artefacts.derived_module()

ratio = st.floats(min_value=-0.3, max_value=1.2).map(lambda x: 10.0**x)  # 0.5 .. 16


@st.composite
def param_sets(draw):
    k2s = 10.0 ** draw(st.floats(min_value=3, max_value=7))
    alpha, beta, gl = draw(ratio), draw(ratio), draw(ratio)
    return dict(R=10.0 ** draw(st.floats(min_value=-4, max_value=-2)), k2s=k2s, k2n=beta * k2s, k2m=k2s,
                k1s=alpha * k2s, k1n=alpha * beta * k2s, k1m=alpha * k2s, kL=gl * k2s, mu_s=0.7, mu_m=0.02,
                muL_sigmaL=1e9, C_N=draw(st.floats(min_value=0.5, max_value=5.0)),
                C_S=draw(st.floats(min_value=0.1, max_value=2.0)), M_C=5.85e-3)


FAST = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@FAST
@given(param_sets(), st.floats(min_value=-3, max_value=3).map(lambda x: 10.0**x))
def test_scaling_law(p, c):
    """All stiffnesses x c: Delta_b / c, F_b and F_after unchanged (the strengths set the forces)."""
    a = closedform.evaluate(MOD, p, CH)
    q = {**p, **{k: c * p[k] for k in STIFF}}
    b = closedform.evaluate(MOD, q, CH)
    assert b.criterion == a.criterion
    assert math.isclose(b.Delta_b, a.Delta_b / c, rel_tol=1e-11)
    assert math.isclose(b.F_b, a.F_b, rel_tol=1e-11)
    if a.F_after is not None:
        assert math.isclose(b.F_after, a.F_after, rel_tol=1e-10)


@FAST
@given(param_sets())
def test_closed_form_is_a_stable_loading_path(p):
    """Positive stiffness before breakage (F rises with the push); the governing criterion is met first."""
    r = closedform.evaluate(MOD, p, CH)
    assert r.k_pre > 0
    reach = [c["Delta_b"] for c in r.criteria.values() if c["reachable"]]
    assert r.Delta_b == min(reach)
    assert r.F_b == r.k_pre * r.Delta_b


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(param_sets(), st.sampled_from(["free", "locked"]))
def test_solver_equilibrium_symmetry_energy(p, rotations):
    r = closedform.evaluate(MOD, p, CH)
    curve = solver.solve(p, dmax=1.3 * r.Delta_b, steps=12, rotations=rotations)
    assert curve.residual.max() <= 1e-9
    ux2, ux3 = curve.column("ux2"), curve.column("ux3")
    scale = curve.Delta_push.max()  # mirror symmetry relative to the displacement scale of the path
    assert np.abs(ux2 + ux3).max() <= 1e-10 * scale
    assert np.abs(curve.column("uy2") - curve.column("uy3")).max() <= 1e-10 * scale
    b = curve.breakage
    if b is not None:
        i = b["index_before"]
        assert math.isclose(curve.W_ext[i], curve.E_stored[i] + curve.D_friction[i], rel_tol=1e-6, abs_tol=1e-18)
    if rotations == "locked" and not curve.sliding[: (b or {}).get("index_before", len(curve.F))].any() \
            and not curve.open[1:(b or {}).get("index_before", len(curve.F))][:, 5:].any():
        # nothing slides or opens before breakage: the closed form is exact there
        assert math.isclose(b["Delta_b"], r.Delta_b, rel_tol=1e-9)
