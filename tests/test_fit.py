"""Calibration from a measured curve (grainbreak.verify.fit, `grainbreak fit`): exact recovery on the event
path's own curve, interval coverage under noise, the LAMMPS curve, identifiability, bad CSV files."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from grainbreak.core.errors import ConfigError
from grainbreak.model import parameters as P
from grainbreak.solve.events import solve_events
from grainbreak.verify.fit import Problem, fit, read_curve

ROOT = Path(__file__).resolve().parents[1]
LAMMPS_CURVE = ROOT / "data" / "curves" / "lammps_fig5.csv"
#: a set where the curve determines k2s, alpha and beta (the base contacts slide: beta < 1)
TRUTH = {"k2s": 4.1e4, "alpha": 2.4, "beta": 0.7}
DEM = {"rotations": "free", "broken_tension": "none", "broken_history": "breakage"}


def base(cfg):
    return cfg["figures"]["fig5"]["parameter_set"]


def event_curve(cfg, truth, n_pre=30, n_post=30, ext=3.0, options=None):
    p = P.resolve(cfg, base(cfg), truth)
    Db = solve_events(p, dmax=1.0, **(options or {})).breakage["Delta_b"]
    ev = solve_events(p, dmax=ext * Db, **(options or {}))
    D = np.concatenate([np.linspace(0, Db, n_pre), np.linspace(Db, ext * Db, n_post)])
    F = np.concatenate([ev.F_at(D[:n_pre], side="left"), ev.F_at(D[n_pre:], side="right")])
    return p, D, F


def test_noise_free_curve_is_recovered(cfg):
    p, D, F = event_curve(cfg, TRUTH)
    out = fit(Problem(D, F, cfg, base(cfg)), check="profile")  # starts from the base set, far from the truth
    for k, v in TRUTH.items():
        assert abs(out["values"][k]["value"] / v - 1) <= 1e-6, (k, out["values"][k])
    assert abs(out["derived"]["C_S"] / p["C_S"] - 1) <= 1e-6
    assert out["residual"]["rms"] <= 1e-9 * F.max()
    assert out["wall_time_s"] < 5.0  # about 0.25 s on the development machine (2 shared cores)


def test_intervals_cover_the_truth_under_one_percent_noise(cfg):
    """50 seeded repeats, noise 1 % of the largest force: the 95 % intervals of k2s and alpha (beta fixed)
    cover the truth in most (measured: 48 and 46 of 50)."""
    free = ["k2s", "alpha"]
    fixed = {"beta": TRUTH["beta"]}
    _, D, F0 = event_curve(cfg, TRUTH)
    cover = {k: 0 for k in free}
    for seed in range(50):
        F = F0 + 0.01 * F0.max() * np.random.default_rng(seed).standard_normal(len(F0))
        out = fit(Problem(D, F, cfg, base(cfg), fixed, free), check="none")
        for k in free:
            lo, hi = out["values"][k]["ci95"]
            cover[k] += bool(lo <= TRUTH[k] <= hi)
    assert all(c >= 40 for c in cover.values()), cover


def test_profile_check_confirms_the_intervals(cfg):
    _, D, F0 = event_curve(cfg, TRUTH)
    F = F0 + 0.01 * F0.max() * np.random.default_rng(7).standard_normal(len(F0))
    out = fit(Problem(D, F, cfg, base(cfg), {"beta": TRUTH["beta"]}, ["k2s", "alpha"]))
    for k, v in out["profile_check"].items():
        assert all(0.5 <= r <= 2.0 for r in v["dRSS_over_t2s2"]), (k, v)


def _lammps_differences(cfg, D, F):
    """The cross-check's differences of this LAMMPS curve from our event path at the parameters it was run
    with: Delta_b, F_b, F after (relative)."""
    p = P.resolve(cfg, base(cfg))
    ev = solve_events(p, dmax=float(D[-1]), **DEM)
    j = int(np.argmax(F[:-1] - F[1:]))
    b = ev.breakage
    return p, max(abs(D[j] / b["Delta_b"] - 1), abs(F[j] / b["F_b"] - 1), abs(F[j + 1] / b["F_after"] - 1))


def _check_lammps_fit(cfg, D, F):
    p, diff = _lammps_differences(cfg, D, F)
    out = fit(Problem(D, F, cfg, base(cfg), {}, ["k2s", "alpha"], options=DEM))
    rel = out["identifiability"]["relative"]
    bound = diff / min(rel)  # a curve difference diff moves the parameters by at most ~ diff x condition number
    alpha = p["k1s"] / p["k2s"]
    errs = {"k2s": out["values"]["k2s"]["value"] / p["k2s"] - 1, "alpha": out["values"]["alpha"]["value"] / alpha - 1,
            "C_S": out["derived"]["C_S"] / p["C_S"] - 1}
    assert all(abs(e) <= bound for e in errs.values()), (errs, bound)
    assert abs(errs["k2s"]) <= 1e-3 and abs(errs["C_S"]) <= 1e-3, errs
    return errs, diff


def test_lammps_curve_recovers_its_parameters(cfg):
    """data/curves/lammps_fig5.csv: the LAMMPS model's curve at the Fig. 5 set (tools/lammps_curve.py)."""
    D, F = read_curve(LAMMPS_CURVE)
    errs, diff = _check_lammps_fit(cfg, D, F)
    assert diff < 1e-3  # the cross-check's known difference at this set


