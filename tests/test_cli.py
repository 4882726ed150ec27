"""The `grainbreak breakage` command line: output contract, parameter rules, scaling, bad input.

The CLI runs in-process through grainbreak.cli.main(argv); one test runs the installed console
script.  Expected numbers are never read off the CLI output: they come from
grainbreak.closedform.breakage with the generated modules of grainbreak.artefacts, fed with
parameters built here from config/config.yaml and the Sec. 4 rules.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from grainbreak.core.paths import REPO
from grainbreak.generated import cache as artefacts
from grainbreak.solve import closedform
from grainbreak.cli import main

REPO = Path(__file__).resolve().parent.parent
CONFIG = REPO / "config" / "config.yaml"
RESULT_KEYS = ("K1e", "K2e", "criterion", "Delta_b", "F_b", "F_after", "theta_b")
FLOAT_KEYS = ("K1e", "K2e", "Delta_b", "F_b", "F_after", "theta_b", "k_pre")
STIFFNESSES = ("k1n", "k1s", "k1m", "k2n", "k2s", "k2m", "kL")
EQUATIONS = ("derived", "printed")


@pytest.fixture(autouse=True)
def _repo_cwd(monkeypatch):
    """Run from the repo root with the default configuration, whatever the caller's cwd/env."""
    monkeypatch.chdir(REPO)
    monkeypatch.delenv("GRAINBREAK_CONFIG", raising=False)


def run(argv):
    """Exit code of grainbreak.cli.main(argv); an argparse SystemExit counts as its code."""
    try:
        rc = main(argv)
    except SystemExit as exc:  # argparse reports its own errors with SystemExit
        rc = exc.code
    return rc


def breakage_json(capsys, *extra):
    capsys.readouterr()  # drop anything earlier
    rc = run(["breakage", "--json", *extra])
    out, err = capsys.readouterr()
    assert rc == 0, f"exit {rc}; stderr: {err}"
    assert err == ""
    return json.loads(out)


def sets(**values):
    argv = []
    for k, v in values.items():
        argv += ["--set", f"{k}={v!r}"]
    return argv


def fig5_parameters_by_hand():
    """The 14 model parameters of parameter set fig5, from the config file and the Sec. 4 rules
    (k2n = beta k2s, k1n = alpha k2n, k1s = k1m = alpha k2s, k2m = k2s, kL = kL_over_k2s k2s),
    written out here independently of grainbreak.params."""
    cfg = yaml.safe_load(CONFIG.read_text())
    s = cfg["parameter_sets"]["fig5"]
    alpha, beta, k2s = float(s["alpha"]), float(s["beta"]), float(s["k2s"])
    assert set(s) == {"alpha", "beta", "k2s"}, "test assumes fig5 is given by alpha, beta, k2s"
    consts, ch = cfg["paper_constants"], cfg["choices"]
    p = {k: float(consts[k]) for k in ("R", "C_N", "C_S", "M_C", "mu_s")}
    p.update(mu_m=float(ch["mu_m"]), muL_sigmaL=float(ch["muL_sigmaL"]))
    p.update(k2s=k2s, k2n=beta * k2s, k2m=k2s, kL=float(ch["kL_over_k2s"]) * k2s)
    p.update(k1n=alpha * beta * k2s, k1s=alpha * k2s, k1m=alpha * k2s)
    choices = {k: ch[k] for k in ("theta_b_energy", "broken_contact_tension")}
    return p, choices


def module_for(equations):
    return artefacts.derived_module() if equations == "derived" else artefacts.printed_module()


# --- output contract --------------------------------------------------------------------------


