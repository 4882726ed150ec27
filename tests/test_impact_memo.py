"""The impact's memo (grainbreak.audit.impact_memo; the errata report's job writes impact.json):
its key holds exactly what the impact is computed from, so that a memoized impact.json is the one a
computation from nothing gives.  The claim behind the key -- the impact reads only IMPACT_FIELDS of an
entry -- is tested by computing it with every other field scrambled."""

from __future__ import annotations

import copy
import dataclasses
import json

import pytest

pytestmark = pytest.mark.slow


def _impacts(work, entries, cfg):
    from grainbreak.audit.entry import Entry
    from grainbreak.audit.impact import impacts
    from grainbreak.audit.parameters import parameter_entries
    from grainbreak.generated.loader import load_module
    from grainbreak.model.parameters import resolve_choices
    from grainbreak.paper.transcription import load_parameters, load_symbols

    es = [Entry(**e) for e in entries]
    pp = load_parameters(str(work / "paper"))
    extra = parameter_entries(pp, cfg)
    summary = impacts(es + extra, load_module(str(work / "results/derivation/closed_form.py")),
                      load_module(str(work / "results/paper/printed_closed_form.py")), cfg, resolve_choices(cfg),
                      pp, load_symbols(str(work / "paper")))
    return json.loads(json.dumps({"summary": summary, "impact": [(e.impact, e.changes_figure) for e in es + extra]}))


def _scrambled(entries):
    from grainbreak.audit.entry import Entry
    from grainbreak.audit.impact_memo import IMPACT_FIELDS

    out = copy.deepcopy(entries)
    for e in out:
        for f in dataclasses.fields(Entry):
            if f.name not in IMPACT_FIELDS:
                e[f.name] = [] if isinstance(e[f.name], list) else None if f.name == "max_rel_diff" else "scrambled"
    return out


def test_the_impact_reads_only_the_key_fields(clean_build, cfg):
    work, _ = clean_build
    entries = json.loads((work / "results/errata/checks.json").read_text())["entries"]
    assert (work / "results/paper/printed_closed_form.py").exists()
    assert _impacts(work, _scrambled(entries), cfg) == _impacts(work, entries, cfg)


def test_impact_keys_keep_notes_out_and_everything_else_in(clean_build, tmp_path):
    from grainbreak.audit.impact_memo import STATIC, impact_keys

    work, _ = clean_build
    entries = json.loads((work / "results/errata/checks.json").read_text())["entries"]
    f = tmp_path / "input.py"
    f.write_text("x = 1\n")
    keys = impact_keys(entries, {"model": f}, "{}")
    assert set(keys) == {STATIC} | {str(e["id"]) for e in entries}
    first = str(entries[0]["id"])

    def changed(other):
        return {k for k in keys.keys() | other.keys() if keys.get(k) != other.get(k)}

    noted = copy.deepcopy(entries)
    noted[0]["note"] += " (edited)"
    noted[1]["evidence"] = "other words"
    assert impact_keys(noted, {"model": f}, "{}") == keys
    # a field the impact reads: the key of that entry's equation changes, and no other
    restated = copy.deepcopy(entries)
    restated[0]["status"] = "typo" if restated[0]["status"] != "typo" else "consistent"
    assert changed(impact_keys(restated, {"model": f}, "{}")) == {first}
    recorrected = copy.deepcopy(entries)
    recorrected[-1]["corrected"] = "lhs = 1"
    assert changed(impact_keys(recorrected, {"model": f}, "{}")) == {str(entries[-1]["id"])}
    assert changed(impact_keys(entries[1:], {"model": f}, "{}")) == {first}
    # the config, a file's bytes, the code: every key
    assert changed(impact_keys(entries, {"model": f}, '{"choices": {}}')) == set(keys)
    moved = tmp_path / "elsewhere" / "input.py"
    moved.parent.mkdir()
    moved.write_text("x = 1\n")
    assert impact_keys(entries, {"model": moved}, "{}") == keys  # where the checkout is does not enter
    f.write_text("x = 2\n")
    assert changed(impact_keys(entries, {"model": f}, "{}")) == set(keys)


def test_each_equations_impact_reads_only_its_own_entries(clean_build, cfg):
    """The claim behind one key per equation: the impact of an equation's errata computed with only
    that equation's entries is the one computed with all of them."""
    work, _ = clean_build
    entries = json.loads((work / "results/errata/checks.json").read_text())["entries"]
    def by_item(es):
        return dict(zip(((e["id"], e["item"]) for e in es), _impacts(work, es, cfg)["impact"]))

    whole = by_item(entries)
    alone = {}
    for eq in dict.fromkeys(e["id"] for e in entries):
        alone.update(by_item([e for e in entries if e["id"] == eq]))
    assert len(whole) == len(entries) and alone == whole
    assert any(imp for imp, _ in whole.values())  # errata with an impact are among them


def test_impact_json_from_its_memo_parts_is_the_one_computed_from_nothing(clean_build, cfg, tmp_path):
    """impact.json assembled from memoized parts, after the memo held the parts of other entries (one
    equation's erratum restated), equals impact.json computed with no memo, which is the file the
    build wrote, byte for byte."""
    import types

    from grainbreak.audit.impact_memo import EQUATION, impact_json
    from grainbreak.core.jsonio import dumps
    from grainbreak.core.memo import Memo

    work, _ = clean_build
    checks = json.loads((work / "results/errata/checks.json").read_text())
    inputs = types.SimpleNamespace(parameters=str(work / "paper/parameters.yaml"),
                                   symbols=str(work / "paper/symbols.yaml"),
                                   derived=str(work / "results/derivation/closed_form.py"),
                                   printed=str(work / "results/paper/printed_closed_form.py"),
                                   model=str(work / "results/errata/model_entries.json"))
    fresh = impact_json(checks, inputs, cfg, "{}", None)
    memo = Memo(str(tmp_path / "memo"))
    other = copy.deepcopy(checks)
    typo = next(e for e in other["entries"] if e["status"] == "typo")
    typo["status"], typo["corrected"] = "consistent", None
    assert impact_json(other, inputs, cfg, "{}", memo) != fresh
    parts = set(memo.keys(EQUATION))
    assert impact_json(checks, inputs, cfg, "{}", memo) == fresh
    assert len(set(memo.keys(EQUATION)) - parts) == 1  # that one equation computed again, the rest re-used
    assert impact_json(checks, inputs, cfg, "{}", memo) == fresh
    assert dumps(fresh) == (work / "results/errata/impact.json").read_text()
