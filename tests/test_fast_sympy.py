"""The derivation's shortcuts through sympy give what sympy gives without them: gcd_terms
remembered during the derivation and the code generation (grainbreak.symbolic.gcdmemo), substitution
by xreplace where it is subs (grainbreak.symbolic.derivation.at), and a job's larger sympy cache
(grainbreak.core.jobs.SYMPY_CACHE)."""

import json
import os
import subprocess
import sys
from pathlib import Path

import sympy as sp
import sympy.polys.rationaltools as rationaltools
from sympy.core import exprtools

from grainbreak.symbolic import gcdmemo
from grainbreak.symbolic.derivation import at
from grainbreak.symbolic.gcdmemo import shared_gcd_terms

REPO = Path(__file__).resolve().parents[1]
x, y, z = sp.symbols("x y z")
ORIGINAL = exprtools.gcd_terms


def test_in_the_context_a_repeated_call_returns_the_first_result_and_each_flag_is_its_own_key():
    terms = x / 2 + 1 / x  # each of the four flag sets gives another form
    plain = {flags: ORIGINAL(terms, *flags) for flags in [(False, True, True), (False, False, True),
                                                           (True, False, False), (False, True, False)]}
    assert len(set(plain.values())) == 4
    with shared_gcd_terms():
        for mod in (exprtools, rationaltools, sp):
            assert mod.gcd_terms is not ORIGINAL
        for flags, want in plain.items():
            first = exprtools.gcd_terms(terms, *flags)
            again = rationaltools.gcd_terms(terms, isprimitive=flags[0], clear=flags[1], fraction=flags[2])
            assert first == want and again is first
        as_list = [x / 2, x * y / 2]
        got = exprtools.gcd_terms(as_list, fraction=True)
        assert got == ORIGINAL([x / 2, x * y / 2], fraction=True)
        assert exprtools.gcd_terms([x / 2, x * y / 2], fraction=True) is got
    for mod in (exprtools, rationaltools, sp):
        assert mod.gcd_terms is ORIGINAL
    assert gcdmemo._active is None


def test_non_commutative_terms_are_not_remembered_and_nested_contexts_share_one_memo():
    A = sp.Symbol("A", commutative=False)
    with shared_gcd_terms():
        nc = A * x + A * y
        assert exprtools.gcd_terms(nc) == ORIGINAL(nc)
        assert not any(nc in k[0] if isinstance(k[0], tuple) else k[0] == nc for k in gcdmemo._active)
        outer = gcdmemo._active
        exprtools.gcd_terms(x * y + x * z)
        with shared_gcd_terms():
            assert gcdmemo._active is outer
            assert exprtools.gcd_terms(x * y + x * z) is exprtools.gcd_terms(x * y + x * z)
        assert gcdmemo._active is outer and exprtools.gcd_terms is not ORIGINAL
    assert gcdmemo._active is None and exprtools.gcd_terms is ORIGINAL


def test_at_is_subs_for_symbols_and_leaves_everything_else_to_subs(monkeypatch):
    u, v, d = sp.symbols("u v Delta")
    k1 = (x + 2 * y) / (x * y - z)
    cases = [((u * x + v) ** 2 * (u - 3 * v) + u / (v + d), {u: k1 * d, v: x * d}),
             (sp.sqrt(3) * u * v - u**2 / 2 + 1, {u: 0, v: 0}),
             (sp.Rational(1, 2) * (u - v) ** 2 + x, {u: -v + d, v: 1}),  # the first value holds a key
             (u * v * x + u * v, {u * v: z}),  # a key that is not a Symbol
             (sp.Integer(7), {u: 1})]
    calls = []
    real_subs = sp.Basic.subs
    monkeypatch.setattr(sp.Basic, "subs", lambda self, *a, **k: calls.append(a) or real_subs(self, *a, **k))
    for expr, values in cases:
        calls.clear()
        got = at(expr, values)
        assert got == real_subs(expr, values) and sp.srepr(got) == sp.srepr(real_subs(expr, values))
        assert bool(calls) == (expr is cases[2][0] or expr is cases[3][0])  # subs only where it must


#: in a fresh interpreter: the derivation's files and both generated modules (their sha256), the
#: number of gcd_terms calls made and of those sympy computed; argv[1] == "off": sympy as it is (no
#: module rebound, subs where the derivation substitutes, sympy's own cache size)
SCRIPT = r"""
import hashlib, json, os, sys, tempfile
from grainbreak.symbolic import codegen, derivation, gcdmemo
calls = {"asked": 0, "computed": 0}
original, remembered = gcdmemo._ORIGINAL, gcdmemo._remembered
def computed(*a, **k):
    calls["computed"] += 1
    return original(*a, **k)
def asked(*a, **k):
    calls["asked"] += 1
    return remembered(*a, **k)
mods = gcdmemo._bindings(original)
gcdmemo._ORIGINAL, gcdmemo._remembered = computed, asked
for m in mods:  # sympy's calls counted in both modes
    m.gcd_terms = computed
if sys.argv[1] == "off":  # the context rebinds nothing, and subs substitutes: sympy as it is
    gcdmemo._bindings = lambda fn: [] if fn is computed else [m for m in mods if m.gcd_terms is fn]
    derivation.at = lambda expr, values: expr.subs(values)
os.chdir(tempfile.mkdtemp())  # relative paths: the generated modules name the artefact's path
paths = {k: k for k in ("derivation.json", "derivation.tex", "closed_form.py", "closed_form_mp.py")}
derivation.save(derivation.derive(), paths["derivation.json"], paths["derivation.tex"])
codegen.generate_both(paths["derivation.json"], paths["closed_form.py"], paths["closed_form_mp.py"], key="k")
left = [n for n, m in sys.modules.items() if getattr(m, "gcd_terms", None) is asked]
import sympy.core.cache
print(json.dumps({"calls": calls, "left_bound": left, "cache_size": sympy.core.cache.SYMPY_CACHE_SIZE,
                  "sha256": {k: hashlib.sha256(open(p, "rb").read()).hexdigest() for k, p in paths.items()}}))
"""


def _run(mode):
    from grainbreak.core.jobs import SYMPY_CACHE

    env = {k: v for k, v in os.environ.items() if k != "SYMPY_CACHE_SIZE"}  # "off": sympy's own cache size
    env = {**env, "PYTHONPATH": str(REPO / "src"), **(SYMPY_CACHE if mode == "on" else {})}  # "on": a job's
    r = subprocess.run([sys.executable, "-c", SCRIPT, mode], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout)


def test_the_derivation_and_the_generated_modules_are_the_same_bytes_as_with_sympy_alone():
    memo, plain = _run("on"), _run("off")
    assert memo["sha256"] == plain["sha256"]
    assert memo["cache_size"] > plain["cache_size"]  # a job's sympy cache, and sympy's own
    assert memo["left_bound"] == [] == plain["left_bound"]  # every module as it was after the context
    assert plain["calls"]["asked"] == 0  # nothing rebound: sympy as it is
    # with the memo, every call sympy made without it is asked for, and most are answered from the memo
    assert memo["calls"]["asked"] == plain["calls"]["computed"] > 0
    assert memo["calls"]["computed"] < memo["calls"]["asked"] / 2
