"""The audit beyond single planted errors (issue #14): two-edit corrections, strange transcriptions,
the edit lists of the corrections, the grammar check the workflow runs without sympy, and the
incremental audit (per-item cache, declared dependencies between equations).

As in tests/test_eqcheck.py nothing is taken from the report: each test lets the check judge the
transcription as it is first, and plants its errors into items the check finds consistent.
"""

from __future__ import annotations

import copy
import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from grainbreak.audit import check as eqcheck
from grainbreak.audit.context import Context
from grainbreak.audit.edits import Edit, apply_edits, from_dicts, tree_paths
from grainbreak.audit.incremental import audit
from grainbreak.audit.numeric import ev, rand_values, rel_diff
from grainbreak.audit.references import REFERENCES, dependents, reads
from grainbreak.core.errors import ParseError, TranscriptionError
from grainbreak.core.memo import Memo
from grainbreak.paper import files, transcription
from grainbreak.paper.transcription import Item
from grainbreak.symbolic import derivation
from grainbreak.symbolic.grammar import check as grammar_check
from grainbreak.symbolic.parsing import parse
from grainbreak.symbolic.symbols import S

REPO = Path(__file__).resolve().parent.parent
PAPER = REPO / "paper"


@pytest.fixture(scope="module")
def setup(derivation_json):
    eqs = transcription.load_equations(str(PAPER))
    syms = transcription.load_symbols(str(PAPER))
    derived = derivation.load(derivation_json)
    return eqs, syms, derived, Context(derived, syms, eqs)


@pytest.fixture(scope="module")
def judged(setup):
    eqs, _, _, ctx = setup
    return {(eid, n): eqcheck.check_item(eqs[eid], it, ctx) for eid in eqs for n, it in eqs[eid].items.items()}


# --- two unrelated errors -----------------------------------------------------------------------

PAIRS = [("multiply_term", "negate_term"), ("negate_term", "drop_term"), ("multiply_term", "drop_term")]


def _terms(tree):
    return [p + (i,) for p, n in tree_paths(tree) if isinstance(n, sp.Add) for i in range(len(n.args))]


def _edit(op, path):
    return Edit(op, path, (("factor", sp.Integer(2)),) if op == "multiply_term" else ())


def test_two_planted_errors_are_caught_and_mostly_corrected(setup, judged):
    """Two errors in two different terms (the first term of the first sum, the last term of the last
    sum) of every consistent item that has them: every case is caught; where a correction is proposed
    it restores the item; the share restored and the time per item are printed."""
    eqs, _, _, ctx = setup
    cases, caught, restored, seconds = [], 0, 0, []
    for (eid, name), entry in sorted(judged.items(), key=lambda kv: (int(kv[0][0]), kv[0][1])):
        item = eqs[eid].items[name]
        if entry.status != "consistent" or item.index_notation or entry.max_rel_diff is None:
            continue
        tree = eqcheck.printed_tree(item, ctx)
        terms = _terms(tree)
        if len(terms) < 2 or terms[0][:len(terms[-1])] == terms[-1] or terms[-1][:len(terms[0])] == terms[0]:
            continue
        key = "rhs" if item.raw.get("rhs") is not None else "expr"
        good = getattr(item, key)
        for op_a, op_b in PAIRS:
            text = sp.sstr(apply_edits(tree, (_edit(op_a, terms[0]), _edit(op_b, terms[-1]))))
            bad = copy.copy(item)
            bad.raw = {**item.raw, key: text}
            setattr(bad, key, parse(text, ctx.names))
            t = time.process_time()
            got = eqcheck.check_item(eqs[eid], bad, ctx)
            seconds.append(time.process_time() - t)
            cases.append((eid, name, op_a, op_b, got.status))
            caught += got.status != "consistent"
            assert got.max_rel_diff is None or got.max_rel_diff > 1e-6
            if got.status == "typo":
                assert got.edits, "a correction without its edits"
                fixed = parse(got.corrected.split("=", 1)[1] if item.lhs is not None else got.corrected, ctx.names)
                env = rand_values(fixed.free_symbols | good.free_symbols, np.random.default_rng(0))
                assert rel_diff(ev(fixed, env) * np.ones(7), ev(good, env) * np.ones(7)) < 1e-9, (eid, name, got.correction)
                restored += 1
    items = {(c[0], c[1]) for c in cases}
    print(f"\ntwo planted errors: {len(cases)} cases over {len(items)} items; detected {caught / len(cases):.0%}, "
          f"corrected back to the printed-correct item {restored / len(cases):.0%}; check time per item "
          f"{np.mean(seconds):.2f} s mean, {max(seconds):.2f} s max (CPU)")
    assert len(items) >= 10
    assert caught == len(cases)
    assert restored >= 0.8 * len(cases)


