"""Bad input, tried systematically (issue #8): one table over the config file, its studies section,
the transcription files in paper/ and the CLI commands.

Every case runs in a copy of a finished build (conftest `clean_build`), with a job made pending
(so that a run that got past the checks would change results/), and must give

* the pipeline (`snakemake -j1`, for every file case): exit code 2 before any job, one line on
  stderr naming the file, the key or equation id, and what is allowed;
* the CLI (every case that reaches what a command reads: `grainbreak breakage` and `grainbreak
  curve` for the config, `breakage --equations printed` for the files of the printed closed forms,
  and the command-line arguments themselves): exit code 2, nothing on stdout, one line on stderr
  with the same information;
* in every case results/ unchanged (the sha256 and mtime of every file, before and after), and for
  the hostile strings: nothing ran (the marker file they would create does not exist).

The CLI's own 33-case table for `breakage` arguments is tests/test_cli.py::test_bad_input.
"""

from __future__ import annotations

import copy
import os
import time
from pathlib import Path

import pytest
import yaml
from repo_copy import clone_build, snakemake, tree_state

from grainbreak.generated import cache as generated_cache
from grainbreak.paper import transcription
from grainbreak.cli import main

pytestmark = pytest.mark.slow

CONFIG = "config/config.yaml"
MARKER = "PWNED"  # a hostile string would create this file in the copy


def hostile(work):
    return f"__import__('os').system('touch {work / MARKER}')"


# --- the table ----------------------------------------------------------------------------------
# kind: "config" (a change of the parsed config/config.yaml, or "text" for the raw file),
# "paper" (an edit of a file of paper/), "cli" (command-line arguments only).
# needles: what the one stderr line must contain (file, key or equation id, what is allowed).
# cli: for paper cases, whether a CLI command reads the file (breakage --equations printed).

CASES = []


def case(name, kind, change, needles, cli=True):
    CASES.append(pytest.param(kind, change, needles, cli, id=name))


def cfg_set(path, value):
    def change(cfg, work):
        node = cfg
        *head, last = path.split(".")
        for k in head:
            node = node[k]
        node[last] = value(work) if callable(value) else value
    return change


def cfg_del(path):
    def change(cfg, work):
        node = cfg
        *head, last = path.split(".")
        for k in head:
            node = node[k]
        del node[last]
    return change


def study(entry):
    def change(cfg, work):
        cfg["studies"]["my_study"] = entry
    return change


F = CONFIG
# config: unknown keys, wrong types, NaN/inf, zero/negative stiffnesses and radius, friction < 0
case("config-unknown-top-key", "config", cfg_set("colour", "red"), [F, "unknown key 'colour'", "allowed:"])
case("config-unknown-constant", "config", cfg_set("paper_constants.Rr", 1.0), [F, "paper_constants.Rr", "allowed:"])
case("config-unknown-choice", "config", cfg_set("choices.mu_x", 1.0), [F, "choices.mu_x", "allowed:"])
case("config-R-string", "config", cfg_set("paper_constants.R", "big"), [F, "R = 'big'", "not a number", "> 0"])
case("config-R-nan", "config", cfg_set("paper_constants.R", float("nan")), [F, "R = nan", "finite number > 0"])
case("config-k2s-inf", "config", cfg_set("parameter_sets.fig5.k2s", float("inf")),
     [F, "parameter_sets.fig5", "k2s = inf", "finite number > 0"])
case("config-R-zero", "config", cfg_set("paper_constants.R", 0), [F, "paper_constants", "R = 0", "> 0"])
case("config-R-negative", "config", cfg_set("paper_constants.R", -1.14e-3), [F, "R = -0.00114", "> 0"])
case("config-k1n-zero", "config", cfg_set("parameter_sets.fig5.k1n", 0.0), [F, "parameter_sets.fig5", "k1n = 0", "> 0"])
case("config-k2s-negative", "config", cfg_set("parameter_sets.fig6_alpha3.k2s", -5.25e4),
     [F, "parameter_sets.fig6_alpha3", "k2s", "> 0"])
