"""results/manifest.json: every file of the build with its sha256, and the named exceptions.

Everything under results/ is meant to come out byte for byte the same from two clean builds of the
same sources, except the timings: those are listed by name in NOT_REPRODUCIBLE, with the reason, and
appear in the manifest flagged (`"reproducible": false`) and without a hash, so that the manifest
itself is byte-reproducible too.  `compare()` tells two manifests (or two results/ trees) apart.
"""

from __future__ import annotations

import fnmatch
import hashlib
import os

from ..core.jsonio import write_json

__all__ = ["MANIFEST", "OWN", "TIMINGS", "NOT_REPRODUCIBLE", "TIMING_FILES", "NOT_ARTEFACTS", "exception_reason", "sha256", "tree", "build",
           "write", "compare"]

MANIFEST = "manifest.json"

#: results/-relative path patterns (fnmatch: a * stands for a parameter set's name) -> (why the bytes
#: differ between two clean builds, whether the errata report links it among the timing files; a
#: pattern with a * is never linked).  The one list of timing files.
TIMINGS = {
    "benchmarks/work_precision.json": ("timings (run time of each solver on this machine, throughput)", True),
    "benchmarks/work_precision.csv": ("timings (the rows of work_precision.json)", True),
    "benchmarks/work_precision.pdf": ("timings (run time on the x axis)", False),
    "benchmarks/work_precision.png": ("timings (run time on the x axis)", True),
    "benchmarks/stress_test_timing.json": ("timing (run time of the 50-digit reference)", True),
    "benchmarks/studies/*": ("timings (wall/CPU time, memory of each study chunk and merge job; the scale example "
                             "report)", False),
    "benchmarks/pipeline.json": ("timings of workflow/scripts/bench_pipeline.py (not a rule; only if it was run)",
                                 False),
    "dem/timing/*.json": ("wall times of our DEM (LAMMPS) base run and of the solver on the same push, speed "
                          "ratios (the run itself, results/dem/<set>.json, is reproducible)", False),
    "crosscheck/lammps_timing.json": ("wall times of every set's DEM base run (the optional target crosscheck; "
                                      "its record, crosscheck/lammps.json, is reproducible)", False),
    "snakemake_report.*": ("Snakemake's own report, made on request (snakemake --report): job start and end times",
                           False),
    "benchmarks/rules/*": ("timings (each rule's Snakemake benchmark: file: wall time, memory, CPU of its job)",
                           False),
}
#: the manifest's own files: not listed (the manifest job's benchmark is written after it ran)
OWN = (MANIFEST, "benchmarks/rules/manifest.tsv")
NOT_REPRODUCIBLE = {pattern: why for pattern, (why, _) in TIMINGS.items()}
#: the timing files the errata report points to (results/-relative)
TIMING_FILES = tuple(pattern for pattern, (_, linked) in TIMINGS.items() if linked)


#: results/ subfolders that are not artefacts of the build and never enter the manifest: made after it,
#: on request (tests/browser.py, tests/test_browser.py: screenshots of the pages in headless Chromium).
NOT_ARTEFACTS = ("screenshots",)


def exception_reason(rel: str):
    """Why the results/-relative file `rel` is not byte-reproducible (NOT_REPRODUCIBLE), or None if it is."""
    for pattern, why in NOT_REPRODUCIBLE.items():
        if fnmatch.fnmatchcase(rel, pattern):
            return why
    return None


def sha256(path: str) -> str:
    """sha256 (hex) of a file, read in blocks of 1 MiB."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def tree(results_dir: str) -> dict:
    """results/-relative path (with /) -> sha256, for every file under results_dir but the manifest's own
    and the NOT_ARTEFACTS folders."""
    out = {}
    for root, dirs, files in os.walk(results_dir):
        if root == results_dir:  # os.walk yields the top folder first, as given
            dirs[:] = [d for d in dirs if d not in NOT_ARTEFACTS]
        dirs.sort()
        for name in files:
            path = os.path.join(root, name)
            rel = os.path.relpath(path, results_dir).replace(os.sep, "/")
            if rel not in OWN:
                out[rel] = sha256(path)
    return dict(sorted(out.items()))


def build(results_dir: str) -> dict:
    """The manifest of results_dir: every artefact with its sha256 and size, the named exceptions without a hash."""
    artefacts, exceptions = {}, {}
    for rel, digest in tree(results_dir).items():
        why = exception_reason(rel)
        if why is None:
            artefacts[rel] = {"sha256": digest, "bytes": os.path.getsize(os.path.join(results_dir, rel))}
        else:
            exceptions[rel] = {"reproducible": False, "why": why}
    return {
        "about": "Every file under results/ but this one. 'artefacts': byte-reproducible (two clean builds of the "
                 "same sources give these sha256); 'not_reproducible': the named exceptions (timings), no hash.",
        "algorithm": "sha256",
        "artefacts": artefacts,
        "not_reproducible": exceptions,
    }


def write(results_dir: str, path: str | None = None) -> dict:
    """The manifest of results_dir, written to `path` (default: results_dir/manifest.json) and returned."""
    man = build(results_dir)
    write_json(path or os.path.join(results_dir, MANIFEST), man)
    return man


def compare(a: dict, b: dict) -> dict:
    """Two manifests: the artefacts whose hash differs, and those only one of them has."""
    aa, bb = a["artefacts"], b["artefacts"]
    return {
        "differ": sorted(k for k in aa.keys() & bb.keys() if aa[k]["sha256"] != bb[k]["sha256"]),
        "only_first": sorted(aa.keys() - bb.keys()),
        "only_second": sorted(bb.keys() - aa.keys()),
    }
