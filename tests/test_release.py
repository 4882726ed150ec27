"""The release of the bonds' force at breakage (grainbreak.solve.release, config solver.breakage_release):
one implicit step or in substeps; every end state against every law and cap; the other one-step answer of
issue #15 (return mapping committed at the unequilibrated breakage configuration) reproduced and refuted."""

import pytest

from grainbreak.core.errors import ConfigError
from grainbreak.model import parameters as P
from grainbreak.solve import incremental as inc
from grainbreak.solve.events import solve_events
from grainbreak.solve.newton import equilibrate_robust
from grainbreak.solve.release import release, violations

#: the point of issue #15, part 4 (alpha = 3, beta = 0.6, k2s = 5.25e4 N/m, kL = 1 N/m, rotations free)
ISSUE = {"alpha": 3.0, "beta": 0.6, "k2s": 5.25e4, "kL": 1.0}
#: the independent solver's answers quoted in the issue (one step, 100 substeps)
INDEPENDENT_ONE_STEP, INDEPENDENT_GRADUAL = 1.7351, 1.7225


@pytest.fixture(scope="module")
def issue_point(cfg):
    p = P.resolve(cfg, cfg["figures"]["fig5"]["parameter_set"], ISSUE)
    dmax = 1.5 * solve_events(p, dmax=1.0).breakage["Delta_b"]
    return p, dmax


@pytest.fixture(scope="module")
def switched(issue_point, monkeypatch_module):
    """The assembly, the switched state at breakage (post laws, history at breakage) and q_b, taken from
    the solver's own call of release()."""
    p, dmax = issue_point
    seen = {}
    orig = inc.release

    def spy(asm, base, Delta, q, how, n):
        seen.update(asm=asm, base=base, Delta=Delta, q=q.copy())
        return orig(asm, base, Delta, q, how, n)

    monkeypatch_module.setattr(inc, "release", spy)
    inc.solve(p, dmax=dmax, steps=200)
    return seen


@pytest.fixture(scope="module")
def monkeypatch_module():
    mp = pytest.MonkeyPatch()
    yield mp
    mp.undo()


def test_instantaneous_end_state_satisfies_every_law_in_one_step(switched):
    s = switched
    st, _ = release(s["asm"], s["base"], s["Delta"], s["q"])
    assert violations(s["asm"], s["base"], st) == []
    assert st.rolling[:5].all()  # every frictional contact at its rolling cap: the release is path-dependent


def test_one_substep_is_instantaneous(switched):
    s = switched
    a, _ = release(s["asm"], s["base"], s["Delta"], s["q"])
    b, _ = release(s["asm"], s["base"], s["Delta"], s["q"], "gradual", 1)
    assert a.F == b.F


def test_gradual_converged_and_satisfies_the_laws_along_its_path(switched):
    s = switched
    F = {n: release(s["asm"], s["base"], s["Delta"], s["q"], "gradual", n)[0] for n in (50, 100, 200)}
    assert abs(F[100].F - F[200].F) <= 1e-9 * F[200].F
    assert abs(F[50].F - F[100].F) <= 1e-9 * F[100].F
    assert violations(s["asm"], s["base"], F[100], one_step=False) == []
    # as ONE step it would not be admissible: 4-3 and 4-2 slipped during the release and stick below the cap now
    bad = violations(s["asm"], s["base"], F[100])
    assert bad and all(b.startswith(("4-3", "4-2")) for b in bad)
    inst, _ = release(s["asm"], s["base"], s["Delta"], s["q"])
    assert F[100].F < inst.F * (1 - 5e-3)  # the path dependence is not roundoff
    assert abs(F[100].F - INDEPENDENT_GRADUAL) < 1e-4


def test_the_other_one_step_answer_books_slip_at_a_state_that_was_never_in_equilibrium(switched):
    """1.7351 N of the independent solver: the return mapping evaluated (and its slip committed) at the
    breakage configuration before re-equilibration, then one step.  Its end state is an equilibrium of the
    laws with its own history, but as one step from breakage 4-3 and 4-2 carry slip and end below their cap."""
    s = switched
    asm, base = s["asm"], s["base"]
    st0 = asm.evaluate(s["q"], s["Delta"], base, True)[0]
    assert st0.sliding[0] and st0.sliding[1]  # the unequilibrated trial: the broken bonds 4-3, 4-2 slide
    st = equilibrate_robust(asm, st0, s["Delta"], s["q"].copy(), True)
    assert abs(st.F - INDEPENDENT_ONE_STEP) < 1e-4
    assert violations(asm, st0, st, one_step=False) == []
    bad = violations(asm, base, st)
    assert len(bad) == 2 and all("below its cap" in b for b in bad)


