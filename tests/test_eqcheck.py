"""The audit must catch planted errors and leave correct equations alone.

No status is hard-coded from the report: each test first lets the check judge the transcription
as it is, then plants an error into an item the check found consistent and asserts that the check
now flags it -- and, where it proposes a correction, that the correction restores the original.
"""

import copy
import os

import numpy as np
import pytest
import sympy as sp

from grainbreak.audit import check as eqcheck
from grainbreak.audit.context import Context
from grainbreak.audit.correction import replace_at, tree_paths
from grainbreak.audit.numeric import ev, rand_values, rel_diff
from grainbreak.generated import cache as artefacts
from grainbreak.paper import transcription
from grainbreak.symbolic import derivation
from grainbreak.symbolic.parsing import ParseError, parse
from grainbreak.symbolic.symbols import S


@pytest.fixture(scope="module")
def setup():
    eqs = transcription.load_equations()
    syms = transcription.load_symbols()
    der = derivation.derive()
    derived = {k: q.expr for k, q in der.quantities.items()}
    ctx = Context(derived, syms, eqs)
    return eqs, syms, derived, ctx


def first_add(expr):
    for path, node in tree_paths(expr):
        if isinstance(node, sp.Add) and len(node.args) >= 2:
            return path, node
    raise AssertionError("no sum to plant an error in")


def plant(expr, how):
    path, node = first_add(expr)
    args = list(node.args)
    if how == "factor":
        args[0] = sp.Mul(2, args[0], evaluate=False)
    elif how == "sign":
        args[-1] = sp.Mul(-1, args[-1], evaluate=False)
    elif how == "drop":
        args = args[1:]
    new = sp.Add(*args, evaluate=False) if len(args) > 1 else args[0]
    return replace_at(expr, path, new)


PLANT_TARGETS = [("27", "dpsi43_du"), ("30", "dpsi31_dv"), ("33", "eq33_dv"), ("34", "F"),
                 ("39", "psi_before"), ("43", "F_after"), ("48", "du_et"), ("8", "du_en"), ("11", "sigma")]


@pytest.mark.parametrize("target", PLANT_TARGETS, ids=lambda t: f"({t[0]}){t[1]}")
@pytest.mark.parametrize("how", ["factor", "sign", "drop"])
def test_planted_error_is_caught(setup, target, how):
    eqs, syms, derived, ctx = setup
    eid, name = target
    eq = eqs[eid]
    item = eq.items[name]
    original = eqcheck.check_item(eq, item, ctx)
    assert original.status == "consistent", f"precondition: ({eid}) {name} is judged {original.status}"
    bad = copy.copy(item)
    bad.rhs = plant(item.rhs if item.rhs is not None else item.expr, how)
    if item.rhs is None:
        bad.expr, bad.rhs = bad.rhs, None
    got = eqcheck.check_item(eq, bad, ctx)
    assert got.status != "consistent", f"planted {how} in ({eid}) {name} not caught"
    assert got.max_rel_diff is None or got.max_rel_diff > 1e-6
    if got.status == "typo" and got.corrected is not None and not item.index_notation:
        # the proposed correction must agree with the reference, like the untouched item does
        fixed = parse(got.corrected.split("=", 1)[1] if "=" in got.corrected else got.corrected, ctx.names)
        good = item.rhs if item.rhs is not None else item.expr
        env = rand_values(fixed.free_symbols | good.free_symbols, np.random.default_rng(0))
        assert rel_diff(ev(fixed, env), ev(good, env)) < 1e-9


def test_untouched_items_stay_consistent_next_to_a_planted_one(setup):
    eqs, syms, derived, ctx = setup
    eq = copy.deepcopy(eqs["27"])
    before = {n: eqcheck.check_item(eq, it, ctx).status for n, it in eq.items.items()}
    eq.items["dpsi43_du"].expr = plant(eq.items["dpsi43_du"].expr, "factor")
    after = {n: eqcheck.check_item(eq, it, ctx).status for n, it in eq.items.items()}
    assert after["dpsi43_du"] != "consistent"
    assert {n: s for n, s in after.items() if n != "dpsi43_du"} == \
        {n: s for n, s in before.items() if n != "dpsi43_du"}