def test_live_lammps_curve(cfg):
    pytest.importorskip("lammps")
    from grainbreak.cli.commands import QUICK
    from grainbreak.verify.lammps.runs import crosscheck

    rec = crosscheck(P.resolve(cfg, base(cfg)), dict(cfg["crosscheck"], **QUICK), cfg["sec3"])
    D = np.array([x[0] for x in rec["lammps_curve"]])
    F = np.array([x[1] for x in rec["lammps_curve"]])
    _check_lammps_fit(cfg, D, F)


def test_identifiability_names_what_the_curve_cannot_determine(cfg):
    # beta > 1: nothing slides, the curve is two straight lines (one through the origin after breakage):
    # k2s, alpha and beta cannot all be determined
    _, D, F = event_curve(cfg, {"k2s": 4.1e4, "alpha": 2.4, "beta": 2.0})
    out = fit(Problem(D, F, cfg, base(cfg), {"k2s": 4.1e4, "alpha": 2.4, "beta": 2.0}), check="none")
    ident = out["identifiability"]
    assert min(ident["relative"]) < 1e-6
    assert any("not separately identifiable" in s for s in ident["sentences"])
    assert all(v["ci95"] == [None, None] for v in out["values"].values())
    # beta < 1: the lateral springs open, so the curve does not depend on kL at all
    truth = {**TRUTH, "kL_over_k2s": 1.0}
    _, D, F = event_curve(cfg, truth)
    out = fit(Problem(D, F, cfg, base(cfg), truth, ["k2s", "kL_over_k2s"]), check="none")
    assert any(s.startswith("kL_over_k2s is not identifiable") for s in out["identifiability"]["sentences"])
    assert out["values"]["kL_over_k2s"]["identifiable"] is False and out["values"]["k2s"]["identifiable"] is True


def _write(tmp_path, text, name="c.csv"):
    f = tmp_path / name
    f.write_text(text)
    return str(f)


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "grainbreak.cli", "fit", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=120)


def _good_rows(cfg, n=20):
    _, D, F = event_curve(cfg, TRUTH, n_pre=n, n_post=n)
    return "\n".join(f"{float(d)!r},{float(f)!r}" for d, f in zip(D, F))


@pytest.mark.parametrize("case,match", [
    ("missing", "missing column F"), ("nonmonotone", "Delta decreases"), ("nan", "not a finite number"),
    ("few", "more points than free parameters"), ("nobreak", "no breakage in the data"), ("text", "not a number"),
    ("negative", "< 0"), ("empty", "empty file")])
def test_bad_csv_one_line_exit_2(cfg, tmp_path, case, match):
    rows = _good_rows(cfg)
    text = {"missing": "Delta,G\n1e-6,1\n2e-6,2\n",
            "nonmonotone": "Delta,F\n" + rows.replace("\n", "\n", 1) + "\n1e-9,0.1\n",
            "nan": "Delta,F\n" + rows + "\n1.0,nan\n",
            "few": "Delta,F\n0,0\n1e-6,2\n2e-6,0.5\n",
            "nobreak": "Delta,F\n" + "\n".join(f"{k * 1e-7!r},{k * 0.1!r}" for k in range(20)) + "\n",
            "text": "Delta,F\n0,0\n1e-6,abc\n",
            "negative": "Delta,F\n-1e-6,0\n1e-6,1\n",
            "empty": ""}[case]
    r = _cli(_write(tmp_path, text))
    assert r.returncode == 2, r.stderr
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and match in lines[0] and "Traceback" not in r.stderr, r.stderr


def test_cli_fit_writes_json_and_figure(cfg, tmp_path):
    f = _write(tmp_path, "# a comment line\nDelta,F\n" + _good_rows(cfg))
    r = _cli(f, "--out", str(tmp_path / "fit.json"), "--figure", str(tmp_path / "fit.png"))
    assert r.returncode == 0, r.stderr
    assert "k2s" in r.stdout and "identifiability" in r.stdout
    assert (tmp_path / "fit.json").stat().st_size > 0 and (tmp_path / "fit.pdf").exists()
    r = _cli(f, "--free", "k2s,nonsense")
    assert r.returncode == 2 and "not a parameter" in r.stderr


def test_fits_config_validated(cfg):
    from grainbreak.config.validate import validate_config
    from grainbreak.core.yamlio import read_yaml

    raw = read_yaml(str(ROOT / "config" / "config.yaml"), ConfigError)
    raw["fits"] = {"x": {"curve": "data/curves/lammps_fig5.csv", "parameter_set": base(cfg), "free": ["k2s", "zeta"]}}
    with pytest.raises(ConfigError, match="fits.x.free"):
        validate_config(raw)
    raw["fits"] = {"x": {"curve": "data/curves/lammps_fig5.csv", "parameter_set": "nope"}}
    with pytest.raises(ConfigError, match="fits.x.parameter_set"):
        validate_config(raw)


def test_t_quantile_is_scipy_stats_t_ppf_bit_for_bit():
    """grainbreak.verify.fit_stats takes Student's t quantile from scipy.special (its job need not load
    scipy.stats): the same float as scipy.stats.t.ppf for every degree of freedom a fit can have."""
    import numpy as np
    from scipy import stats

    from grainbreak.verify.fit_stats import stdtrit

    dof = np.arange(1, 100000)
    assert np.array_equal(stdtrit(dof, 0.975), stats.t.ppf(0.975, dof))
    assert np.isnan(stdtrit(0, 0.975)) and np.isnan(stats.t.ppf(0.975, 0))
