"""Event-driven solver (grainbreak.events) against the incremental solver and the closed form."""

import numpy as np
import pytest

from grainbreak.generated import cache as artefacts
from grainbreak.solve import closedform
from grainbreak.solve import events
from grainbreak.model import parameters as params
from grainbreak.config import validate as config
from grainbreak.solve import incremental as solver
from grainbreak.solve.kinematics import Q_NAMES

SETS = ("fig5", "fig7_beta0.6")
ROT = ("free", "locked")


@pytest.fixture(scope="module")
def cfg():
    return config.load_config("config/config.yaml")


def pset(cfg, name):
    return params.resolve(cfg, name)


def paths(p, rotations, broken_tension="spring", steps=200):
    Db = events.solve_events(p, dmax=1.0, rotations=rotations, broken_tension=broken_tension).breakage["Delta_b"]
    dmax = 1.6 * Db
    e = events.solve_events(p, dmax=dmax, rotations=rotations, broken_tension=broken_tension)
    c = solver.solve(p, dmax=dmax, steps=steps, rotations=rotations, broken_tension=broken_tension)
    return e, c


@pytest.mark.parametrize("name", SETS)
@pytest.mark.parametrize("rotations", ROT)
@pytest.mark.parametrize("tension", ("spring", "none"))
def test_matches_incremental(cfg, name, rotations, tension):
    e, c = paths(pset(cfg, name), rotations, tension)
    eb, cb = e.breakage, c.breakage
    assert eb["criterion"] == cb["criterion"]
    for k in ("Delta_b", "F_b", "F_after"):
        assert abs(eb[k] / cb[k] - 1) < 1e-12, (k, eb[k], cb[k])
    # Excluded: only the grid points at Delta_b itself (the solver's breakage pair and, with
    # dmax = 1.6 Delta_b and 200 steps, grid point 125 which lands on Delta_b): their Delta differs
    # from ours by ~1e-14 relative, so which side of the drop they fall on is roundoff.  They are
    # checked against F_b / F_after instead.  No other point is excluded.
    x = c.Delta_push
    at_b = np.abs(x - eb["Delta_b"]) <= 1e-12 * eb["Delta_b"]
    assert at_b[cb["index_before"]] and at_b[cb["index_after"]] and at_b.sum() <= 3
    for F in c.F[at_b]:
        assert min(abs(F / eb["F_b"] - 1), abs(F / eb["F_after"] - 1)) < 1e-12
    x = x[~at_b]
    Fe = np.where(x < eb["Delta_b"], e.F_at(x, side="left"), e.F_at(x, side="right"))
    scale = np.max(np.abs(c.F))
    assert np.max(np.abs(Fe - c.F[~at_b])) <= 1e-10 * scale
    # the event points themselves: F_at reproduces F there, with the drop
    assert e.F_at(np.array([eb["Delta_b"]]), side="left")[0] == pytest.approx(eb["F_b"], rel=1e-14)
    assert e.F_at(np.array([eb["Delta_b"]]), side="right")[0] == pytest.approx(eb["F_after"], rel=1e-14)
    assert e.q.shape == (len(e.Delta_push), len(Q_NAMES[rotations]))
    assert e.Delta_push[0] == 0.0 and e.Delta_push[-1] == pytest.approx(c.Delta_push[-1], rel=1e-15)
    assert np.all(np.diff(e.Delta_push) >= 0)
    d = e.to_dict()
    assert d["breakage"]["Delta_b"] == eb["Delta_b"] and isinstance(d["F"], list)


def test_beta06_has_sliding_and_open_contacts(cfg):
    """The beta = 0.6 set really exercises the non-smooth laws (base slides, lateral opens)."""
    p = pset(cfg, "fig7_beta0.6")
    c = solver.solve(p, dmax=2e-5, steps=4, rotations="locked")
    assert c.sliding[-1][3] and c.sliding[-1][4] and c.open[-1][5] and c.open[-1][6]
    e = events.solve_events(p, dmax=1.6e-4, rotations="free")
    assert any(ev["kind"] == "slip starts" for ev in e.events)


@pytest.mark.parametrize("name", ("fig5", "fig7_beta2", "fig6_alpha1.5"))
def test_locked_slope_is_closed_form(cfg, name):
    """k_pre describes the all-stick elastic stage (for beta = 0.6 the base slides at once, so that
    set is not used here)."""
    p = pset(cfg, name)
    b = closedform.breakage(artefacts.derived_module(), p,
                            {"theta_b_energy": "paper_38", "broken_contact_tension": "spring"})
    e = events.solve_events(p, dmax=0.5 * b.Delta_b, rotations="locked")
    assert e.events[1]["kind"] == "end"          # no event before 0.5 Delta_b: one linear segment
    slope = e.F[1] / e.Delta_push[1]
    assert abs(slope / abs(b.k_pre) - 1) < 1e-12


