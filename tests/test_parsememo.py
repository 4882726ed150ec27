"""grainbreak.core.parsememo: Snakemake's parse of an included rule file, memoized by content, gives what
Snakemake's own parse gives (the code, the rule count after it, the line map), whether it was stored or
not; an edited file, another rule count or a broken entry is parsed afresh; a workflow run through it
runs the rule file as it is now and reports a failing line where the file has it."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import snakemake.api  # noqa: F401  (snakemake.workflow imports it; loaded first, as Snakemake's command line does)
import snakemake.parser
import snakemake.workflow
from snakemake.sourcecache import infer_source_file

from grainbreak.core import parsememo
from grainbreak.core.memo import Memo
from grainbreak.core.slurm import no_cluster_env

REPO = Path(__file__).resolve().parents[1]
SRC = REPO / "src"
RULE_FILES = sorted((REPO / "workflow" / "rules").glob("*.smk"))


class _Sources:
    """The workflow's source cache as the parser uses it: open a local file."""

    def open(self, source, mode="r"):
        return open(source.get_path_or_uri(secret_free=True), mode)


class _Workflow:
    sourcecache = _Sources()


@pytest.fixture()
def memoized(tmp_path, monkeypatch):
    """snakemake.workflow.parse wrapped with a memo in tmp_path/memo (undone afterwards); the original."""
    monkeypatch.delenv(parsememo.ENV, raising=False)
    original = snakemake.workflow.parse
    undo = parsememo.memoize_parse(str(tmp_path / "memo"))
    assert undo is not None and snakemake.workflow.parse is not original
    yield snakemake.workflow.parse, original, Memo(str(tmp_path / "memo"))
    undo()
    assert snakemake.workflow.parse is original


def _parse(fn, path, rulecount=0, shell=None):
    linemap = {}
    code, count = fn(infer_source_file(str(path)), _Workflow(), linemap=linemap, rulecount=rulecount,
                     overwrite_shellcmd=shell)
    return code, count, linemap


def test_every_rule_file_parses_through_the_memo_as_snakemake_parses_it(memoized):
    parse, original, memo = memoized
    count = 0
    for path in RULE_FILES:
        want = _parse(original, path, rulecount=count)
        stored = _parse(parse, path, rulecount=count)  # a miss: parsed, then stored
        again = _parse(parse, path, rulecount=count)  # a hit: read from the memo
        assert stored == want and again == want, path.name
        assert want[2], f"{path.name}: an empty line map would not test the hit's line map"
        count = want[1]
    assert len(memo.keys(parsememo.KIND)) == len(RULE_FILES)


def test_an_edited_file_a_new_rule_count_or_a_broken_entry_is_parsed_afresh(memoized, tmp_path):
    parse, original, memo = memoized
    rules = tmp_path / "one.smk"
    rules.write_text('rule:\n    output:\n        "a.txt",\n    shell:\n        "touch {output}"\n')
    first = _parse(parse, rules)
    assert first == _parse(original, rules) and "touch {output}" in first[0]
    rules.write_text('rule:\n    output:\n        "a.txt",\n    shell:\n        "echo edited > {output}"\n')
    edited = _parse(parse, rules)
    assert edited == _parse(original, rules) and "echo edited" in edited[0] and "touch" not in edited[0]
    assert len(memo.keys(parsememo.KIND)) == 1  # the path's older entry is gone
    # the rule count: an unnamed rule is named by it, and the count after the file follows it
    later = _parse(parse, rules, rulecount=5)
    assert later == _parse(original, rules, rulecount=5) and later[1] == first[1] + 5 and later[0] != edited[0]
    # a shell override is part of the key too
    assert _parse(parse, rules, shell="true") == _parse(original, rules, shell="true")
    # a broken entry: parsed afresh, and stored whole again
    (path,) = (tmp_path / "memo" / parsememo.KIND).rglob("*.json")
    for broken in ("{not json", json.dumps({"code": 1, "rulecount": "x", "linemap": []}),
                   json.dumps({"code": "x = 1", "rulecount": 1, "linemap": {"one": 1}})):
        path.write_text(broken)
        assert _parse(parse, rules, shell="true") == _parse(original, rules, shell="true")
        assert json.loads(path.read_text())["code"] == _parse(original, rules, shell="true")[0]


def test_off_by_the_environment_or_when_installed_already(monkeypatch, tmp_path):
    original = snakemake.workflow.parse
    monkeypatch.setenv(parsememo.ENV, "0")
    assert parsememo.memoize_parse(str(tmp_path)) is None and snakemake.workflow.parse is original
    monkeypatch.delenv(parsememo.ENV)
    undo = parsememo.memoize_parse(str(tmp_path))
    try:
        assert parsememo.memoize_parse(str(tmp_path)) is None  # not wrapped twice
    finally:
        undo()
    assert snakemake.workflow.parse is original


SNAKEFILE = f"""
import sys
sys.path.insert(0, {str(SRC)!r})
from grainbreak.core.parsememo import memoize_parse
memoize_parse()


include: "rules.smk"


rule all:
    input:
        "out.txt",
"""


def _run(wf, *args, off=False):
    env = dict(os.environ)
    env.pop(parsememo.ENV, None)
    if off:
        env[parsememo.ENV] = "0"
    env.update(no_cluster_env(str(wf / ".cache"), env))
    return subprocess.run([sys.executable, "-m", "snakemake", "-j1", *args], cwd=wf, env=env,
                          capture_output=True, text=True, timeout=300)


def test_a_workflow_runs_its_rule_file_as_edited_and_names_the_failing_line(tmp_path):
    wf = tmp_path / "wf"
    wf.mkdir()
    (wf / "Snakefile").write_text(SNAKEFILE)
    rules = wf / "rules.smk"
    rules.write_text('rule out:\n    output:\n        "out.txt",\n    shell:\n        "echo first > {output}"\n')
    r = _run(wf)
    assert r.returncode == 0, r.stderr
    assert (wf / "out.txt").read_text() == "first\n"
    stored = list((wf / ".snakemake" / "grainbreak" / parsememo.KIND).rglob("*.json"))
    assert len(stored) == 1
    rules.write_text('rule out:\n    output:\n        "out.txt",\n    shell:\n        "echo second > {output}"\n')
    r = _run(wf, "--forceall")
    assert r.returncode == 0, r.stderr
    assert (wf / "out.txt").read_text() == "second\n"
    # a Python error on line 8 of the rule file: Snakemake names that line (the parse's line map), parsed
    # afresh, from the memo, and without the memo
    rules.write_text(rules.read_text() + "\n\nx = undefined_name\n")
    said = []
    for off in (False, False, True):
        r = _run(wf, "-n", off=off)
        assert r.returncode == 1
        said.append(r.stdout + r.stderr)
        assert "NameError" in said[-1] and 'rules.smk", line 8,' in said[-1], said[-1]
    assert said[0] == said[1] == said[2]
    assert len(list((wf / ".snakemake" / "grainbreak" / parsememo.KIND).rglob("*.json"))) == 1
