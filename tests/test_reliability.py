"""Reliability of the build (issue #8): byte-identical rebuilds and interrupted builds.

* Two clean builds (conftest `clean_build` and one more here, in another folder) give the same
  bytes for every file under results/ but the named timing files (grainbreak.manifest.NOT_REPRODUCIBLE),
  and results/manifest.json lists exactly that: every other file with its sha256, the timings flagged.
  The second build runs every job in a fresh process of its own (GRAINBREAK_JOB_SERVER=0), the first
  forks most of them from the job server (grainbreak.core.jobserver, tests/test_jobserver.py): the
  server changes no byte.
* A build killed with SIGKILL (the whole process group) at several points is refused as it is
  (stale lock; incomplete outputs named by Snakemake's incomplete-file tracking), and after
  `snakemake --unlock` + `snakemake -j2 --rerun-incomplete` it ends with the same artefacts as a
  clean build.

Both take a full build each (~30 s on 2 cores).
"""

from __future__ import annotations

import base64
import fnmatch
import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from repo_copy import copy_repo, env_for, snakemake, tree_hashes

from grainbreak.core import jobserver
from grainbreak.outputs import manifest

pytestmark = pytest.mark.slow


def reproducible(hashes: dict) -> dict:
    return {k: v for k, v in hashes.items() if manifest.exception_reason(k) is None}


@pytest.fixture(scope="module")
def second_build(tmp_path_factory):
    work = copy_repo(tmp_path_factory.mktemp("second_build"))
    r = snakemake(work, "-j2", env={jobserver.SWITCH_ENV: "0"})  # no job server (the first build has one)
    assert r.returncode == 0, r.output[-5000:]
    return work


def test_manifest_lists_every_file(clean_build):
    work, _ = clean_build
    results = work / "results"
    man = json.loads((results / "manifest.json").read_text())
    files = tree_hashes(results)
    for own in manifest.OWN:  # the manifest and the benchmark: file of its own job (written after it)
        files.pop(own)
    assert set(man["artefacts"]) | set(man["not_reproducible"]) == set(files)
    assert not set(man["artefacts"]) & set(man["not_reproducible"])
    for rel, entry in man["artefacts"].items():
        assert entry["sha256"] == files[rel], rel
        assert entry["bytes"] == (results / rel).stat().st_size
    for rel, entry in man["not_reproducible"].items():
        assert entry == {"reproducible": False, "why": manifest.exception_reason(rel)}
        assert "sha256" not in entry
    # the named exceptions (names or patterns: a * stands for a parameter set or a study) are the timing
    # files, and the build makes all of them but those of a script (pipeline.json), of the optional target
    # crosscheck (lammps_timing.json) and of Snakemake's report (made on request)
    optional = {"benchmarks/pipeline.json", "crosscheck/lammps_timing.json", "snakemake_report.*"}
    made = {pattern for pattern in manifest.NOT_REPRODUCIBLE
            if any(fnmatch.fnmatchcase(rel, pattern) for rel in man["not_reproducible"])}
    assert made == set(manifest.NOT_REPRODUCIBLE) - optional
    # the study jobs' usage records (time, memory): one per chunk and one per merge, timings
    assert {"benchmarks/studies/alpha_beta_map/chunk_0.json", "benchmarks/studies/alpha_beta_map/chunk_1.json",
            "benchmarks/studies/alpha_beta_map/merge.json"} <= set(man["not_reproducible"])
    # every rule has a benchmark: file
    rules = {r for r in man["not_reproducible"] if r.startswith("benchmarks/rules/")}
    assert {"benchmarks/rules/derive.tsv", "benchmarks/rules/check_equations.tsv", "benchmarks/rules/site.tsv"} <= rules
    # the report and the notebook show no timings (they live in their own files)
    for rel in ("errata/errata.json", "errata/errata.md", "errata/errata.html", "notebook/notebook.ipynb"):
        text = (results / rel).read_text()
        assert "time_s" not in text and "sets_per_s" not in text and "seconds_reference" not in text, rel
    assert str(work) not in (results / "notebook/notebook.ipynb").read_text()