@pytest.mark.parametrize("equations", EQUATIONS)
def test_json_keys_finite_si(capsys, equations):
    d = breakage_json(capsys, "--equations", equations)
    missing = [k for k in RESULT_KEYS if k not in d]
    assert not missing, f"missing keys {missing}"
    assert d["equations"] == equations
    assert d["criterion"] in {"tension", "shear", "moment"}
    for k in FLOAT_KEYS:
        assert type(d[k]) is float, f"{k} = {d[k]!r} is not a float"
        assert math.isfinite(d[k]), f"{k} = {d[k]!r} is not finite"
    assert d["status"] == "ok" and d["theta_status"] == "ok"
    # SI units: declared, and consistent with the magnitudes (a displacement far below the disc
    # radius in metres; F_b = k_pre Delta_b with k_pre in N/m).
    assert d["units"] == {"Delta_b": "m", "F_b": "N", "F_after": "N", "theta_b": "rad", "k_pre": "N/m"}
    assert 0 < d["Delta_b"] < d["parameters"]["R"]
    assert d["F_b"] > 0 and d["F_after"] >= 0 and d["theta_b"] >= 0
    assert d["F_b"] == pytest.approx(d["k_pre"] * d["Delta_b"], rel=1e-12)
    # the governing criterion is the first one met along the loading path
    reach = {k: c["Delta_b"] for k, c in d["criteria"].items() if c["reachable"]}
    assert d["criterion"] == min(reach, key=reach.get)
    assert d["Delta_b"] == pytest.approx(reach[d["criterion"]], rel=1e-15)


def test_text_output_runs(capsys):
    assert run(["breakage"]) == 0
    out, err = capsys.readouterr()
    assert err == ""
    assert "governing criterion" in out and "Delta_b" in out


@pytest.mark.parametrize("equations", EQUATIONS)
def test_values_equal_closedform_breakage(capsys, equations):
    p, choices = fig5_parameters_by_hand()
    d = breakage_json(capsys, "--equations", equations)
    assert d["parameters"] == pytest.approx(p, rel=1e-15)
    assert d["choices"] == choices
    ref = closedform.breakage(module_for(equations), p, choices, equations)
    assert ref.criterion == d["criterion"]
    for k in FLOAT_KEYS:
        assert d[k] == pytest.approx(getattr(ref, k), rel=1e-12), k


def test_derived_and_printed_are_different_code_paths(capsys):
    """Guards the test above against both equation sets silently running the same module."""
    d = breakage_json(capsys, "--equations", "derived")
    pr = breakage_json(capsys, "--equations", "printed")
    assert d["Delta_b"] != pr["Delta_b"]


# --- parameter rules --------------------------------------------------------------------------


def test_set_order_independent(capsys):
    a = breakage_json(capsys, "--set", "alpha=3", "--set", "k2s=1e5")
    b = breakage_json(capsys, "--set", "k2s=1e5", "--set", "alpha=3")
    assert a == b
    assert a["parameters"]["k2s"] == 1e5


def test_set_order_independent_with_explicit_symbol(capsys):
    a = breakage_json(capsys, "--set", "k1n=7e5", "--set", "alpha=2", "--set", "beta=1.5")
    b = breakage_json(capsys, "--set", "beta=1.5", "--set", "alpha=2", "--set", "k1n=7e5")
    assert a == b
    assert a["parameters"]["k1n"] == 7e5  # an explicit symbol wins over the alpha rule


@pytest.mark.parametrize("k2s", [None, 2.0e5])
def test_alpha_rule(capsys, k2s):
    A = 2.5
    extra = sets(alpha=A) + (sets(k2s=k2s) if k2s else [])
    p = breakage_json(capsys, *extra)["parameters"]
    if k2s:
        assert p["k2s"] == k2s
    assert p["k1s"] == pytest.approx(A * p["k2s"], rel=1e-15)
    assert p["k1n"] == pytest.approx(A * p["k2n"], rel=1e-15)
    assert p["k1m"] == pytest.approx(A * p["k2s"], rel=1e-15)
    assert p["k2m"] == pytest.approx(p["k2s"], rel=1e-15)


@pytest.mark.parametrize("k2s", [None, 2.0e5])
def test_beta_rule(capsys, k2s):
    B = 1.7
    extra = sets(beta=B) + (sets(k2s=k2s) if k2s else [])
    p = breakage_json(capsys, *extra)["parameters"]
    assert p["k2n"] == pytest.approx(B * p["k2s"], rel=1e-15)
    # k1n follows the new k2n through the set's alpha
    alpha = yaml.safe_load(CONFIG.read_text())["parameter_sets"]["fig5"]["alpha"]
    assert p["k1n"] == pytest.approx(alpha * B * p["k2s"], rel=1e-15)


