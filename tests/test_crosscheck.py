"""The LAMMPS cross-check (issue #7): a fast version of the comparison, the driver's conventions.

LAMMPS is pinned in environment.lock (wheels `lammps` and `mpich`), so these tests run in CI; they
fail, not skip, when it cannot be loaded.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from grainbreak.cli import QUICK
from grainbreak.config import validate as config
from grainbreak.model import parameters as params
from grainbreak.solve.incremental import solve
from grainbreak.verify.lammps import compare as X
from grainbreak.verify.lammps import engine as XE
from grainbreak.verify.lammps import runs as XR
from grainbreak.verify.lammps import sets as XS

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def settings(cfg):
    return cfg["crosscheck"]


@pytest.fixture(scope="module")
def p(cfg, settings):
    return params.resolve(cfg, settings["parameter_set"])


@pytest.fixture(scope="module")
def quick(cfg, p, settings):
    """The whole comparison with few increments and no repeats (about half a second)."""
    return XR.crosscheck(p, dict(settings, **QUICK), cfg["sec3"])


def test_lammps_loads_without_environment_variables():
    code = ("import os; os.environ.pop('LD_LIBRARY_PATH', None); "
            "from grainbreak.verify.lammps.engine import lammps_version; print(lammps_version())")
    env = {k: v for k, v in __import__("os").environ.items() if k != "LD_LIBRARY_PATH"}
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    assert int(r.stdout.strip()) >= 20230802  # bpm/rotational with `smooth no`, granular rolling sds


def test_bond_forces_read_from_lammps_match_the_solver_at_small_push(p, settings):
    """The driver's split of LAMMPS's bond forces into F^n, F^s (signs of contact.py) and its moments."""
    d = 0.02 * X.dmax_for(p, 1.0)
    run = XE.run_lammps(p, dmax=d, **dict(settings, loading_steps=20000, checks=20, rate_check=False))
    last = [q for q in run["points"] if "bonds" in q][-1]
    curve = solve(p, dmax=last["Delta"], steps=1, **X.SOLVER_OPTIONS)
    scale = np.max(np.abs(curve.forces[-1][:3, :2]))
    for i, name in enumerate(("4-3", "4-2", "3-2")):
        Fn, Fs, M = last["bonds"][name]
        ref = curve.forces[-1][i]
        assert abs(Fn - ref[0]) < 2e-3 * scale, (name, Fn, ref[0])
        assert abs(Fs - ref[1]) < 2e-3 * scale, (name, Fs, ref[1])
        assert abs(M - ref[2]) < 2e-3 * scale * p["R"] + 1e-3 * abs(ref[2]), (name, M, ref[2])
    # compression in the bonds 4-3, 4-2 below disc 4 (F^n < 0), tension in 3-2 (F^n > 0), Fig. 2
    assert last["bonds"]["4-3"][0] < 0 < last["bonds"]["3-2"][0]


def test_quick_comparison_agrees(quick):
    c = quick["comparison"]
    assert c["breakage_both"] and c["same_criterion"] and c["same_contact"]
    assert quick["lammps"]["breakage"]["criterion"] == "shear"
    # expected: about 0.1 Delta/R (2.8e-4 at Delta_b) from finite-displacement geometry; the quick run's
    # few increments add the start-up transient to the small-Delta slope
    assert abs(c["K_rel"]) < 5e-3
    assert abs(c["Delta_b_rel"]) < 1e-3
    assert abs(c["F_b_rel"]) < 1.5e-3
    assert abs(c["F_after_rel"]) < 2e-3
    assert c["post_rel_rms"] < 2e-3
    assert abs(c["drop_rel"]) < 2e-3


def test_quick_comparison_record_is_complete(quick, tmp_path):
    for k in ("mapping", "lammps_curve", "solver_curve", "wall_time_s", "speed_ratio", "choice_effects"):
        assert quick[k], k
    assert quick["wall_time_s"]["lammps"] > 0 and quick["wall_time_s"]["solver_fixed_step"] > 0
    assert quick["cell_stress"]["points"]["before_breakage"]["dem"] < 0  # compression: sigma_yy < sigma_xx
    assert not quick["lateral_cap_reached_in_lammps"] and not quick["solver"]["lateral_cap_reached"]
    assert not quick["solver"]["base_contacts_in_tension"]
    json.dumps(quick, allow_nan=False)  # plain JSON, no NaN
    from grainbreak.outputs.plots import plot_crosscheck

    merged = XS.merge({"quick": quick}, {"quick": {}})
    assert set(merged["table"][0]) == set(XS.TABLE_COLUMNS)
    plot_crosscheck(merged, tmp_path / "x.pdf", tmp_path / "x.png")
    assert (tmp_path / "x.png").stat().st_size > 10000


def test_the_solver_conventions_lammps_cannot_follow_move_F_after(quick):
    """LAMMPS: a deleted bond's new contact starts unstretched and carries no tension.  The solver
    under those conventions is the one compared; the others differ by per cents, not per mille."""
    eff = {(e["broken_history"], e["broken_tension"]): e["F_after_rel_lammps"] for e in quick["choice_effects"]}
    assert abs(eff[("breakage", "none")]) < 2e-3
    assert all(abs(v) > 2e-2 for k, v in eff.items() if k != ("breakage", "none"))


def test_mapping_uses_the_effective_radius(p):
    """LAMMPS's rolling torque k_roll R_eff^2 dw and cap R_eff mu_roll F with R_eff = R/2 must equal
    (17)'s k2m R^2 dw and mu_m R F."""
    m = XE.lammps_coefficients(p)
    Reff = p["R"] / 2
    assert m["pair rolling k_roll"][0] * Reff**2 == pytest.approx(p["k2m"] * p["R"] ** 2, rel=1e-15)
    assert m["pair rolling mu_roll"][0] * Reff == pytest.approx(p["mu_m"] * p["R"], rel=1e-15)
    assert m["bond Kb"][0] == pytest.approx(p["k1m"] * p["R"] ** 2, rel=1e-15)