def test_a_flagged_printed_equation_gets_a_verified_correction(setup):
    """Whatever the check says of (35) K1e, a proposed correction must equal the derived K1e."""
    eqs, syms, derived, ctx = setup
    for name in ("K1e", "K2e"):
        e = eqcheck.check_item(eqs["35"], eqs["35"].items[name], ctx)
        if e.status == "consistent":
            continue
        assert e.corrected is not None
        fixed = parse(e.corrected.split("=", 1)[1], ctx.names)
        assert sp.simplify(sp.cancel(fixed - derived[name])) == 0


def test_dimension_check_catches_a_planted_unit_error(setup):
    eqs, syms, derived, ctx = setup
    eq = eqs["16"]
    item = copy.copy(eq.items["M"])
    assert eqcheck.check_item(eq, item, ctx).status == "consistent"
    item.rhs = sp.Mul(item.rhs, sp.Pow(S("R"), -1, evaluate=False), evaluate=False)  # M = k1m R dw
    got = eqcheck.check_item(eq, item, ctx)
    assert got.status != "consistent"
    assert "left" in got.dimension and "right" in got.dimension


def test_index_notation_error_is_caught(setup):
    """Rename a summed index in (56) (a consistent item): the Einstein check and the numbers object."""
    eqs, syms, derived, ctx = setup
    eq = eqs["56"]
    item = copy.copy(eq.items["sigma"])
    assert eqcheck.check_item(eq, item, ctx).status == "consistent"
    k, j = sp.Symbol("k", integer=True), sp.Symbol("j", integer=True)
    fn = sp.Function("eps")
    item.rhs = item.rhs.xreplace({fn(k, sp.Symbol("l", integer=True)): fn(j, sp.Symbol("l", integer=True))})
    got = eqcheck.check_item(eq, item, ctx)
    assert got.status != "consistent"


def test_hostile_strings_are_refused_and_nothing_runs(tmp_path):
    marker = tmp_path / "pwned"
    hostile = [
        f"__import__('os').system('touch {marker}')",
        f"(lambda: __import__('os').system('touch {marker}'))()",
        "k1n.__class__.__mro__",
        "[x for x in ().__class__.__bases__]",
        f"open('{marker}', 'w')",
        "k1n if 1 else 2",
        "9**9**9",
    ]
    for text in hostile:
        with pytest.raises(ParseError):
            parse(text, ["k1n"])
    assert not marker.exists()


def test_hostile_string_in_a_transcription_file_is_refused(tmp_path):
    paper = tmp_path / "paper"
    (paper / "equations").mkdir(parents=True)
    src = os.path.join(os.path.dirname(__file__), "..", "paper")
    (paper / "symbols.yaml").write_text(open(os.path.join(src, "symbols.yaml")).read())
    marker = tmp_path / "pwned"
    (paper / "equations" / "eq13.yaml").write_text(
        'id: "13"\nlatex: "x"\nitems:\n  - item: Fn\n    lhs: Fn\n'
        f"    rhs: \"__import__('os').system('touch {marker}')\"\n")
    with pytest.raises(transcription.TranscriptionError) as err:
        transcription.load_equations(str(paper))
    assert "eq13.yaml" in str(err.value) and "(13)" in str(err.value)
    assert not marker.exists()


def test_every_numbered_equation_is_transcribed():
    eqs = transcription.load_equations()
    assert sorted(int(i) for i in eqs) == list(range(1, 58))
    for eq in eqs.values():
        assert eq.latex.strip() and eq.items


def test_printed_module_reads_the_transcription():
    """The printed closed form really comes from paper/: its K1e equals the transcribed (35)."""
    eqs = transcription.load_equations()
    mod = artefacts.printed_module()
    f, args = mod.FUNCTIONS["K1e"]
    vals = {a: 1.0 + 0.1 * i for i, a in enumerate(args)}
    want = float(eqs["35"].items["K1e"].rhs.evalf(subs={S(a): v for a, v in vals.items()}))
    assert float(f(*[vals[a] for a in args])) == pytest.approx(want, rel=1e-12)