case("config-alpha-zero", "config", cfg_set("parameter_sets.fig7_beta2.alpha", 0), [F, "fig7_beta2", "alpha", "> 0"])
case("config-mu_s-negative", "config", cfg_set("paper_constants.mu_s", -0.1), [F, "mu_s = -0.1", ">= 0"])
case("config-mu_m-negative", "config", cfg_set("choices.mu_m", -0.02), [F, "choices", "mu_m", ">= 0"])
case("config-bool-as-number", "config", cfg_set("paper_constants.C_S", True), [F, "C_S = True", "must be"])
case("config-missing-key", "config", cfg_del("paper_constants.C_N"), [F, "paper_constants.C_N missing", "> 0"])
case("config-choice-bogus", "config", cfg_set("choices.theta_b_energy", "bogus"),
     [F, "theta_b_energy = 'bogus'", "paper_38, all_contacts"])
case("config-set-not-mapping", "config", cfg_set("parameter_sets.fig5", [1, 2]), [F, "parameter_sets.fig5", "mapping"])
case("config-figure-unknown-set", "config", cfg_set("figures.fig5.parameter_set", "nope"),
     [F, "figures.fig5", "parameter_sets ("])
case("config-figure-range", "config", cfg_set("figures.fig5.delta_max_over_delta_b", 0.5),
     [F, "delta_max_over_delta_b = 0.5", "(1, 10]"])
case("config-solver-rotations", "config", cfg_set("solver.rotations", "spinning"),
     [F, "solver.rotations", "free, locked"])
case("config-solver-dmax-one", "config", cfg_set("solver.dmax_over_delta_b", 1.0),
     [F, "solver.dmax_over_delta_b = 1.0", "(1, 10]"])
case("config-sec3-cell-area", "config", cfg_set("sec3.cell_area", -1.0), [F, "sec3.cell_area", "> 0"])
case("config-sec3-unknown", "config", cfg_set("sec3.foo", 1), [F, "sec3.foo", "allowed:"])
case("config-benchmarks-n-zero", "config", cfg_set("benchmarks.stress_test_n", 0), [F, "stress_test_n = 0", ">= 1"])
case("config-string-number", "config", cfg_set("paper_constants.C_N", "1e5"),
     [F, "C_N = '1e5'", "not a number", "YAML reads it as text"])
case("config-subnormal", "config", cfg_set("paper_constants.C_S", 1e-320), [F, "C_S", "subnormal", "> 0"])
case("config-kL-negative", "config", cfg_set("choices.kL_over_k2s", -1.0), [F, "kL_over_k2s", ">= 0"])
case("config-hostile-string", "config", cfg_set("paper_constants.R", hostile), [F, "paper_constants", "R = ", "not a number"])
# the file itself
case("config-not-yaml", "text", lambda work: "paper_constants: [1\n", [F, "not valid YAML"])
case("config-not-mapping", "text", lambda work: "- 1\n- 2\n", [F, "mapping"])
case("config-missing-file", "text", lambda work: None, [F, "file not found"])
case("config-duplicate-key", "text",
     lambda work: (REPO_CONFIG.replace("  mu_s: 0.7", "  mu_s: 0.7\n  mu_s: 0.6", 1)), [F, "duplicate key 'mu_s'"])
case("config-yaml-python-tag", "text",
     lambda work: REPO_CONFIG.replace("R: 1.14e-3", f"R: !!python/object/apply:os.system ['touch {work / MARKER}']", 1),
     [F, "not valid YAML", "python/object/apply"])
case("config-yte-template", "text",
     lambda work: "__use_yte__: true\n" + REPO_CONFIG + f"\nx:\n  ?{hostile(work)}: 1\n",
     [F, "unknown key '__use_yte__'", "allowed:"])
# studies: no varied parameter, empty or reversed ranges, duplicate names, unknown names, ...
S = "studies.my_study"
case("study-no-varied-parameter", "config", study({"base": "fig5", "vary": {}}), [F, S, "one or two parameters"])
case("study-reversed-range", "config", study({"base": "fig5", "vary": {"alpha": {"lin": [3.0, 1.0, 5]}}}),
     [F, S, "reversed", "first bound must be smaller"])
case("study-empty-range", "config", study({"base": "fig5", "vary": {"alpha": {"log": [2.0, 2.0, 5]}}}),
     [F, S, "empty or reversed"])