def test_broken_history_breakage_keeps_the_energy_balance(p):
    """With the new springs unstretched at breakage the bonds' shear and rolling energy is released:
    E_before = E_after + D_drop + E_released still holds, and the work balance per step too."""
    d = 1.6 * X.dmax_for(p, 1.0)
    for bh in ("reference", "breakage"):
        c = solve(p, dmax=d, steps=100, rotations="free", broken_tension="none", broken_history=bh)
        b = c.breakage
        assert b["E_before"] == pytest.approx(b["E_after"] + b["D_drop"] + b["E_released"], rel=1e-12)
        assert b["E_released"] > 0 and b["D_drop"] >= 0
        assert np.max(np.abs(c.imbalance)) < 1e-12 * c.W_ext[-1]
    with pytest.raises(ValueError, match="broken_history"):
        solve(p, dmax=d, steps=10, broken_history="later")


@pytest.mark.parametrize("key, value, message", [
    ("checks", 5, r"crosscheck.checks = 5: must be a whole number in \[10, "),
    ("timestep_fraction", 0.5, r"crosscheck.timestep_fraction = 0.5: must be a number in \(0, 0.1\]"),
    ("parameter_set", "fig9", r"crosscheck.parameter_set = 'fig9': must name one of parameter_sets"),
    ("rate_check", 1, r"crosscheck.rate_check = 1: must be true or false"),
    ("loadingsteps", 1, r"crosscheck.loadingsteps: unknown key"),
])
def test_bad_settings_refused(key, value, message):
    cfg = config.load_config(REPO / "config" / "config.yaml")
    cfg["crosscheck"] = dict(cfg["crosscheck"], **{key: value})
    with pytest.raises(config.ConfigError, match=message):
        config.validate_config(cfg, "config.yaml")


def test_missing_lammps_is_reported_not_crashed(monkeypatch):
    monkeypatch.setattr(XE, "_LAMMPS", None)
    monkeypatch.setitem(sys.modules, "lammps", None)  # import lammps -> ImportError
    with pytest.raises(XE.CrosscheckUnavailable, match="pip install -r environment.lock"):
        XE.import_lammps()


def test_cli_quick(tmp_path):
    out = tmp_path / "x.json"
    r = subprocess.run([sys.executable, "-m", "grainbreak.cli", "crosscheck", "--quick", "--out", str(out)],
                       capture_output=True, text=True, cwd=REPO)
    assert r.returncode == 0, r.stderr
    assert "Delta_b (um)" in r.stdout and "wall time: LAMMPS" in r.stdout
    rec = json.loads(out.read_text())
    assert rec["settings"]["loading_steps"] == QUICK["loading_steps"]
    bad = subprocess.run([sys.executable, "-m", "grainbreak.cli", "crosscheck", "--setting", "checks=x"],
                         capture_output=True, text=True, cwd=REPO)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "crosscheck.checks" in bad.stderr


