"""An edit reaches exactly what depends on it (issue #12), measured against what the jobs really did.

The ground truth is the session's clean build run with GRAINBREAK_TRACE (tests/conftest.py): every
job recorded the grainbreak modules it had loaded when it ended and the config keys it read
(grainbreak.core.jobs).  On a built copy:

* for EVERY module under src/, appending a comment and running `snakemake -n` re-runs, because of
  that file, exactly the jobs that loaded it, and every other job it lists is only downstream of
  those (its reason is "input files updated by another job");
* for every top-level config section, and each parameter set, figure and study, an edit re-runs,
  because of its params, exactly the jobs that read it, the rest only downstream;
* editing parameter_sets.fig6_alpha1.5 to alpha = 1.7 and rebuilding: every artefact that reports
  that set shows the new value, none the old one (the case that was broken).
"""

from __future__ import annotations

import copy
import json
import os
import re
from pathlib import Path

import pytest
import yaml
from repo_copy import clone_build, snakemake

pytestmark = pytest.mark.slow

TARGETS = ("all", "crosscheck")


@pytest.fixture(scope="module")
def built(clean_build, tmp_path_factory):
    """A copy of the clean build, with the optional crosscheck target built too (traced)."""
    src, _ = clean_build
    work = clone_build(src, tmp_path_factory.mktemp("stale"))
    r = snakemake(work, "-j2", "crosscheck", env={"GRAINBREAK_TRACE": str(work / ".trace")})
    assert r.returncode == 0, r.output[-3000:]
    assert "Nothing to be done" in snakemake(work, "-j2", "-n", *TARGETS).output
    traces = {}
    for path in (work / ".trace").glob("*.json"):
        t = json.loads(path.read_text())
        traces[t["job"]] = t
    assert {"derive", "fig5", "manifest", "crosscheck_lammps", "sec3_data[fig=fig6]"} <= set(traces)
    return work, traces


def dry_run(work):
    """{job: [reasons]} of `snakemake -n` (job = rule[wildcard=value]...)."""
    r = snakemake(work, "-j2", "-n", *TARGETS)
    assert r.returncode == 0, r.output[-3000:]
    jobs = {}
    for block in re.split(r"\n(?=(?:local)?rule \w+:\n)", r.stdout + "\n" + r.stderr):
        m = re.match(r"(?:local)?rule (\w+):\n", block)
        if not m or m.group(1) in TARGETS:
            continue
        reason = re.search(r"^\s+reason: (.*)$", block, re.M)
        wc = re.search(r"^\s+wildcards: (.*)$", block, re.M)
        pairs = sorted(p.split("=", 1) for p in wc.group(1).split(", ")) if wc else []
        name = m.group(1) + "".join(f"[{k}={v}]" for k, v in pairs)
        jobs[name] = reason.group(1).split("; ") if reason else []
    return jobs


UPSTREAM = "Input files updated by another job"


def compare(jobs, cause, expected):
    """Mismatches between a dry run and the expected jobs: every expected job re-runs; a job re-runs for
    `cause` only if expected; every other job only because its inputs are rebuilt upstream.  (Snakemake
    names a job's params or code change only when nothing upstream triggers it already.)"""
    direct = {j for j, reasons in jobs.items() if any(r.startswith(cause) for r in reasons)}
    out = {}
    if expected - set(jobs):
        out["not_rerun"] = sorted(expected - set(jobs))
    if direct - expected:
        out["rerun_but_not_traced"] = sorted(direct - expected)
    other = {j: r for j, r in jobs.items() if j not in direct and any(not x.startswith(UPSTREAM) for x in r)}
    if other:
        out["other_reasons"] = other
    return out