case("study-empty-list", "config", study({"base": "fig5", "vary": {"alpha": []}}), [F, S, "empty list"])
case("study-one-point", "config", study({"base": "fig5", "vary": {"alpha": {"lin": [1.0, 2.0, 1]}}}),
     [F, S, ">= 2"])
case("study-unknown-parameter", "config", study({"base": "fig5", "vary": {"k9": [1.0]}}),
     [F, S, "not a parameter", "allowed:"])
case("study-nan-value", "config", study({"base": "fig5", "vary": {"beta": [1.0, float("nan")]}}),
     [F, S, "beta", "finite"])
case("study-negative-stiffness", "config", study({"base": "fig5", "vary": {"k2n": [-1.0]}}), [F, S, "k2n", "> 0"])
case("study-unknown-base", "config", study({"base": "nope", "vary": {"alpha": [2.0]}}), [F, S, "base", "fig5"])
case("study-map-one-parameter", "config", study({"base": "fig5", "vary": {"alpha": [2.0]}, "plot": "map"}),
     [F, S, "two varied"])
case("study-route-bogus", "config", study({"base": "fig5", "vary": {"alpha": [2.0]}, "route": "fast"}),
     [F, S, "closed, events, incremental"])
case("study-chunks-zero", "config", study({"base": "fig5", "vary": {"alpha": [2.0]}, "chunks": 0}),
     [F, S, "chunks = 0", ">= 1"])
case("study-base-list", "config", study({"base": ["fig5"], "vary": {"alpha": [2.0]}}),
     [F, "studies.my_study.base", "must be a name"])
case("study-base-mapping", "config", study({"base": {"set": "fig5"}, "vary": {"alpha": [2.0]}}),
     [F, "studies.my_study.base", "must be a name"])
case("study-overflow", "config", study({"base": "fig5", "vary": {"alpha": [1e308]}}), [F, S, "overflow"])
case("study-bad-name", "config", lambda cfg, work: cfg["studies"].update({"9lives": cfg["studies"]["mu_m_duplicate"]}),
     [F, "studies.9lives", "letters, digits and _"])
case("study-duplicate-name", "text",
     lambda work: REPO_CONFIG + "  kL_sensitivity:\n    base: fig5\n    vary: {alpha: [2.0]}\n",
     [F, "duplicate key 'kL_sensitivity'"])


# paper/: a malformed equation string, unknown symbols and keys, a hostile string, missing files
def edit(rel, old, new):
    def change(work):
        path = work / rel
        text = path.read_text()
        assert old in text, (rel, old)
        path.write_text(text.replace(old, new(work) if callable(new) else new, 1))
    return change


def delete(rel):
    def change(work):
        (work / rel).unlink()
    return change


E35, E13 = "paper/equations/eq35.yaml", "paper/equations/eq13.yaml"
case("paper-malformed-equation", "paper", edit(E35, "rhs: 'K1e*Delta'", "rhs: 'K1e*Delta +'"),
     [E35, "(35)", "u.rhs", "not a valid expression", "allowed:"])
case("paper-unbalanced-parenthesis", "paper", edit("paper/equations/eq36.yaml", "rhs: '", "rhs: '(("),
     ["eq36.yaml", "(36)", "not a valid expression", "allowed:"])
case("paper-unknown-symbol", "paper", edit(E13, "lhs: 'Fn'", "lhs: 'Fn + foo'"),
     [E13, "(13)", "unknown symbol: 'foo'", "allowed:"], cli=False)
case("paper-hostile-string", "paper", edit(E35, "rhs: 'K1e*Delta'", lambda w: f'rhs: "{hostile(w)}"'),
     [E35, "(35)", "u.rhs", "allowed:"])
case("paper-hostile-attribute", "paper", edit(E35, "rhs: 'K1e*Delta'", "rhs: 'K1e.__class__.__mro__'"),
     [E35, "(35)", "syntax not allowed", "allowed:"])
case("paper-unknown-item-key", "paper", edit(E13, "  - item: ", "  - evaluate: true\n    item: "),
     [E13, "(13)", "unknown key(s) ['evaluate']", "allowed: item lhs rhs"], cli=False)