def test_two_clean_builds_are_byte_identical(clean_build, second_build):
    first, _ = clean_build
    a, b = tree_hashes(first / "results"), tree_hashes(second_build / "results")
    assert set(a) == set(b), set(a) ^ set(b)
    differ = sorted(k for k in a if a[k] != b[k])
    unexpected = [k for k in differ if manifest.exception_reason(k) is None]
    assert not unexpected, f"not byte-identical across two clean builds: {unexpected}"
    same = [k for k in a if a[k] == b[k]]
    # the manifests themselves are byte-identical (the exceptions carry no hash)
    assert (first / "results/manifest.json").read_bytes() == (second_build / "results/manifest.json").read_bytes()
    ma = json.loads((first / "results/manifest.json").read_text())
    mb = json.loads((second_build / "results/manifest.json").read_text())
    assert manifest.compare(ma, mb) == {"differ": [], "only_first": [], "only_second": []}
    print(f"\nbyte-identity: {len(a)} files under results/; {len(same)} byte-identical across two clean builds "
          f"(manifest.json included); {len(differ)} differ, all named exceptions: {differ}; "
          f"exceptions listed: {sorted(ma['not_reproducible'])}")


# --- interrupted builds ------------------------------------------------------------------------

#: where to kill: the start of a job of this rule (None: the first job; "@path": the moment that output
#: exists, while its job still runs -- outputs are written atomically, so only a job that is killed after
#: writing one of several outputs leaves one on disk; "file:PATH": when this run writes PATH), then a delay.
KILL_POINTS = [
    (None, 0.3),               # just after the first job started
    ("@results/derivation/derivation.json", 0.0),  # inside the derivation, its first output just written
    ("check_equations", 1.5),  # several jobs at once (2 cores): check, studies, references
    ("stress_test", 1.0),      # the 50-digit references (one process at the default size, a pool above 5000 sets)
    # a job with a Jupyter kernel: 1.0 s in, while it runs (the job takes 1.5-2.2 s here; at 1.5 s a quick
    # one had ended, and the next point, which needs the notebook to run again, was never reached)
    ("notebook", 1.0),
    # a job between two of its outputs: the notebook written, its HTML not yet (jobs end without
    # tearing the interpreter down, so a kill rarely finds written outputs of an unfinished job by chance)
    ("file:results/notebook/notebook.ipynb", 0.0),
    ("manifest", 0.0),         # the last job
]


class Run:
    """`snakemake ARGS` in its own process group, its output collected line by line."""

    def __init__(self, cwd: Path, *args):
        self.t0_ns = time.time_ns()
        self.lines: list[str] = []
        self.cwd = cwd
        self.proc = subprocess.Popen([sys.executable, "-m", "snakemake", *args], cwd=cwd, env=env_for(cwd),
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     start_new_session=True)
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()
        self.t0 = time.monotonic()

    def _read(self):
        for line in self.proc.stdout:
            self.lines.append(line)

    def started(self, rule) -> bool:
        """A job of `rule` has started (`file:PATH`: the file PATH exists in the copy)."""
        if rule.startswith("file:"):  # written by this run
            path = self.cwd / rule[5:]
            return path.exists() and path.stat().st_mtime_ns >= self.t0_ns
        return any(line.strip() in (f"rule {rule}:", f"localrule {rule}:") for line in list(self.lines))

    def kill_at(self, rule, delay, timeout=600.0) -> bool:
        """SIGKILL the process group `delay` s after a job of `rule` started (or after the start).
        False if the build ended first.  rule None: `delay` s after the first job started (a fixed time
        after the start would depend on the machine's load: killed before the build takes its lock,
        nothing is left to refuse)."""
        while rule is None and not any(re.match(r"\s*(?:local)?rule \w+:", line) for line in list(self.lines)):
            if self.proc.poll() is not None or time.monotonic() - self.t0 > timeout:
                return False
            time.sleep(0.02)
        while rule is not None and rule.startswith("@") and not (self.cwd / rule[1:]).exists():
            if self.proc.poll() is not None or time.monotonic() - self.t0 > timeout:
                return False
            time.sleep(0.005)
        while rule is not None and not rule.startswith("@") and not self.started(rule):
            if self.proc.poll() is not None or time.monotonic() - self.t0 > timeout:
                return False
            time.sleep(0.05)
        # the start: counted from when the build holds its lock (a loaded machine can take more than
        # the delay just to import Snakemake; killed before locking, nothing is left to refuse)
        while rule is None and not any((self.cwd / ".snakemake" / "locks").glob("*")):
            if self.proc.poll() is not None or time.monotonic() - self.t0 > timeout:
                return False
            time.sleep(0.02)
        end = time.monotonic() + delay
        while time.monotonic() < end:
            if self.proc.poll() is not None:
                return False
            time.sleep(0.02)
        if self.proc.poll() is not None:
            return False
        os.killpg(self.proc.pid, signal.SIGKILL)
        self.proc.wait()
        self.reader.join(5)
        return True

    def finish(self, timeout=900.0) -> int:
        rc = self.proc.wait(timeout)
        self.reader.join(5)
        return rc

    @property
    def output(self):
        return "".join(self.lines)