def test_each_jobs_code_inputs_are_exactly_the_modules_it_ran(built):
    """The static side, job by job: the code inputs a rule lists (derived from its script's imports, and
    named by its one code input file) are exactly the grainbreak modules the job had loaded when it ended
    (its trace)."""
    work, traces = built
    r = snakemake(work, "-j2", "-n", "-F", *TARGETS)
    assert r.returncode == 0, r.output[-3000:]
    listed = {}
    for block in re.split(r"\n(?=(?:local)?rule \w+:\n)", r.stdout + "\n" + r.stderr):
        m = re.match(r"(?:local)?rule (\w+):\n", block)
        if not m or m.group(1) in TARGETS:
            continue
        inp = re.search(r"^\s+input: (.*)$", block, re.M)
        wc = re.search(r"^\s+wildcards: (.*)$", block, re.M)
        pairs = sorted(p.split("=", 1) for p in wc.group(1).split(", ")) if wc else []
        name = m.group(1) + "".join(f"[{k}={v}]" for k, v in pairs)
        files = []
        for f in inp.group(1).split(", ") if inp else []:
            if f.startswith(".snakemake/grainbreak/code_inputs/"):  # one file naming them (common.smk, code)
                files += json.loads((work / f).read_text())["files"]
            elif f.startswith("src/grainbreak/"):
                files.append(f)
        listed[name] = sorted(module_name(work, work / f) for f in files)
    assert set(listed) == set(traces), set(listed) ^ set(traces)
    wrong = {j: {"listed_not_run": sorted(set(listed[j]) - set(t["modules"])),
                 "run_not_listed": sorted(set(t["modules"]) - set(listed[j]))}
             for j, t in traces.items() if set(listed[j]) != set(t["modules"])}
    assert wrong == {}


def module_files(work):
    return sorted((work / "src" / "grainbreak").rglob("*.py"))


def module_name(work, path):
    parts = list(path.relative_to(work / "src").with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def test_every_module_edit_reruns_exactly_the_jobs_that_run_it(built):
    work, traces = built
    mismatches = {}
    for path in module_files(work):
        name, rel = module_name(work, path), str(path.relative_to(work))
        expected = {j for j, t in traces.items() if name in t["modules"]}
        text, st = path.read_bytes(), path.stat()
        try:
            path.write_bytes(text + b"\n# an edit\n")
            bad = compare(dry_run(work), "Updated input files", expected)
        finally:
            path.write_bytes(text)
            os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))
        if bad:
            mismatches[rel] = bad
    assert mismatches == {}
    assert "Nothing to be done" in snakemake(work, "-j2", "-n", *TARGETS).output


def _edits(cfg):
    """(what the edit touches, as the jobs record their reads; the edit on a config dict)."""
    def scale(*keys, by=1.01):
        def edit(c):
            node = c
            for k in keys[:-1]:
                node = node[k]
            node[keys[-1]] = node[keys[-1]] * by
        return edit

    def put(*keys, value):
        def edit(c):
            node = c
            for k in keys[:-1]:
                node = node[k]
            node[keys[-1]] = value(node[keys[-1]]) if callable(value) else value
        return edit

    out = [("paper_constants", scale("paper_constants", "R")),
           ("choices", put("choices", "mu_m", value=0.03)),
           ("solver.dmax_over_delta_b", put("solver", "dmax_over_delta_b", value=1.7)),
           ("sec3", put("sec3", "contacts_per_particle", value=6)),
           ("crosscheck", put("crosscheck", "checks", value=500)),
           ("figures.fig5", put("figures", "fig5", "delta_max_over_delta_b", value=1.3)),
           ("figures.fig6", put("figures", "fig6", "parameter_sets", value=lambda v: v[::-1])),
           ("figures.fig7", put("figures", "fig7", "parameter_sets", value=lambda v: v[::-1])),
           ("benchmarks.seed", put("benchmarks", "seed", value=1)),
           ("benchmarks.stress_test_n", put("benchmarks", "stress_test_n", value=1000)),
           ("benchmarks.throughput_n", put("benchmarks", "throughput_n", value=1000))]
    out += [(f"parameter_sets.{n}", scale("parameter_sets", n, "k2s")) for n in cfg["parameter_sets"]]
    out += [(f"studies.{n}", put("studies", n, "dmax_over_delta_b", value=1.7)) for n in cfg["studies"]]
    return out