def test_a_correction_rebuilds_from_its_edits(setup, judged):
    """Every correction found in the transcription, rebuilt from its stored edit list applied to the
    printed tree (parsed with evaluate=False), is its corrected form, character for character."""
    eqs, _, _, ctx = setup
    found = 0
    for (eid, name), entry in judged.items():
        if entry.status != "typo" or entry.corrected is None:
            continue
        item = eqs[eid].items[name]
        zero = getattr(REFERENCES.get((eid, name)), "zero_equation", False)
        tree = eqcheck.printed_tree(item, ctx, zero)
        edits = from_dicts(json.loads(json.dumps(entry.edits)), ctx.names)
        rebuilt = sp.sstr(apply_edits(tree, edits), order="none")
        rhs = entry.corrected.split(" = ", 1)[1] if item.lhs is not None and not zero else entry.corrected
        assert rebuilt == rhs, (eid, name)
        for e in entry.edits:
            node = tree
            for i in e["path"]:
                node = node.args[i]  # every path leads into the printed tree
        found += 1
    assert found >= 3


# --- strange transcriptions ---------------------------------------------------------------------

def test_index_swapped_with_a_scalar_is_one_transcription_error(tmp_path):
    """(9) with the index j and the radius R swapped: refused with one line naming the file, the
    equation, the item and the fragment, by the loader, the sympy-free check and `grainbreak audit`."""
    eq9 = (PAPER / "equations/eq09.yaml").read_text()
    old = "2*R*(eps(i,j) - eps_p(i,j))*t(i)*n(j) + 2*R**2*"
    assert old in eq9
    bad = tmp_path / "eq09.yaml"
    bad.write_text(eq9.replace(old, "2*j*(eps(i,R) - eps_p(i,R))*t(i)*n(R) + 2*j**2*"))
    names = set(transcription.load_symbols(str(PAPER)))
    for load in (transcription.load_equation, files.check_equation):
        with pytest.raises(TranscriptionError) as err:
            load(str(bad), names)
        msg = str(err.value)
        assert "\n" not in msg and "(9)" in msg and "du_et.rhs" in msg and "'R'" in msg and "index" in msg
    r = subprocess.run([sys.executable, "-m", "grainbreak.cli", "audit", "--file", str(bad)], capture_output=True,
                       text=True, cwd=REPO)
    assert r.returncode == 2 and r.stdout == "", r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and "transcription error" in r.stderr and "Traceback" not in r.stderr


def test_an_item_the_check_cannot_evaluate_is_an_entry(setup):
    """Built past the parser (a scalar where an index belongs, an index used as a factor): the check
    gives an `inconsistent` entry with the reason, never a traceback."""
    eqs, _, _, ctx = setup
    i, j = sp.Symbol("i", integer=True), sp.Symbol("j", integer=True)
    R = S("R")
    eps, n, t = sp.Function("eps"), sp.Function("n"), sp.Function("t")
    item = copy.copy(eqs["9"].items["du_et"])
    item.rhs = 2 * j * eps(i, R) * t(i) * n(R)
    item.raw = {**item.raw, "rhs": "2*j*eps(i,R)*t(i)*n(R)"}
    got = eqcheck.check_item(eqs["9"], item, ctx)
    assert got.status == "inconsistent"
    assert "cannot evaluate" in got.evidence and "Cannot convert symbols to int" in got.evidence
    # an index where a scalar belongs parses (the grammar allows indices in index notation): it is
    # judged, not crashed on
    item2 = copy.copy(eqs["9"].items["du_et"])
    text = item2.raw["rhs"].replace("2*R**2*", "2*j**2*")
    item2.raw = {**item2.raw, "rhs": text}
    item2.rhs = parse(text, ctx.names, index_notation=True)
    assert eqcheck.check_item(eqs["9"], item2, ctx).status == "inconsistent"


def test_no_item_of_the_transcription_fails_to_evaluate(judged):
    """The catch-all of check_item never fires on the transcription (a builder reading an equation it
    does not declare would land there: grainbreak.audit.context.Context.view)."""
    bad = [k for k, e in judged.items() if "cannot evaluate" in e.evidence]
    assert not bad, bad


# --- the grammar check of the workflow (no sympy) -----------------------------------------------