case("paper-duplicate-key", "paper", edit(E35, "    rhs: 'K1e*Delta'\n", "    rhs: 'K1e*Delta'\n    rhs: 'K2e'\n"),
     [E35, "duplicate key 'rhs'"])
case("paper-id-mismatch", "paper", edit("paper/equations/eq12.yaml", 'id: "12"', 'id: "13"'),
     ["eq12.yaml", "id '13' does not match the file name", "12"], cli=False)
case("paper-missing-equation", "paper", delete("paper/equations/eq37.yaml"), ["paper/equations/eq37.yaml", "file not found"])
case("paper-not-yaml", "paper", edit("paper/equations/eq05.yaml", "items:", "items: ["),
     ["eq05.yaml", "not valid YAML"], cli=False)
case("paper-symbol-without-unit", "paper", edit("paper/symbols.yaml", "unit: N/m, meaning: normal stiffness of the bonded",
                                                "meaning: normal stiffness of the bonded"),
     ["paper/symbols.yaml", "symbols.k1n", "'unit'"])
case("paper-parameter-nan", "paper", edit("paper/parameters.yaml", "value: 1.14e-3", "value: .nan"),
     ["paper/parameters.yaml", "printed[0] (R).value", "finite number"], cli=False)
case("paper-parameter-hostile-relation", "paper",
     edit("paper/parameters.yaml", "relation: 'alpha*k2s'", lambda w: f'relation: "{hostile(w)}"'),
     ["paper/parameters.yaml", "(k1m).relation", "allowed:"], cli=False)
case("paper-claim-unknown-test", "paper", edit("paper/claims.yaml", "test: no_rotation", "test: trust_me"),
     ["paper/claims.yaml", "C1-no-rotation", "test = 'trust_me'", "must be one of"], cli=False)
case("paper-claim-duplicate-id", "paper", edit("paper/claims.yaml", "id: C2-tension-2-3", "id: C1-no-rotation"),
     ["paper/claims.yaml", "C1-no-rotation", "given twice"], cli=False)
case("paper-missing-claims", "paper", delete("paper/claims.yaml"), ["paper/claims.yaml", "file not found"], cli=False)
# (9) with the index j and the radius R swapped (issue #14): a scalar where an index belongs; the
# pipeline, `grainbreak audit 9` and `grainbreak audit --file` give the same line
case("paper-index-swapped-with-scalar", "paper",
     edit("paper/equations/eq09.yaml", "2*R*(eps(i,j) - eps_p(i,j))*t(i)*n(j) + 2*R**2*",
          "2*j*(eps(i,R) - eps_p(i,R))*t(i)*n(R) + 2*j**2*"),
     ["eq09.yaml", "(9)", "du_et.rhs", "takes an index", "'R'"],
     cli=lambda work: [["audit", "9"], ["audit", "--file", str(work / "paper/equations/eq09.yaml")]])

# every CLI command, bad arguments (breakage has its own table in tests/test_cli.py)
case("cli-no-command", "cli", [], ["required: command"])
case("cli-unknown-command", "cli", ["frobnicate"], ["invalid choice: 'frobnicate'", "breakage", "curve"])
case("cli-curve-steps-zero", "cli", ["curve", "--solver", "incremental", "--steps", "0"], ["--steps 0", ">= 1"])
case("cli-curve-steps-not-int", "cli", ["curve", "--steps", "many"], ["--steps", "invalid int value: 'many'"])
case("cli-curve-dmax-negative", "cli", ["curve", "--solver", "incremental", "--dmax=-1e-6"], ["--dmax", "> 0"])
case("cli-curve-dmax-nan", "cli", ["curve", "--solver", "incremental", "--dmax", "nan"], ["--dmax nan", "> 0"])
case("cli-curve-solver-bogus", "cli", ["curve", "--solver", "fast"], ["--solver", "'closed', 'incremental'"])
case("cli-curve-set-negative-R", "cli", ["curve", "--set", "R=-1"], ["--set", "R = '-1'", "> 0"])
case("cli-curve-set-unknown", "cli", ["curve", "--set", "k9=1"], ["unknown parameter 'k9'", "known:"])
case("cli-curve-params-missing", "cli", ["curve", "--params", "nope.yaml"], ["--params nope.yaml", "file not found"])
case("cli-curve-config-missing", "cli", ["curve", "--config", "nope.yaml"], ["nope.yaml", "file not found"])
case("cli-curve-choice-bogus", "cli", ["curve", "--choice", "broken_contact_tension=glue"],
     ["broken_contact_tension = 'glue'", "spring, none"])
