"""Sec. 3 along both routes: consistency, the printed (56), scaling, bad choices."""

import pytest
import sympy as sp

from grainbreak.audit.indices import ctx_sec3, expand_index
from grainbreak.config import validate as config
from grainbreak.generated import cache as artefacts
from grainbreak.model import homogenization as H
from grainbreak.model import parameters as params
from grainbreak.paper import transcription
from grainbreak.solve import closedform
from grainbreak.solve import incremental as solver
from grainbreak.symbolic.symbols import S

CH = {"theta_b_energy": "paper_38", "broken_contact_tension": "spring"}


@pytest.fixture(scope="module")
def sec3(cfg):
    return cfg["sec3"]


def test_closed_form_path_equals_locked_solver_before_breakage(cfg, sec3):
    """Same kinematics (omega = 0, (23)) -> the same Sec. 3 quantities at the breakage point."""
    p = params.resolve(cfg, "fig6_alpha3")
    res = closedform.breakage(artefacts.derived_module(), p, CH)
    cf = H.closed_form_path(p, sec3, res)[1]  # just before breakage
    curve = solver.solve(p, dmax=1.2 * res.Delta_b, steps=12, rotations="locked")
    sv = H.along_curve(curve, sec3)[curve.breakage["index_before"]]
    for k in ("eps1", "eps2", "eps_v", "sigma_d", "sigma_d_avg", "X_t_43", "X_t_13"):
        assert sv[k] == pytest.approx(cf[k], rel=1e-8), k


def test_stress_formula_is_the_transcribed_56(sec3):
    """homogenization's sigma_1, sigma_2 = the index expansion of paper/equations/eq56.yaml in
    principal axes (eps_12 = eps_21 = 0), with its own e1, e2, X."""
    eq = transcription.load_equations(ids=["56"])["56"].items["sigma"]
    ctx = ctx_sec3()
    e1, e2, X = sp.symbols("e1 e2 X", real=True)
    comps = {}
    for i in (1, 2):
        val, _ = expand_index(eq.rhs, {"i": i, "j": i}, ctx)
        comps[i] = val
    en = {(1, 1): e1, (2, 2): e2, (1, 2): 0, (2, 1): 0}
    t1 = sp.Symbol("t1", real=True)
    et = {(1, 1): t1, (2, 2): t1 + X, (1, 2): 0, (2, 1): 0}
    rep = {}
    for (a, b), v in en.items():
        rep[sp.Symbol(f"eps{a}{b}", real=True)] = v
        rep[sp.Symbol(f"eps_pn{a}{b}", real=True)] = 0
        rep[sp.Symbol(f"eps_pt{a}{b}", real=True)] = v - et[a, b]
    N, R, V, kn, kt = (S(n) for n in ("N", "R", "V", "kn", "kt"))
    C = N * R**2 / (4 * V)
    want = {1: C * (kn * (3 * e1 + e2) - kt * X), 2: C * (kn * (e1 + 3 * e2) + kt * X)}
    for i in (1, 2):
        assert sp.simplify(comps[i].xreplace(rep) - want[i]) == 0
    # and the module's numbers are that formula
    p = dict(R=1e-3, k1n=3.0, k1s=2.0, k1m=1.0, k2n=1.5, k2s=1.0, k2m=1.0, kL=1.0)
    forces = {c.name: (0.0, 0.0, 0.0) for c in H.CONTACTS}
    forces["5-3"] = (-2e-6, 0.0, 0.0)
    forces["4-3"] = (-3e-6, 1e-6, 0.0)
    out = H.element(p, sec3, 0.0, -1e-6, forces, False, 1e-6)
    Cn = sec3["contacts_per_particle"] * p["R"] ** 2 / (4 * H.cell_area(sec3, p["R"]))
    assert out["sigma1"] == pytest.approx(Cn * (p["k1n"] * (3 * out["e1_n"] + out["e2_n"]) - p["k1s"] * out["X_t"]))


def test_scaling_stiffness_leaves_stress_at_breakage(cfg, sec3):
    p = params.resolve(cfg, "fig6_alpha3")
    mod = artefacts.derived_module()
    a = H.closed_form_path(p, sec3, closedform.breakage(mod, p, CH))[1]
    q = dict(p)
    for k in ("k1n", "k1s", "k1m", "k2n", "k2s", "k2m", "kL"):
        q[k] = 10 * p[k]
    b = H.closed_form_path(q, sec3, closedform.breakage(mod, q, CH))[1]
    # invariant but for the finite-geometry angle t43 = -asin((R - u_x3)/2R) of (51), u/R ~ 1e-3
    assert b["sigma_d"] == pytest.approx(a["sigma_d"], rel=1e-2)
    assert b["sigma_d"] != a["sigma_d"]
    assert b["eps2"] == pytest.approx(a["eps2"] / 10, rel=1e-10)


