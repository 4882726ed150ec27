"""`grainbreak curve` and `breakage --solver incremental`."""

import csv
import io
import json

import pytest

from grainbreak.core.paths import REPO
from grainbreak.generated import cache as artefacts
from grainbreak.solve import closedform
from grainbreak.model import parameters as params
from grainbreak.config import validate as config
from grainbreak.cli import main


def run(argv, capsys):
    try:
        rc = main(argv)
    except SystemExit as exc:  # argparse usage errors
        rc = exc.code
    out = capsys.readouterr()
    return rc, out.out, out.err


def test_incremental_locked_agrees_with_closed_form(capsys):
    rc, out, _ = run(["breakage", "--solver", "incremental", "--rotations", "locked", "--json"], capsys)
    assert rc == 0
    inc = json.loads(out)
    rc, out, _ = run(["breakage", "--json"], capsys)
    cf = json.loads(out)
    for k in ("K1e", "K2e", "k_pre", "Delta_b", "F_b"):
        assert inc[k] == pytest.approx(cf[k], rel=1e-9), k
    assert inc["criterion"] == cf["criterion"]
    assert inc["max_residual"] < 1e-9
    assert {"K1e", "K2e", "criterion", "Delta_b", "F_b", "F_after", "theta_b"} <= set(inc)


def test_curve_closed_is_the_event_points(capsys):
    rc, out, _ = run(["curve", "--json"], capsys)
    assert rc == 0
    pts = json.loads(out)["points"]
    cfg = config.load_config(REPO + "/config/config.yaml")
    res = closedform.breakage(artefacts.derived_module(), params.resolve(cfg, "fig5"), params.resolve_choices(cfg))
    assert [(p["Delta"], p["F"]) for p in pts] == [(0.0, 0.0), (res.Delta_b, res.F_b), (res.Delta_b, res.F_after)]


def test_curve_incremental_csv(capsys):
    rc, out, _ = run(["curve", "--solver", "incremental", "--steps", "20", "--csv"], capsys)
    assert rc == 0
    rows = list(csv.DictReader(io.StringIO(out)))
    assert len(rows) >= 21
    assert float(rows[0]["Delta"]) == 0.0 and not rows[0]["Delta"].startswith("-")
    assert any(r["broken"] for r in rows) and not rows[0]["broken"]
    assert {"ux2", "uy2", "w3", "sliding", "open"} <= set(rows[0])


@pytest.mark.parametrize("argv, needle", [
    (["curve", "--solver", "incremental", "--steps", "0"], "--steps"),
    (["curve", "--solver", "incremental", "--dmax", "-1"], "--dmax"),
    (["breakage", "--solver", "incremental", "--equations", "printed"], "--equations printed"),
    (["curve", "--rotations", "sideways"], "--rotations"),
])
def test_bad_solver_input(argv, needle, capsys):
    rc, out, err = run(argv, capsys)
    assert rc == 2 and not out
    assert len(err.strip().splitlines()) == 1 and needle in err