def test_alpha_and_beta_together(capsys):
    A, B = 2.5, 1.7
    p = breakage_json(capsys, *sets(alpha=A, beta=B))["parameters"]
    assert p["k2n"] == pytest.approx(B * p["k2s"], rel=1e-15)
    assert p["k1n"] == pytest.approx(A * B * p["k2s"], rel=1e-15)
    assert p["k1s"] == pytest.approx(A * p["k2s"], rel=1e-15)
    assert p["k1m"] == pytest.approx(A * p["k2s"], rel=1e-15)


# --- scaling law ------------------------------------------------------------------------------


@pytest.mark.parametrize("equations", EQUATIONS)
def test_stiffness_scaling(capsys, equations):
    c = 10.0
    base = breakage_json(capsys, "--equations", equations)
    scaled_k = {k: base["parameters"][k] * c for k in STIFFNESSES}
    s = breakage_json(capsys, "--equations", equations, *sets(**scaled_k))
    for k in STIFFNESSES:  # the scaling really reached the model
        assert s["parameters"][k] == pytest.approx(c * base["parameters"][k], rel=1e-15)
    assert s["criterion"] == base["criterion"]
    assert s["Delta_b"] == pytest.approx(base["Delta_b"] / c, rel=1e-12)
    assert s["F_b"] == pytest.approx(base["F_b"], rel=1e-12)
    assert s["F_after"] == pytest.approx(base["F_after"], rel=1e-12)


# --- unreachable criterion --------------------------------------------------------------------


@pytest.mark.parametrize("equations", EQUATIONS)
def test_beta_06_tension_unreachable(capsys, equations):
    d = breakage_json(capsys, "--equations", equations, "--set", "beta=0.6")
    t = d["criteria"]["tension"]
    assert t["reachable"] is False
    assert t["Delta_b"] is None
    assert isinstance(t["reason"], str) and t["reason"].strip()
    assert d["criterion"] != "tension"
    assert d["criterion"] in {"shear", "moment"}
    # control: with the set's beta the tension criterion is reachable, so the flag can change
    assert breakage_json(capsys, "--equations", equations)["criteria"]["tension"]["reachable"] is True


# --- bad input --------------------------------------------------------------------------------


def _write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def case(name, argv, needles, bug=None):
    """A bad-input case: argv builder (gets tmp_path), substrings the one stderr line must contain.
    `bug`: a known defect; the case is then a strict xfail (it fails the suite once fixed)."""
    marks = [pytest.mark.xfail(strict=True, reason=bug)] if bug else []
    return pytest.param(argv, needles, id=name, marks=marks)


