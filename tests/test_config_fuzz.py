"""The configuration's validation is closed (issue #12): random edits of the real config/config.yaml,
as a user would make them, are either accepted or refused with one line -- never a traceback.

Property-based (hypothesis): replace any value with a wrong type, NaN, +-inf, a subnormal, a huge
number, text that looks like a number, an empty or nested list or mapping; delete a key; duplicate a
key under another name.  500 examples in-process, through the very function the workflow runs when it
is parsed (grainbreak.config.validate.validate_config); a sample of them through `snakemake -n` and the
CLI on a built copy (slow), with results/ unchanged.
"""

from __future__ import annotations

import copy
import math

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from grainbreak.config.validate import validate_config
from grainbreak.core.errors import ConfigError
from grainbreak.core.paths import CONFIG_FILE

RAW = yaml.safe_load(open(CONFIG_FILE))


def paths(node, prefix=()):
    """Every key path of the config (mappings and list items)."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield prefix + (k,)
            yield from paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield prefix + (i,)
            yield from paths(v, prefix + (i,))


PATHS = list(paths(RAW))
BAD_VALUES = st.one_of(
    st.sampled_from([float("nan"), float("inf"), -float("inf"), 1e-320, -1e-320, 1e308, -1e308, 1e300, 0, -1, 0.0,
                     True, False, None, "", "1e5", "5.25e5", "1.0e+5", "nan", "fig5", "__import__('os')", [], {},
                     [[]], {"a": {}}, [1, 2], {"lin": [1, 2, 3]}, {"log": [0, 1, 2]}, 10**400, 2**63]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-10**20, max_value=10**20),
    st.text(max_size=8),
    st.lists(st.floats(allow_nan=True), max_size=3),
    st.dictionaries(st.text(max_size=4), st.integers(), max_size=2),
)


def mutate(cfg, path, how, value):
    node = cfg
    for k in path[:-1]:
        node = node[k]
    last = path[-1]
    if how == "replace":
        node[last] = value
    elif how == "delete":
        del node[last]
    elif how == "duplicate" and isinstance(node, dict):
        node[f"{last}_copy"] = copy.deepcopy(node[last])
    elif how == "nest":
        node[last] = {"value": node[last]}
    elif how == "listify":
        node[last] = [node[last]]
    return cfg


MUTATIONS = st.tuples(st.sampled_from(PATHS), st.sampled_from(["replace", "replace", "replace", "delete", "duplicate",
                                                               "nest", "listify"]), BAD_VALUES)


def outcome(cfg):
    """'accepted' or the one-line message; anything else (a traceback) fails the test."""
    try:
        validate_config(cfg, "config/config.yaml")
        return "accepted"
    except ConfigError as exc:
        msg = str(exc)
        assert msg and "\n" not in msg, msg
        assert msg.startswith("config/config.yaml"), msg
        return msg


@settings(max_examples=500, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
@given(st.lists(MUTATIONS, min_size=1, max_size=3))
def test_random_config_edits_are_accepted_or_refused_in_one_line(mutations):
    cfg = copy.deepcopy(RAW)
    for path, how, value in mutations:
        try:
            mutate(cfg, path, how, value)
        except (KeyError, IndexError, TypeError):
            return  # an earlier mutation removed or retyped the path: nothing to try
    outcome(cfg)


@pytest.mark.parametrize("path, value, needle", [
    (("paper_constants", "C_N"), "1e5", "not a number"),
    (("paper_constants", "C_S"), 1e-320, "subnormal"),
    (("studies", "kL_sensitivity", "base"), ["fig5"], "studies.kL_sensitivity.base"),
    (("studies", "kL_sensitivity", "base"), {"name": "fig5"}, "studies.kL_sensitivity.base"),
    # a sweep too large to build is refused from its size, not built (it once took the machine's memory)
    (("studies", "kL_sensitivity", "vary"), {"alpha": {"lin": [1.0, 2.0, 10**12]}}, "at most"),
    (("studies", "alpha_beta_map", "vary"), {"alpha": {"lin": [1.0, 2.0, 10**6]}, "beta": {"lin": [1.0, 2.0, 10**6]}},
     "more than"),
])
def test_the_four_holes_of_the_issue_are_closed(path, value, needle):
    cfg = mutate(copy.deepcopy(RAW), path, "replace", value)
    msg = outcome(cfg)
    assert msg != "accepted" and needle in msg, msg


def test_kL_zero_is_accepted_and_the_sensitivity_may_start_at_zero():
    cfg = copy.deepcopy(RAW)
    cfg["choices"]["kL_over_k2s"] = 0.0
    cfg["studies"]["kL_sensitivity"]["vary"] = {"kL_over_k2s": [0.0, 1.0]}
    out = validate_config(cfg, "x")
    assert out["choices"]["kL_over_k2s"] == 0.0
    assert math.isclose(out["parameter_sets"]["fig5"]["k2s"], RAW["parameter_sets"]["fig5"]["k2s"])


@pytest.mark.slow
def test_a_sample_of_edits_through_snakemake_and_the_cli(clean_build, tmp_path_factory):
    """20 seeded random edits, through `snakemake -n` and `grainbreak breakage --config`: exit 0 (accepted)
    or exit 2 with one line (refused), never a traceback; results/ unchanged."""
    import random
    import subprocess
    import sys

    from repo_copy import clone_build, env_for, snakemake, tree_state

    src, _ = clean_build
    work = clone_build(src, tmp_path_factory.mktemp("fuzz"))
    before = tree_state(work / "results")
    rng = random.Random(12)
    values = [float("nan"), float("inf"), 1e-320, 1e308, "1e5", [], {}, [[1]], None, True, -1, "fig9"]
    path = work / "config" / "config.yaml"
    original = path.read_text()
    outcomes = []
    try:
        for _ in range(20):
            cfg = copy.deepcopy(RAW)
            p = rng.choice(PATHS)
            how = rng.choice(["replace", "replace", "delete", "nest"])
            mutate(cfg, p, how, rng.choice(values))
            path.write_text(yaml.safe_dump(cfg, sort_keys=False))
            r = snakemake(work, "-j1", "-n", timeout=300)
            lines = [x for x in r.stderr.splitlines() if x.startswith("grainbreak:")]
            assert "Traceback" not in r.output, r.output[-2000:]
            assert r.returncode in (0, 2), (p, how, r.output[-2000:])
            if r.returncode == 2:
                assert len(lines) == 1, r.stderr
            c = subprocess.run([sys.executable, "-m", "grainbreak.cli", "breakage", "--config", str(path), "--json"],
                               cwd=work, env=env_for(work), capture_output=True, text=True, timeout=300)
            assert "Traceback" not in c.stderr and c.returncode in (0, 2), c.stderr
            if c.returncode == 2:
                assert c.stderr.count("\n") == 1 and c.stdout == "", c.stderr
            outcomes.append((".".join(map(str, p)), how, r.returncode, c.returncode))
    finally:
        path.write_text(original)
    assert tree_state(work / "results") == before
    assert {o[2] for o in outcomes} == {0, 2}, outcomes  # both outcomes occurred