def test_every_config_edit_reruns_exactly_the_jobs_that_read_it(built):
    work, traces = built
    path = work / "config" / "config.yaml"
    original = path.read_text()
    raw = yaml.safe_load(original)
    for section in ("solver", "sec3", "crosscheck", "benchmarks"):  # give each section its keys
        raw.setdefault(section, {})
    raw["benchmarks"].setdefault("seed", 0)
    raw["benchmarks"].setdefault("stress_test_n", 2000)
    raw["benchmarks"].setdefault("throughput_n", 1000000)
    raw["solver"].setdefault("dmax_over_delta_b", 1.6)
    raw["sec3"].setdefault("contacts_per_particle", 4)
    raw["crosscheck"].setdefault("checks", 400)
    for n in raw["studies"]:
        raw["studies"][n].setdefault("dmax_over_delta_b", 1.5)
    mismatches, tried = {}, []
    try:
        for read, edit in _edits(raw):
            cfg = copy.deepcopy(raw)
            edit(cfg)
            path.write_text(yaml.safe_dump(cfg, sort_keys=False))
            expected = {j for j, t in traces.items() if read in t["config_reads"]}
            bad = compare(dry_run(work), "Params have changed", expected)
            tried.append(read)
            if bad:
                mismatches[read] = bad
            assert expected, f"nothing reads {read}: the edit would test nothing"
    finally:
        path.write_text(original)
    assert mismatches == {}
    assert len(tried) >= 11 + len(raw["parameter_sets"]) + len(raw["studies"])


def test_an_edited_parameter_set_reaches_every_artefact_that_reports_it(built, tmp_path_factory):
    """The issue's case: fig6_alpha1.5 edited to alpha = 1.7 redraws Fig. 6 AND re-evaluates the claims,
    the impact and the report at alpha = 1.7; no artefact still reports alpha = 1.5."""
    from grainbreak.config.validate import load_config
    from grainbreak.generated.loader import load_module
    from grainbreak.model.parameters import resolve, resolve_choices
    from grainbreak.solve.closedform import evaluate

    src, _ = built
    work = clone_build(src, tmp_path_factory.mktemp("alpha17"))
    path = work / "config" / "config.yaml"
    text = path.read_text()
    assert "fig6_alpha1.5: {alpha: 1.5," in text
    path.write_text(text.replace("fig6_alpha1.5: {alpha: 1.5,", "fig6_alpha1.5: {alpha: 1.7,"))
    r = snakemake(work, "-j2")
    assert r.returncode == 0, r.output[-3000:]
    res = work / "results"
    claims = (res / "errata/claims.json").read_text()
    assert "alpha=1.7" in claims and "alpha=1.5" not in claims
    fig6 = json.loads((res / "data/fig6.json").read_text())["sets"]["fig6_alpha1.5"]
    assert fig6["alpha"] == pytest.approx(1.7)
    cfg = load_config(path)
    new = evaluate(load_module(res / "derivation/closed_form.py"), resolve(cfg, "fig6_alpha1.5"), resolve_choices(cfg))
    impact = json.loads((res / "errata/impact.json").read_text())["summary"]["derived"]["fig6_alpha1.5"]
    assert impact["Delta_b"] == new.Delta_b and impact["F_b"] == new.F_b
    old = json.loads((src / "results/errata/impact.json").read_text())["summary"]["derived"]["fig6_alpha1.5"]
    assert old["Delta_b"] != new.Delta_b
    errata = json.loads((res / "errata/errata.json").read_text())
    rows = [x for x in errata["routes"] if x["set"] == "fig6_alpha1.5" and "derived" in x["route"]]
    assert rows and rows[0]["Delta_b"] == pytest.approx(new.Delta_b, rel=1e-12)
    for rel in ("errata/claims.json", "errata/errata.json", "errata/errata.md", "errata/errata.html",
                "notebook/notebook.ipynb", "report.html"):
        body = (res / rel).read_text()
        assert "alpha=1.5" not in body and "α = 1.5" not in body, rel