case("cli-breakage-printed-incremental", "cli", ["breakage", "--equations", "printed", "--solver", "incremental"],
     ["--equations printed", "--solver closed"])
case("cli-breakage-rotations-bogus", "cli", ["breakage", "--rotations", "spinning"], ["--rotations", "'free', 'locked'"])
case("cli-audit-not-an-equation", "cli", ["audit", "99"], ["audit '99'", "not an equation number", "1-57"])
case("cli-audit-unknown-item", "cli", ["audit", "35", "--item", "K9"], ["--item K9", "allowed:", "K1e"])
case("cli-audit-file-missing", "cli", ["audit", "--file", "nope.yaml"], ["--file nope.yaml", "file not found"])

# the LAMMPS cross-check: its config section and its command (refused before LAMMPS is loaded)
case("config-crosscheck-checks-zero", "config", cfg_set("crosscheck.checks", 0),
     [CONFIG, "crosscheck.checks = 0", "whole number in [10,"])
case("config-crosscheck-unknown-key", "config", cfg_set("crosscheck.speed", 9),
     [CONFIG, "crosscheck.speed", "unknown key", "allowed:"])
case("cli-crosscheck-setting-unknown", "cli", ["crosscheck", "--setting", "speed=9"],
     ["crosscheck.speed", "unknown key", "allowed:"])
case("cli-crosscheck-setting-nan", "cli", ["crosscheck", "--setting", "timestep_fraction=nan"],
     ["crosscheck.timestep_fraction = nan", "(0, 0.1]"])
case("cli-crosscheck-set-negative-kL", "cli", ["crosscheck", "--set", "kL=-5"], ["--set", "kL = '-5'", ">= 0"])
case("cli-crosscheck-parameter-set-unknown", "cli", ["crosscheck", "--parameter-set", "fig9"],
     ["crosscheck.parameter_set = 'fig9'", "parameter_sets"])
case("cli-crosscheck-out-dir-missing", "cli", ["crosscheck", "--quick", "--out", "/nonexistent/dir/x.json"],
     ["--out /nonexistent/dir/x.json", "does not exist"])

REPO_CONFIG = (Path(__file__).resolve().parent.parent / CONFIG).read_text()


# --- running a case ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def work(clean_build, tmp_path_factory):
    """A copy of the clean build, with a job made pending: Fig. 5's script newer than its outputs."""
    src, _ = clean_build
    w = clone_build(src, tmp_path_factory.mktemp("bad_input"))
    script = w / "workflow/scripts/fig5.py"
    t = time.time_ns()
    os.utime(script, ns=(t, t))
    dry = snakemake(w, "-j1", "-n")
    assert dry.returncode == 0 and "fig5" in dry.output, dry.output[-3000:]
    return w


TALLY = {"tried": 0, "refused": 0, "unchanged": 0}


def run_cli(argv, capsys):
    capsys.readouterr()
    try:
        rc = main(argv)
    except SystemExit as exc:
        rc = exc.code
    out, err = capsys.readouterr()
    return rc, out, err


def one_line(text, needles, what):
    lines = [line for line in text.splitlines() if line.strip()]
    assert len(lines) == 1, f"{what}: not one line: {text[-3000:]!r}"
    for needle in needles:
        assert needle in lines[0], f"{what}: {needle!r} not in {lines[0]!r}"
    return lines[0]


