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

__all__ = ["MANIFEST", "OWN", "TIMINGS", "NOT_REPRODUCIBLE", "TIMING_FILES", "exception_reason", "sha256", "tree", "build",
           "write", "compare"]

MANIFEST = "manifest.json"

#: results/-relative path patterns -> (why the bytes differ between two clean builds, whether the
#: errata report links it among the timing files).  The one list of timing files.
TIMINGS = {
    "benchmarks/work_precision.json": ("timings (run time of each solver on this machine, throughput)", True),
    "benchmarks/work_precision.csv": ("timings (the rows of work_precision.json)", True),
    "benchmarks/work_precision.pdf": ("timings (run time on the x axis)", False),
    "benchmarks/work_precision.png": ("timings (run time on the x axis)", True),
    "benchmarks/stress_test_timing.json": ("timing (run time of the 50-digit reference)", True),
    "benchmarks/pipeline.json": ("timings of workflow/scripts/bench_pipeline.py (not a rule; only if it was run)",
                                 False),
    "crosscheck/lammps.json": ("wall times of LAMMPS and the solver, speed ratio (the optional target crosscheck; "
                               "the rest of the record is reproducible)", False),
    "benchmarks/rules/*": ("timings (each rule's Snakemake benchmark: file: wall time, memory, CPU of its job)",
                           False),
}
#: the manifest's own files: not listed (the manifest job's benchmark is written after it ran)
OWN = (MANIFEST, "benchmarks/rules/manifest.tsv")
NOT_REPRODUCIBLE = {pattern: why for pattern, (why, _) in TIMINGS.items()}
#: the timing files the errata report points to (results/-relative)
TIMING_FILES = tuple(pattern for pattern, (_, linked) in TIMINGS.items() if linked)


def exception_reason(rel: str):
    for pattern, why in NOT_REPRODUCIBLE.items():
        if fnmatch.fnmatchcase(rel, pattern):
            return why
    return None


def sha256(path: str) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def tree(results_dir: str) -> dict:
    """results/-relative path (with /) -> sha256, for every file under results_dir but the manifest's own."""
    out = {}
    for root, dirs, files in os.walk(results_dir):
        dirs.sort()
        for name in files:
            path = os.path.join(root, name)
            rel = os.path.relpath(path, results_dir).replace(os.sep, "/")
            if rel not in OWN:
                out[rel] = sha256(path)
    return dict(sorted(out.items()))


def build(results_dir: str) -> dict:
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