BAD = ["K1e*Delta +", "((K1e", "foo + 1", "K1e.__class__", "(K1e < 1) + 1", "eps(i, R)", "delta(i)", "n(i, j",
       "D(u(i), R)", "sin(1, 2)", "R**100", "R**(2*40)", "__import__('os')", "lambda: 1", "R[0]", "'text'", "1e400",
       "K1e if R else Delta", "Int(R, R)", "e3(i)"]


def test_the_grammar_check_accepts_exactly_what_the_parser_accepts():
    names = list(transcription.load_symbols(str(PAPER)))
    texts = [str(it.raw[k]) for eq in transcription.load_equations(str(PAPER)).values() for it in eq.items.values()
             for k in ("lhs", "rhs", "expr", "condition") if it.raw.get(k) is not None]
    assert len(texts) > 150
    for text in texts + BAD:
        for idx in (False, True):
            try:
                parse(text, names, index_notation=idx)
                parsed = True
            except ParseError:
                parsed = False
            try:
                grammar_check(text, names, index_notation=idx)
                checked = True
            except ParseError:
                checked = False
            assert parsed == checked, (text, idx)
    for text in BAD:
        with pytest.raises(ParseError):
            grammar_check(text, names, index_notation=True)


def test_validating_paper_imports_no_sympy():
    code = ("import sys; sys.path.insert(0, 'src'); from grainbreak.paper.files import validate_paper; "
            "from grainbreak.audit.claims_file import load_claims; validate_paper('paper'); load_claims('paper'); "
            "assert 'sympy' not in sys.modules and 'numpy' not in sys.modules, sorted(sys.modules)")
    r = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


# --- the incremental audit ----------------------------------------------------------------------

def test_dependencies_between_equations_are_declared():
    """The references built from printed equations: (56) from (11), (57) from (12) -- read from the
    builders, and the reverse map the incremental audit uses."""
    built_from = {k: reads(*k) for k in REFERENCES if reads(*k)}
    assert built_from == {("56", "sigma"): ("11",), ("57", "mu"): ("12",)}
    assert dependents("11") == [("56", "sigma")] and dependents("35") == []


@pytest.fixture()
def paper_copy(tmp_path):
    dst = tmp_path / "paper"
    shutil.copytree(PAPER, dst)
    return dst


def _edit_note(path, text="(edited)"):
    src = path.read_text()
    assert "note: '" in src
    path.write_text(src.replace("note: '", f"note: '{text} ", 1))


def test_an_edit_rechecks_only_what_it_can_change(paper_copy, derivation_json, tmp_path):
    memo = Memo(str(tmp_path / "memo"))
    first = audit(str(paper_copy), derivation_json, memo)
    items = [f"{e}/{n}" for e in sorted(first.equations, key=int) for n in first.equations[e].items]
    assert first.cached == 0 and first.checked == items + ["conventions"]
    again = audit(str(paper_copy), derivation_json, memo)
    assert again.checked == [] and again.entries == first.entries

    eq30 = paper_copy / "equations/eq30.yaml"
    _edit_note(eq30)  # a note does not enter the check: nothing is checked again, the entry shows it
    after = audit(str(paper_copy), derivation_json, memo)
    assert after.checked == []
    assert [e["note"] for e in after.entries if e["id"] == "30"][0].startswith("(edited)")
    assert after.entries == audit(str(paper_copy), derivation_json, None).entries

    text = eq30.read_text()  # a different reading of the first item: that item alone
    eq30.write_text(text.replace("3*u - sqrt(3)*v", "3*u + sqrt(3)*v", 1))
    after = audit(str(paper_copy), derivation_json, memo)
    assert after.checked == ["30/dpsi31_du"]
    fresh = audit(str(paper_copy), derivation_json, None)
    assert after.entries == fresh.entries  # the cache gives what a full check gives
    assert [e["status"] for e in fresh.entries if e["id"] == "30"] == ["typo", "consistent"]

    eq11 = paper_copy / "equations/eq11.yaml"  # (56) is built from (11): both
    eq11.write_text(eq11.read_text().replace("2*R**2/V*", "2*R**2/V*1*", 1))
    assert audit(str(paper_copy), derivation_json, memo).checked == ["11/sigma", "56/sigma"]

    (tmp_path / "derivation.json").write_bytes(Path(derivation_json).read_bytes().replace(b'"meaning"', b'"meaning" ', 1))
    changed = audit(str(paper_copy), str(tmp_path / "derivation.json"), memo)
    assert changed.checked == first.checked  # a new derivation artefact: everything again