@pytest.mark.parametrize("kind, change, needles, cli", CASES)
def test_bad_input_is_refused_cleanly(work, kind, change, needles, cli, capsys, monkeypatch, request):
    TALLY["tried"] += 1
    monkeypatch.chdir(work)
    monkeypatch.delenv("GRAINBREAK_CONFIG", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(work / ".cache"))
    monkeypatch.setattr(transcription, "PAPER_DIR", str(work / "paper"))
    monkeypatch.setattr(generated_cache, "PAPER_DIR", str(work / "paper"))  # what the CLI reads
    before = tree_state(work / "results")
    saved = {p: p.read_bytes() for p in [work / CONFIG, *sorted((work / "paper").rglob("*.yaml"))]}
    try:
        if kind == "config":
            cfg = copy.deepcopy(yaml.safe_load(REPO_CONFIG))
            change(cfg, work)
            (work / CONFIG).write_text(yaml.safe_dump(cfg, sort_keys=False))
        elif kind == "text":
            text = change(work)
            if text is None:
                (work / CONFIG).unlink()
            else:
                (work / CONFIG).write_text(text)
        elif kind == "paper":
            change(work)
        lines = []
        if kind != "cli":
            r = snakemake(work, "-j1")
            assert r.returncode == 2, f"pipeline: exit {r.returncode}: {r.output[-3000:]}"
            lines.append(one_line(r.stderr, needles, "pipeline stderr"))
            assert r.stdout.strip() == "", r.stdout[-2000:]
            assert "rule " not in r.output and "jobid" not in r.output, "a job was started"
        argvs = {"config": [["breakage", "--config", str(work / CONFIG)], ["curve", "--config", str(work / CONFIG)]],
                 "text": [["breakage", "--config", str(work / CONFIG)], ["curve", "--config", str(work / CONFIG)]],
                 "paper": cli(work) if callable(cli) else [["breakage", "--equations", "printed"]] if cli else [],
                 "cli": [change]}[kind]
        for argv in argvs:
            rc, out, err = run_cli(argv, capsys)
            assert rc == 2, f"grainbreak {' '.join(argv)}: exit {rc}; stderr {err!r}"
            assert out == "", f"grainbreak {' '.join(argv)}: stdout {out[:500]!r}"
            lines.append(one_line(err, needles, f"grainbreak {' '.join(argv)} stderr"))
        TALLY["refused"] += 1
    finally:
        for p, data in saved.items():
            p.write_bytes(data)
    assert not (work / MARKER).exists(), "a hostile string ran"
    assert tree_state(work / "results") == before, "results/ changed"
    TALLY["unchanged"] += 1
    print(f"\n[{request.node.callspec.id}] " + " | ".join(lines))


def test_bad_input_table_covers_the_issue():
    ids = [p.id for p in CASES]
    assert len(ids) >= 30 and len(set(ids)) == len(ids)
    kinds = {p.values[0] for p in CASES}
    assert kinds == {"config", "text", "paper", "cli"}
    for needle in ("unknown", "nan", "inf", "zero", "negative", "mu_s", "reversed", "empty", "no-varied",
                   "duplicate-name", "malformed", "missing", "hostile"):
        assert any(needle in i for i in ids), needle


def test_zz_tally():
    """Runs last in this module: the counts of the table (printed with -s; asserted)."""
    if TALLY["tried"] == 0:
        pytest.skip("the table did not run in this session (-k)")
    print(f"\nbad inputs: {TALLY['tried']} tried, {TALLY['refused']} refused cleanly, "
          f"{TALLY['unchanged']} with results/ unchanged")
    assert TALLY["tried"] == TALLY["refused"] == TALLY["unchanged"] == len(CASES), TALLY


def test_yte_configfile_is_refused_but_snakemake_reads_it_first(work):
    """A --configfile that is a YTE template is refused (exit 2, one line, results/ unchanged); but
    Snakemake's own loader evaluates the template before the workflow runs, so its Python has run by
    then -- a known limitation (README, "what happens when"), reported as xfail while it holds."""
    marker = work / MARKER
    bad = work / "hostile.yaml"
    bad.write_text(f"__use_yte__: true\nnot_a_key:\n  ?{hostile(work)}: 1\n")
    before = tree_state(work / "results")
    try:
        r = snakemake(work, "-j1", "--configfile", "hostile.yaml")
    finally:
        bad.unlink()
    assert r.returncode == 2, r.output[-3000:]
    one_line(r.stderr, ["hostile.yaml", "__use_yte__", "not accepted"], "pipeline stderr")
    assert "rule " not in r.output and "jobid" not in r.output
    assert tree_state(work / "results") == before
    if marker.exists():
        marker.unlink()
        pytest.xfail("Snakemake's config loader ran the YTE template's Python before the workflow refused it")