def test_average_stress_is_compressive_and_close_to_56_in_the_elastic_stage(cfg, sec3):
    """A cross-check, not an identity: both stresses of the element, same sign, within 5 % (fig6 sets)."""
    for name in ("fig6_alpha1.5", "fig6_alpha3"):
        p = params.resolve(cfg, name)
        res = closedform.breakage(artefacts.derived_module(), p, CH)
        pt = H.closed_form_path(p, sec3, res)[1]
        assert pt["sigma_d"] < 0 and pt["sigma_d_avg"] < 0
        assert pt["sigma_d_avg"] == pytest.approx(pt["sigma_d"], rel=0.05)


@pytest.mark.parametrize("bad, key", [({"cell_area": -1}, "cell_area"), ({"contacts_per_particle": 0}, "contacts"),
                                      ({"stiffness_in_56": "k3"}, "stiffness_in_56"), ({"nope": 1}, "nope")])
def test_bad_sec3_choice(bad, key, cfg):
    raw = {**cfg, "sec3": {**cfg["sec3"], **bad}}
    with pytest.raises(config.ConfigError, match=key):
        config.validate_config(raw)


@pytest.mark.parametrize("name", ["fig6_alpha3", "fig7_beta0.6"])
def test_element_along_the_event_path_is_the_solvers(cfg, sec3, name):
    """along_events: the Sec. 3 element from the event path's own state (exact at the events and, the
    state being affine inside a segment, at the points between) equals along_curve of the incremental
    solver at the same Delta: before and after breakage and at the end of the push."""
    from grainbreak.solve import events

    p = params.resolve(cfg, name)
    Db = events.solve_events(p, dmax=1.0).breakage["Delta_b"]
    e = events.solve_events(p, dmax=1.5 * Db)
    c = solver.solve(p, dmax=1.5 * Db, steps=30)
    pts, index = H.along_events(e, sec3, per_segment=3)
    assert len(index) == len(e.Delta_push) and index == sorted(index) and index[-1] == len(pts) - 1
    assert all(pts[i]["Delta"] == e.Delta_push[k] for k, i in enumerate(index))
    ref = H.along_curve(c, sec3)
    ib = int(next(k for k in range(len(e.broken)) if e.broken[k]))
    pairs = [(index[ib - 1], c.breakage["index_before"]), (index[ib], c.breakage["index_after"]), (index[-1], -1)]
    for i, j in pairs:
        for q in ("eps1", "eps2", "eps_v", "sigma_d", "sigma_d_avg", "X_t"):
            assert pts[i][q] == pytest.approx(ref[j][q], rel=1e-9, abs=1e-12 * max(1.0, abs(ref[0][q]))), (q, i, j)
    # a point inside a segment: the solver's grid point there
    k = next(k for k in range(1, len(c.Delta_push)) if 0.4 * Db < c.Delta_push[k] < 0.9 * Db)
    seg = [i for i, pt in enumerate(pts) if pt["Delta"] < Db]
    D = [pts[i]["Delta"] for i in seg]
    import numpy as np

    s_int = np.interp(c.Delta_push[k], D, [pts[i]["sigma_d"] for i in seg])
    assert s_int == pytest.approx(ref[k]["sigma_d"], rel=1e-5)  # (56) is not linear along a segment: ~2e-5


def test_figure_data_marks_every_breakage(cfg):
    """results/data/fig6.json / fig7.json: each route's break_index points at the breakage, before and
    after, at the breakage displacement of that route; the solver's curve is the exact event path."""
    from grainbreak.outputs.figdata import sec3_data

    d, pr = artefacts.derived_module(), artefacts.printed_module()
    for fig in ("fig6", "fig7"):
        data = sec3_data(cfg, fig, d, pr)
        assert data["solver"]["route"] == "events"
        for s in data["sets"].values():
            for key in ("closed_derived", "closed_printed", "solver"):
                r = s[key]
                i, j = r["break_index"]
                assert j == i + 1
                Db = r["breakage"]["Delta_b"]
                assert r["points"][i]["Delta"] == pytest.approx(Db, rel=1e-15)
                assert r["points"][j]["Delta"] == pytest.approx(Db, rel=1e-15)
                assert r["points"][i]["sigma_d"] != r["points"][j]["sigma_d"]  # the drop
                assert all(a["Delta"] <= b["Delta"] for a, b in zip(r["points"], r["points"][1:]))