def test_the_light_check_and_the_code_key_come_from_the_memo_while_their_inputs_are_unchanged(
        paper_copy, tmp_path, monkeypatch):
    """The light part of the audit (grainbreak.audit.incremental): each equation file is checked by the
    grammar once and then read from the memo while its bytes, the symbol names and grainbreak's
    sources are unchanged, to the same Equation; an edited file is checked again (a bad formula is the
    same error as without the memo); other sources check every file again.  The key of the checking
    code likewise."""
    from grainbreak.audit import incremental

    checked, grammar = [], files.check
    monkeypatch.setattr(files, "check", lambda text, names, **kw: checked.append(text) or grammar(text, names, **kw))
    memo = Memo(str(tmp_path / "memo"))

    def shape(eqs):
        return {k: (e.id, e.section, e.latex, e.transcription_notes, e.path,
                    {n: (i.raw, i.lhs, i.rhs, i.expr, i.condition, i.free) for n, i in e.items.items()})
                for k, e in eqs.items()}

    plain, _ = incremental.light_equations(str(paper_copy))
    n = len(checked)
    assert n > 150
    checked.clear()
    first, _ = incremental.light_equations(str(paper_copy), memo=memo)
    assert len(checked) == n and shape(first) == shape(plain)
    checked.clear()
    again, _ = incremental.light_equations(str(paper_copy), memo=memo)
    assert checked == [] and shape(again) == shape(plain)  # every file from the memo

    eq30 = paper_copy / "equations/eq30.yaml"
    text = eq30.read_text()
    eq30.write_text(text.replace("3*u - sqrt(3)*v", "3*u + sqrt(3)*v", 1))
    edited, _ = incremental.light_equations(str(paper_copy), memo=memo)
    assert 0 < len(checked) < 10 and all("v" in t or "u" in t for t in checked)  # (30) alone
    assert shape(edited) == shape(incremental.light_equations(str(paper_copy))[0])
    eq30.write_text(text.replace("3*u - sqrt(3)*v", "3*u - sqrt(3)*", 1))
    with pytest.raises(TranscriptionError) as with_memo:
        incremental.light_equations(str(paper_copy), memo=memo)
    with pytest.raises(TranscriptionError) as without:
        incremental.light_equations(str(paper_copy))
    assert str(with_memo.value) == str(without.value)
    eq30.write_text(text)
    checked.clear()
    incremental.light_equations(str(paper_copy), memo=memo, sources="other sources")
    assert len(checked) == n  # another grainbreak: every file checked again

    key = incremental.code_key()
    assert incremental.code_key(memo) == key
    monkeypatch.setattr(incremental, "code_files", lambda modules: pytest.fail("the code key was computed again"))
    assert incremental.code_key(memo) == key  # from the memo
    monkeypatch.undo()
    assert incremental.code_key(memo, sources="other sources") == key  # computed again, the same closure


def test_the_cli_audits_one_equation_in_process(tmp_path):
    env = {"XDG_CACHE_HOME": str(tmp_path / "cache")}
    import os

    for _ in range(2):  # the first run may regenerate the derivation artefact into the cache
        t = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "grainbreak.cli", "audit", "35", "--json", "--no-cache"], cwd=REPO,
                           capture_output=True, text=True, env={**os.environ, **env})
        dt = time.perf_counter() - t
        assert r.returncode == 0, r.stderr
    entries = json.loads(r.stdout)
    assert [e["item"] for e in entries] == list(transcription.load_equations(str(PAPER), ids=["35"])["35"].items)
    assert all(e["id"] == "35" for e in entries)
    print(f"\ngrainbreak audit 35 --json --no-cache: {dt:.2f} s (wall, this machine, now)")
    r = subprocess.run([sys.executable, "-m", "grainbreak.cli", "audit", "35", "--item", "K1e"], cwd=REPO,
                       capture_output=True, text=True, env={**os.environ, **env})
    assert r.returncode == 0 and r.stdout.startswith("(35) K1e: "), r.stderr
    for argv, needle in ((["audit", "0"], "not an equation number"), (["audit", "35", "--item", "K9"], "--item K9"),
                         (["audit", "--file", str(tmp_path / "none.yaml")], "file not found")):
        r = subprocess.run([sys.executable, "-m", "grainbreak.cli", *argv], cwd=REPO, capture_output=True, text=True,
                           env={**os.environ, **env})
        assert r.returncode == 2 and r.stdout == "" and needle in r.stderr and len(r.stderr.splitlines()) == 1, r.stderr