def test_events_follow_the_same_release(issue_point):
    p, dmax = issue_point
    for how in ("instantaneous", "gradual"):
        e = solve_events(p, dmax=dmax, breakage_release=how)
        c = inc.solve(p, dmax=dmax, steps=200, breakage_release=how)
        assert abs(e.breakage["F_after"] - c.breakage["F_after"]) <= 1e-12 * c.breakage["F_after"]
        assert c.breakage["law_check"] == []
        assert abs(e.F[-1] - c.F[-1]) <= 1e-9 * c.F[-1]


def test_no_cap_active_no_effect(cfg):
    """Where nothing slides or rolls during the release (the Fig. 5 set) both choices agree to rounding."""
    p = P.resolve(cfg, cfg["figures"]["fig5"]["parameter_set"])
    dmax = 1.5 * solve_events(p, dmax=1.0).breakage["Delta_b"]
    a = inc.solve(p, dmax=dmax, steps=50).breakage
    b = inc.solve(p, dmax=dmax, steps=50, breakage_release="gradual").breakage
    assert a["sliding_after"] == a["rolling_after"] == []
    assert abs(a["F_after"] - b["F_after"]) <= 1e-12 * a["F_after"]


@pytest.mark.parametrize("how,n", [("slow", 10), ("gradual", 0), ("gradual", 2.5), ("gradual", True)])
def test_bad_release_refused(issue_point, how, n):
    p, dmax = issue_point
    with pytest.raises(ConfigError, match="release"):
        inc.solve(p, dmax=dmax, steps=10, breakage_release=how, release_substeps=n)
    with pytest.raises(ConfigError, match="release"):
        solve_events(p, dmax=dmax, breakage_release=how, release_substeps=n)


def test_cli_release_flag():
    import json
    import subprocess
    import sys

    out = {}
    for how in ("instantaneous", "gradual"):
        r = subprocess.run([sys.executable, "-m", "grainbreak.cli", "breakage", "--solver", "incremental", "--json",
                            "--release", how, *sum((["--set", f"{k}={v}"] for k, v in ISSUE.items()), [])],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr
        d = json.loads(r.stdout)
        assert d["breakage_release"] == how
        out[how] = d["F_after"]
    assert abs(out["gradual"] - INDEPENDENT_GRADUAL) < 1e-4 and out["instantaneous"] > out["gradual"]
    r = subprocess.run([sys.executable, "-m", "grainbreak.cli", "breakage", "--solver", "incremental",
                        "--release-substeps", "0"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1


def _same_curve(a, b):
    import dataclasses

    import numpy as np

    for f in dataclasses.fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if isinstance(x, np.ndarray):
            assert x.dtype == y.dtype and x.shape == y.shape and np.array_equal(x, y, equal_nan=True), f.name
        else:
            assert x == y, f.name


@pytest.mark.parametrize("options", [
    {"rotations": "free"},
    {"rotations": "locked", "broken_tension": "none"},
    {"rotations": "free", "broken_history": "breakage"},
])
def test_every_release_from_one_path_is_its_own_solve_value_for_value(issue_point, options):
    """solve_releases computes the path up to breakage once; each release's curve is that of its own
    solve() call, bit for bit (what model_entries' release entry relies on); with no breakage in the
    push (dmax short of it) too."""
    from grainbreak.model.choices import BREAKAGE_RELEASE

    p, dmax = issue_point
    for d in (dmax, dmax / 3):  # dmax = 1.5 Delta_b (issue_point): through breakage, and short of it
        both = inc.solve_releases(p, dmax=d, steps=60, releases=BREAKAGE_RELEASE, release_substeps=20, **options)
        assert list(both) == list(BREAKAGE_RELEASE)
        for how in BREAKAGE_RELEASE:
            _same_curve(both[how], inc.solve(p, dmax=d, steps=60, breakage_release=how, release_substeps=20,
                                             **options))
        assert (both["instantaneous"].breakage is None) == (d < dmax)
        if d == dmax:  # the two releases differ at this point (issue #15): the test compares something
            assert both["instantaneous"].breakage["F_after"] != both["gradual"].breakage["F_after"]
