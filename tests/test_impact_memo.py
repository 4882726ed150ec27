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


def test_impact_key_keeps_notes_out_and_everything_else_in(clean_build, tmp_path):
    from grainbreak.audit.impact_memo import impact_key

    work, _ = clean_build
    entries = json.loads((work / "results/errata/checks.json").read_text())["entries"]
    f = tmp_path / "input.py"
    f.write_text("x = 1\n")
    key = impact_key(entries, {"model": f}, "{}")
    noted = copy.deepcopy(entries)
    noted[0]["note"] += " (edited)"
    noted[1]["evidence"] = "other words"
    assert impact_key(noted, {"model": f}, "{}") == key
    restated = copy.deepcopy(entries)
    restated[0]["status"] = "typo" if restated[0]["status"] != "typo" else "consistent"
    assert impact_key(restated, {"model": f}, "{}") != key
    recorrected = copy.deepcopy(entries)
    recorrected[0]["corrected"] = "lhs = 1"
    assert impact_key(recorrected, {"model": f}, "{}") != key
    assert impact_key(entries[1:], {"model": f}, "{}") != key
    assert impact_key(entries, {"model": f}, '{"choices": {}}') != key
    moved = tmp_path / "elsewhere" / "input.py"
    moved.parent.mkdir()
    moved.write_text("x = 1\n")
    assert impact_key(entries, {"model": moved}, "{}") == key  # where the checkout is does not enter
    f.write_text("x = 2\n")
    assert impact_key(entries, {"model": f}, "{}") != key
