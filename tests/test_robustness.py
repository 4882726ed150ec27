"""The robustness study (grainbreak.audit.robustness, robustness_summary): the sample, one point against
the claims' own evaluation, the classification of the validity notes, the verdict logic, the config."""

import copy

import numpy as np
import pytest

from grainbreak.audit import robustness as R
from grainbreak.audit.claims import evaluate_claims, load_claims
from grainbreak.audit.robustness_summary import summarize
from grainbreak.config.validate import validate_config
from grainbreak.core.errors import ConfigError
from grainbreak.core.paths import CONFIG_FILE, PAPER_DIR
from grainbreak.core.yamlio import read_yaml
from grainbreak.generated import cache
from grainbreak.model.parameters import figure_sets, resolve, resolve_choices
from grainbreak.solve.closedform import breakage


@pytest.fixture(scope="module")
def mods():
    return cache.derived_module(), cache.printed_module()


def small(cfg, n=16, **box):
    c = copy.deepcopy(cfg)
    c["robustness"].update(n=n, chunks=2)
    if box:
        c["robustness"]["box"] = box
    return c


def test_sample_is_seeded_space_filling_and_chunked(cfg):
    rob = small(cfg, 256)["robustness"]
    a, b = R.sample(rob), R.sample(rob)
    assert a == b and len(a) == 256
    for k, spec in R.dimensions(rob["box"]):
        vals = [p[k] for p in a]
        if isinstance(spec, list):
            assert set(map(str, vals)) == set(map(str, spec))  # every level is visited
        else:
            (kind, (lo, hi)), = spec.items()
            x = np.log10(vals) if kind == "log" else np.array(vals)
            lo, hi = (np.log10(lo), np.log10(hi)) if kind == "log" else (lo, hi)
            assert lo <= x.min() and x.max() <= hi
            assert np.histogram(x, bins=4, range=(lo, hi))[0].min() >= 256 / 4 * 0.8  # space-filling
    assert sum((R.chunk(a, i, 3) for i in range(3)), []) == a
    other = R.sample({**rob, "seed": 1})
    assert other != a


def test_point_at_our_choices_is_the_claims_own_verdict(cfg, mods):
    row = R.evaluate_point(cfg, R.ours(cfg), load_claims(PAPER_DIR), *mods)
    assert row["status"] == "ok"
    for ent in evaluate_claims(load_claims(PAPER_DIR), *mods, cfg):
        for route, v in ent["verdict"].items():
            assert row[f"claim|{ent['id']}|{route}"] == v
    assert R.config_at(cfg, R.ours(cfg))["sec3"] == cfg["sec3"]
    assert R.config_at(cfg, R.ours(cfg))["choices"] == cfg["choices"]


def test_the_claims_follow_the_points_reading_of_44(cfg, mods):
    """The claims' main verdict reads sec3.eps1_sign (the route through Sec. 3 takes it), and also gives
    the other reading of (44) as verdict_other_reading_of_44: at a point with the other sign, the main
    verdict is the literal point's other reading, and the robustness row takes the main verdict."""
    claims = load_claims(PAPER_DIR)
    a = evaluate_claims(claims, *mods, cfg)
    c = copy.deepcopy(cfg)
    c["sec3"]["eps1_sign"] = "expansion_positive"
    b = {x["id"]: x for x in evaluate_claims(claims, *mods, c)}
    others = [x for x in a if x.get("verdict_other_reading_of_44")]
    assert others
    row = R.evaluate_point(cfg, {**R.ours(cfg), "eps1_sign": "expansion_positive"}, claims, *mods)
    for x in others:
        assert b[x["id"]]["verdict"]["derived"] == x["verdict_other_reading_of_44"]["derived"], x["id"]
        assert row[f"claim|{x['id']}|derived"] == b[x["id"]]["verdict"]["derived"], x["id"]


def test_every_validity_note_has_a_known_kind(cfg, mods):
    pts = [R.ours(cfg)] + R.sample(small(cfg, 32)["robustness"])
    seen = 0
    for pt in pts:
        c = R.config_at(cfg, pt)
        for name in figure_sets(c):
            for note in breakage(mods[0], resolve(c, name), resolve_choices(c)).validity:
                assert R.classify(note) != note, note
                seen += 1
    assert seen > 0


def test_verdict_logic_and_first_order_index(cfg):
    box = {"mu_m": [0.02, 0.55], "kL_over_k2s": {"log": [1e-3, 1e3]}}
    rob = {**cfg["robustness"], "box": box, "bins": 4}
    pts = R.sample({**rob, "n": 64})
    # a synthetic verdict decided by mu_m alone, another present everywhere
    rows = [{**p, "status": "ok", "claim|X|derived": "holds" if p["mu_m"] == 0.55 else "fails", "finding|s|f": True}
            for p in pts]
    ours = {"mu_m": 0.02, "kL_over_k2s": 1.0, "status": "ok", "claim|X|derived": "fails", "finding|s|f": True}
    oat = [("mu_m", {**ours, "mu_m": 0.55, "claim|X|derived": "holds"})]
    s = summarize(rows, ours, oat, rob)["items"]
    x = s["claim|X|derived"]
    assert x["box_verdict"] == "depends"
    top = x["deciding"][0]
    assert top["unknown"] == "mu_m" and top["first_order"] == pytest.approx(1.0) and top["changes_alone"]
    assert x["deciding"][1]["first_order"] < 0.1
    assert "fails at our choices but holds in" in x["sentence"] and "mu_m = 0.55" in x["sentence"]
    assert s["finding|s|f"]["box_verdict"] == "holds" and "present in the whole box" in s["finding|s|f"]["sentence"]


@pytest.mark.parametrize("box,match", [
    ({}, "at least one unknown"), ({"kL_over_k2s": {"log": [10.0, 1.0]}}, "reversed"),
    ({"mu_m": []}, "non-empty list"), ({"tangential_from": ["4-3", "2-1"]}, "tangential_from"),
    ({"zeta": [1, 2]}, "unknown key"), ({"contacts_per_particle": [0, 4]}, "whole numbers")])
def test_bad_box_refused(box, match):
    raw = read_yaml(CONFIG_FILE, ConfigError)
    raw["robustness"]["box"] = box
    with pytest.raises(ConfigError, match=match):
        validate_config(raw)


def test_chunks_not_more_than_points():
    raw = read_yaml(CONFIG_FILE, ConfigError)
    raw["robustness"].update(n=4, chunks=8)
    with pytest.raises(ConfigError, match="robustness.chunks"):
        validate_config(raw)