def incomplete(work: Path) -> list[str]:
    d = work / ".snakemake" / "incomplete"
    if not d.is_dir():
        return []
    names = []
    for p in d.iterdir():
        try:
            names.append(base64.b64decode(p.name.encode()).decode())
        except ValueError:
            pass
    return sorted(n for n in names if n.startswith("results/"))


def test_killed_build_is_refused_then_recovers_to_a_clean_build(clean_build, tmp_path):
    work = copy_repo(tmp_path / "repo")
    tried, interrupted_jobs, refused_incomplete = [], [], 0
    run = Run(work, "-j2")
    for rule, delay in KILL_POINTS:
        assert run.kill_at(rule, delay), f"the build ended before the kill point {rule} + {delay} s"
        tried.append(f"{rule or 'start'}+{delay}s")
        # outputs of the jobs the kill interrupted that exist on disk (half-written, or written but
        # not yet checked by Snakemake); a missing output needs no protection, it is rebuilt anyway
        half = [f for f in incomplete(work) if (work / f).exists()]
        interrupted_jobs.append(incomplete(work))
        before = tree_hashes(work / "results") if (work / "results").exists() else {}
        # as it is, the interrupted build is refused: Snakemake names the incomplete outputs, or else
        # finds the lock of the killed process
        plain = snakemake(work, "-j2")
        assert plain.returncode != 0, plain.output[-3000:]
        assert ("IncompleteFilesException" if half else "LockException") in plain.output, plain.output[-3000:]
        assert (tree_hashes(work / "results") if (work / "results").exists() else {}) == before
        assert snakemake(work, "--unlock").returncode == 0
        # unlocked, a half-written output is never taken as done: Snakemake names it and stops
        dry = snakemake(work, "-j2", "-n")
        if half:
            assert dry.returncode != 0 and "IncompleteFilesException" in dry.output, dry.output[-3000:]
            for f in half:
                assert f in dry.output
            refused_incomplete += 1
        else:
            assert dry.returncode == 0, dry.output[-3000:]
        assert (tree_hashes(work / "results") if (work / "results").exists() else {}) == before
        run = Run(work, "-j2", "--rerun-incomplete")
    assert run.finish() == 0, run.output[-5000:]
    assert "Nothing to be done" in snakemake(work, "-j2", "-n").output

    clean, _ = clean_build
    got, want = tree_hashes(work / "results"), tree_hashes(clean / "results")
    assert set(got) == set(want), set(got) ^ set(want)
    assert reproducible(got) == reproducible(want)
    assert (work / "results/manifest.json").read_bytes() == (clean / "results/manifest.json").read_bytes()
    assert sum(1 for h in interrupted_jobs if h) >= 3, interrupted_jobs  # most kills caught a job mid-way
    assert refused_incomplete >= 1, interrupted_jobs
    print(f"\nkill points: {len(tried)} tried ({', '.join(tried)}), {len(tried)} recovered (final results/ = clean "
          f"build: {len(reproducible(got))} artefacts byte-identical, manifest identical); incomplete outputs "
          f"refused after {refused_incomplete} of them: {interrupted_jobs}")