def test_incremental_converges_to_events(cfg):
    """Interpolation error of the incremental curve (piecewise linear on its grid) against the exact
    path decreases as its steps grow (the kinks at the events get resolved)."""
    p = pset(cfg, "fig7_beta0.6")
    e = events.solve_events(p, dmax=1.0, rotations="free")
    dmax = 1.6 * e.breakage["Delta_b"]
    e = events.solve_events(p, dmax=dmax, rotations="free")
    Db = e.breakage["Delta_b"]
    x = np.linspace(0, dmax, 4001)
    x = x[np.abs(x - Db) > 1e-6 * Db]
    Fe = np.where(x < Db, e.F_at(x, "left"), e.F_at(x, "right"))
    errs = []
    for steps in (5, 15, 45, 135):
        c = solver.solve(p, dmax=dmax, steps=steps, rotations="free")
        ib = c.breakage["index_before"]
        Fi = np.where(x < Db, np.interp(x, c.Delta_push[:ib + 1], c.F[:ib + 1]),
                      np.interp(x, c.Delta_push[ib + 1:], c.F[ib + 1:]))
        errs.append(np.max(np.abs(Fi - Fe)))
    assert all(a > b for a, b in zip(errs, errs[1:])), errs
    assert errs[-1] < 0.05 * errs[0]


@pytest.mark.parametrize("bad, key", [
    (dict(dmax=-1.0), "dmax"), (dict(dmax=float("nan")), "dmax"), (dict(dmax="x"), "dmax"),
    (dict(rotations="spin"), "rotations"), (dict(broken_tension="glue"), "broken_tension"),
])
def test_bad_input(cfg, bad, key):
    kw = dict(dmax=1e-5, rotations="free", broken_tension="spring")
    kw.update(bad)
    with pytest.raises(ValueError, match=key):
        events.solve_events(pset(cfg, "fig5"), **kw)


@pytest.mark.parametrize("key, value", [("k1n", -1.0), ("mu_s", float("nan")), ("R", "big")])
def test_bad_parameter(cfg, key, value):
    p = dict(pset(cfg, "fig5"))
    p[key] = value
    with pytest.raises(ValueError, match=key):
        events.solve_events(p, dmax=1e-5)
    del p[key]
    with pytest.raises(ValueError, match=key):
        events.solve_events(p, dmax=1e-5)


def test_F_at_range(cfg):
    e = events.solve_events(pset(cfg, "fig5"), dmax=1e-5)
    with pytest.raises(ValueError, match="Delta_push"):
        e.F_at(np.array([2e-5]))


@pytest.mark.parametrize("name, dmax", [("fig5", 6e-5), ("fig7_beta0.6", 3e-4)])
@pytest.mark.parametrize("rotations", ROT)
def test_long_path_lateral_cap_and_slip_events(cfg, name, dmax, rotations):
    """Further on: lateral caps reached (fig5), slip / rolling starting after breakage (beta = 0.6)."""
    p = pset(cfg, name)
    e = events.solve_events(p, dmax=dmax, rotations=rotations)
    c = solver.solve(p, dmax=dmax, steps=300, rotations=rotations)
    kinds = {ev["kind"] for ev in e.events}
    assert ("lateral cap reached" in kinds) if name == "fig5" else ("slip starts" in kinds)
    Db = e.breakage["Delta_b"]
    x = c.Delta_push
    at_b = np.abs(x - Db) <= 1e-12 * Db
    x = x[~at_b]
    Fe = np.where(x < Db, e.F_at(x, side="left"), e.F_at(x, side="right"))
    assert np.max(np.abs(Fe - c.F[~at_b])) <= 1e-10 * np.max(c.F)


@pytest.mark.parametrize("name", SETS)
@pytest.mark.parametrize("rotations", ROT)
def test_contact_forces_at_the_event_points_are_the_solvers(cfg, name, rotations):
    """EventPath.forces / broken: at every solver grid point the forces interpolated linearly inside
    the event path's segment (modes fixed there, so affine in Delta) equal the incremental solver's."""
    e, c = paths(pset(cfg, name), rotations)
    assert e.forces.shape == (len(e.Delta_push), len(e.contacts), 3) and e.contacts == c.contacts
    ib = int(np.flatnonzero(e.broken)[0])
    assert not e.broken[:ib].any() and e.broken[ib:].all()
    assert e.Delta_push[ib] == e.Delta_push[ib - 1] == e.breakage["Delta_b"]
    scale = np.max(np.abs(c.forces))
    Db = e.breakage["Delta_b"]
    for x, f in zip(c.Delta_push, c.forces):
        if abs(x - Db) <= 1e-12 * Db:
            continue  # the breakage pair: roundoff decides the side (test_matches_incremental)
        side = "left" if x < Db else "right"
        j = int(np.clip(np.searchsorted(e.Delta_push, x, side=side), 1, len(e.Delta_push) - 1))
        x0, x1 = e.Delta_push[j - 1], e.Delta_push[j]
        w = (x - x0) / (x1 - x0) if x1 > x0 else 0.0
        fe = e.forces[j - 1] + w * (e.forces[j] - e.forces[j - 1])
        assert np.max(np.abs(fe - f)) <= 1e-10 * scale, (x, fe, f)