BAD = [
    case("unknown-name", lambda t: ["--set", "foo=1"], ["foo", "known:", "k1n"]),
    case("unknown-name-params", lambda t: ["--params", _write(t, "u.yaml", "foo: 1\n")], ["foo", "known:", "k1n"]),
    case("non-number", lambda t: ["--set", "k1n=abc"], ["k1n", "must be"]),
    case("empty-value", lambda t: ["--set", "k1n="], ["k1n", "must be"]),
    case("nan", lambda t: ["--set", "k1n=nan"], ["k1n", "must be"]),
    case("inf", lambda t: ["--set", "k2s=inf"], ["k2s", "must be"]),
    case("minus-inf", lambda t: ["--set", "kL=-inf"], ["kL", "must be"]),
    case("overflow", lambda t: ["--set", "k1s=1e400"], ["k1s", "must be"]),
    case("zero-stiffness", lambda t: ["--set", "k1n=0"], ["k1n", "must be", "> 0"]),
    case("negative-kL", lambda t: ["--set", "kL=-1"], ["kL", "must be", ">= 0"]),
    case("subnormal", lambda t: ["--set", "C_S=1e-320"], ["C_S", "subnormal", "must be"]),
    case("negative-stiffness", lambda t: ["--set", "k2s=-5"], ["k2s", "must be", "> 0"]),
    case("negative-k2m", lambda t: ["--set", "k2m=-1e5"], ["k2m", "must be", "> 0"]),
    case("zero-R", lambda t: ["--set", "R=0"], ["R =", "must be", "> 0"]),
    case("negative-R", lambda t: ["--set", "R=-1e-3"], ["R =", "must be", "> 0"]),
    case("negative-mu_s", lambda t: ["--set", "mu_s=-0.1"], ["mu_s", "must be", ">= 0"]),
    case("zero-alpha", lambda t: ["--set", "alpha=0"], ["alpha", "must be"]),
    case("negative-beta", lambda t: ["--set", "beta=-1"], ["beta", "must be"]),
    case("negative-kL_over_k2s", lambda t: ["--set", "kL_over_k2s=-1"], ["kL_over_k2s", "must be", ">= 0"]),
    case("params-string-number", lambda t: ["--params", _write(t, "q.yaml", "k1n: '5e5'\n")],
         ["--params", "k1n", "not a number", "YAML reads it as text"]),
    case("missing-equals", lambda t: ["--set", "k1n"], ["--set", "k1n", "NAME=VALUE"]),
    case("choice-missing-equals", lambda t: ["--choice", "theta_b_energy"], ["--choice", "NAME=VALUE"]),
    case("params-missing", lambda t: ["--params", str(t / "nope.yaml")], ["--params", "nope.yaml", "not found"]),
    case("params-not-mapping", lambda t: ["--params", _write(t, "l.yaml", "- 1\n- 2\n")], ["--params", "mapping"]),
    case("params-scalar", lambda t: ["--params", _write(t, "s.yaml", "3.0\n")], ["--params", "mapping"]),
    case("params-not-yaml", lambda t: ["--params", _write(t, "y.yaml", "k1n: [1\n")], ["--params", "YAML"]),
    case("params-bad-value", lambda t: ["--params", _write(t, "b.yaml", "k1n: abc\n")],
         ["--params", "k1n", "must be"]),
    case("params-negative", lambda t: ["--params", _write(t, "n.yaml", "R: -1.0\n")], ["--params", "R =", "must be"]),
    case("params-bool", lambda t: ["--params", _write(t, "t.yaml", "k1n: true\n")], ["k1n", "must be"]),
    case("equations-bogus", lambda t: ["--equations", "bogus"], ["--equations", "derived", "printed"]),
    case("choice-bogus", lambda t: ["--choice", "theta_b_energy=bogus"],
         ["theta_b_energy", "paper_38", "all_contacts"]),
    case("choice-bogus-tension", lambda t: ["--choice", "broken_contact_tension=x"],
         ["broken_contact_tension", "spring", "none"]),
    case("choice-unknown-name", lambda t: ["--choice", "foo=bar"], ["foo", "theta_b_energy"]),
    case("parameter-set-unknown", lambda t: ["--parameter-set", "nope"], ["nope", "fig5"]),
    case("config-missing", lambda t: ["--config", str(t / "missing.yaml")], ["missing.yaml", "not found"]),
]


@pytest.mark.parametrize("argv, needles", BAD)
def test_bad_input(capsys, tmp_path, request, argv, needles):
    name = request.node.callspec.id
    capsys.readouterr()
    rc = run(["breakage", "--json", *argv(tmp_path)])
    out, err = capsys.readouterr()
    assert rc == 2, f"{name}: exit {rc}, stderr {err!r}"
    assert out == "", f"{name}: stdout not empty"
    lines = err.splitlines()
    assert len(lines) == 1 and err.endswith("\n"), f"{name}: stderr is not one line: {err!r}"
    for needle in needles:
        assert needle in lines[0], f"{name}: {needle!r} not in {lines[0]!r}"


def test_bad_input_table_size():
    assert len(BAD) >= 12


# --- the installed console script ------------------------------------------------------------


def test_console_script(capsys, tmp_path):
    """The `grainbreak` entry point of this venv, run as a process from an unrelated directory:
    default config found, same JSON as in-process; bad input gives exit code 2 and one line."""
    exe = Path(sys.executable).parent / ("grainbreak.exe" if os.name == "nt" else "grainbreak")
    assert exe.exists(), f"console script {exe} not installed"
    env = {k: v for k, v in os.environ.items() if k != "GRAINBREAK_CONFIG"}
    r = subprocess.run([str(exe), "breakage", "--json"], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    assert json.loads(r.stdout) == breakage_json(capsys)
    bad = subprocess.run([str(exe), "breakage", "--set", "k1n=-1"], cwd=tmp_path, env=env,
                         capture_output=True, text=True, timeout=600)
    assert bad.returncode == 2
    assert bad.stdout == ""
    assert len(bad.stderr.splitlines()) == 1 and "k1n" in bad.stderr and "must be" in bad.stderr