def test_cell_stress_from_lammps_matches_the_solvers_average_stress_at_small_push(cfg, p, settings):
    """Disc 3's cell sum l (x) f from LAMMPS's per-atom virial (pair + bond terms) against the solver's
    (1/V) sum f l on the same push: the same to the geometric order, small at a small push."""
    from grainbreak.model import homogenization as H

    d = 0.05 * X.dmax_for(p, 1.0)
    run = XE.run_lammps(p, dmax=d, **dict(settings, loading_steps=20000, checks=20))
    last = run["points"][-1]
    curve = solve(p, dmax=last["Delta"], steps=1, **X.SOLVER_OPTIONS)
    el = H.along_curve(curve, cfg["sec3"])[-1]
    V = H.cell_area(cfg["sec3"], p["R"])
    Sxx, Syy, Sxy = last["cell_sum_lf"]
    sig = np.array(el["sigma_avg"])
    assert Sxx / V == pytest.approx(sig[0, 0], rel=3e-3)
    assert Syy / V == pytest.approx(sig[1, 1], rel=3e-3)
    assert Sxy / V == pytest.approx(sig[1, 0], rel=3e-2, abs=1e-3 * abs(sig[1, 1]))  # S = sum l (x) f = sig^T
    assert (Syy - Sxx) / (2 * V) == pytest.approx(el["sigma_d_avg"], rel=3e-3)


def test_base_run_is_reproducible_bytes_and_its_timing_apart(cfg, p, settings):
    """The base run's record (results/dem/<set>.json) is the same bytes run after run; the wall
    times live in the timing record only."""
    from grainbreak.core.jsonio import dumps

    s = dict(settings, **QUICK)
    a, ta = XR.base_run(p, s, cfg["sec3"])
    b, tb = XR.base_run(p, s, cfg["sec3"])
    assert dumps(a) == dumps(b)
    assert "wall" not in dumps(a) and "speed_ratio" not in a
    assert ta["wall_time_s"]["lammps"] > 0 and set(ta) == {"wall_time_s", "speed_ratio"}
    assert a["settings"] == XR.base_settings(s) and set(a["settings"]) == set(XR.BASE_SETTINGS)
    cs = a["cell_stress"]["points"]
    assert set(cs) >= {"before_breakage", "after_breakage"}
    assert abs(cs["before_breakage"]["dem_vs_average"]) < 5e-3  # Fig. 5 set: geometric order


def test_fig5_draws_the_dem_curve_and_states_its_differences(cfg, p, settings, tmp_path):
    """Fig. 5 with our DEM: the caption gives LAMMPS - derived of Delta_b, F_b and F after."""
    from grainbreak.model.parameters import resolve_choices
    from grainbreak.outputs.figdata import fig5_data, fig5_dem_differences
    from grainbreak.outputs.figures import fig5_caption, plot_fig5
    from grainbreak.generated import cache

    fig = cfg["figures"]["fig5"]
    dem, _ = XR.base_run(params.resolve(cfg, fig["parameter_set"]), dict(settings, **QUICK), cfg["sec3"])
    data = fig5_data(cache.derived_module(), cache.printed_module(), params.resolve(cfg, fig["parameter_set"]),
                     resolve_choices(cfg), fig["delta_max_over_delta_b"], rotations=cfg["solver"]["rotations"])
    d = fig5_dem_differences(data, dem)
    lb, der = dem["lammps"]["breakage"], data["sets"]["derived"]["result"]
    for q in ("Delta_b", "F_b", "F_after"):
        assert d["derived"][q][1] == pytest.approx((lb[q] - der[q]) / der[q], rel=1e-12)
        assert abs(d["solver"][q][1]) < 2e-3  # LAMMPS against the solver with its conventions
    text = fig5_caption(data, dem)
    assert "LAMMPS" in text and f"{100 * d['derived']['F_after'][1]:+.2f} %" in text
    plot_fig5(data, dem, tmp_path / "f.pdf", tmp_path / "f.png")
    first = (tmp_path / "f.png").read_bytes()
    plot_fig5(data, dem, tmp_path / "f.pdf", tmp_path / "f.png")
    assert (tmp_path / "f.png").read_bytes() == first  # byte-reproducible