def test_a_temporary_file_left_by_a_killed_writer_goes_when_its_job_runs_again(clean_build, tmp_path):
    """A SIGKILL between write_text's writing and its move into place leaves PATH.PID.tmp next to the
    output (seen once in the kill test above: results/derivation/derivation.tex.5632.tmp after the
    recovery). Snakemake removes the outputs of a job it runs again, not that file; the job removes it
    (grainbreak.core.jobs.remove_leftovers), so the results and the manifest are the clean build's."""
    from repo_copy import clone_build

    clean, _ = clean_build
    work = clone_build(clean, tmp_path / "built")
    left = work / "results" / "manifest.json.5632.tmp"
    left.write_text("{half")
    r = snakemake(work, "-j2", "-R", "manifest")
    assert r.returncode == 0, r.output[-3000:]
    assert not left.exists()
    assert reproducible(tree_hashes(work / "results")) == reproducible(tree_hashes(clean / "results"))
    assert (work / "results/manifest.json").read_bytes() == (clean / "results/manifest.json").read_bytes()


def test_leftover_temporaries_are_write_texts_names_of_that_output_only(tmp_path):
    from grainbreak.core import jobs, jsonio

    out = tmp_path / "fig.json"
    names = ["fig.json.12.tmp", "fig.json.7.tmp", "fig.json.x.tmp", "fig.json.12.tmp.bak", "fig.json2.3.tmp",
             "other.json.12.tmp", "fig.json.tmp"]
    for n in names:
        (tmp_path / n).write_text("")
    assert jsonio.leftover_temporaries(out) == [str(tmp_path / "fig.json.12.tmp"), str(tmp_path / "fig.json.7.tmp")]
    assert jsonio.temporary_path(out) == f"{out}.{os.getpid()}.tmp"  # the name write_text uses
    assert jobs.remove_leftovers([out, tmp_path / "missing" / "x.json"]) == [str(tmp_path / "fig.json.12.tmp"),
                                                                              str(tmp_path / "fig.json.7.tmp")]
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(set(names) - {"fig.json.12.tmp", "fig.json.7.tmp"})


# --- a changed parameter ------------------------------------------------------------------------

MODEL_JOBS = {"fig5_data", "sec3_data", "check_claims", "errata_report", "model_entries", "work_precision",
              "study_chunk", "study_merge", "stress_test"}  # the stress test reads the paper's constants for its sample
NOT_MODEL_JOBS = {"derive", "codegen", "printed_closed_form", "check_equations"}


def planned_jobs(output: str) -> set[str]:
    import re

    return set(re.findall(r"^\s*(?:local)?rule (\w+):\s*$", output, re.M)) - {"all"}


@pytest.mark.parametrize("edit, runs, stays", [
    (("paper_constants:", "mu_s: 0.7", "mu_s: 0.6"), MODEL_JOBS, NOT_MODEL_JOBS),
    (("choices:", "mu_m: 0.02", "mu_m: 0.55"), MODEL_JOBS, NOT_MODEL_JOBS),
    (("benchmarks:", "seed: 0", "seed: 1"), {"stress_test"},
     {"derive", "codegen", "fig5_data", "sec3_data", "check_claims", "check_equations", "study_merge", "work_precision"}),
], ids=["paper-constant", "choice", "benchmark-seed"])
def test_a_changed_parameter_reruns_the_jobs_that_read_it(clean_build, tmp_path, edit, runs, stays):
    """Each rule passes its script exactly the config it reads as a `params:` entry (job_config in
    workflow/rules/common.smk), so that an edit re-runs exactly those jobs (all of them, every section:
    tests/test_staleness.py)."""
    from repo_copy import clone_build

    work = clone_build(clean_build[0], tmp_path / "repo")
    path = work / "config/config.yaml"
    _, old, new = edit
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))
    dry = snakemake(work, "-j2", "-n")
    assert dry.returncode == 0, dry.output[-3000:]
    jobs = planned_jobs(dry.output)
    assert runs <= jobs, (runs - jobs, dry.output[-3000:])
    assert not stays & jobs, stays & jobs
    assert "manifest" in jobs
