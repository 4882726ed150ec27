"""Shared fixtures: the derivation artefact built into a temporary folder, so that no test depends
on a previous `snakemake` run (a clean checkout has no results/); and one clean pipeline build per
session (`clean_build`), shared by the pipeline, reliability and bad-input tests (each of which
works on a copy of it, or compares with it)."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # tests/repo_copy.py


@pytest.fixture(scope="session")
def derivation_json(tmp_path_factory):
    from grainbreak.symbolic import derivation

    d = tmp_path_factory.mktemp("derivation")
    path = d / "derivation.json"
    derivation.save(derivation.derive(), str(path), str(d / "derivation.tex"))
    return str(path)


@pytest.fixture(scope="session")
def clean_build(tmp_path_factory):
    """A copy of the repository and `snakemake -j2` run in it from nothing: (path, completed process).
    Read-only for the tests: copy it (repo_copy.clone_build) before changing anything.  Every job
    records what it read and ran (grainbreak.core.jobs, GRAINBREAK_TRACE) into <copy>/.trace/ (outside
    results/, so the manifest does not see it): the ground truth of the staleness tests."""
    from repo_copy import copy_repo, snakemake

    work = copy_repo(tmp_path_factory.mktemp("clean_build"))
    r = snakemake(work, "-j2", env={"GRAINBREAK_TRACE": str(work / ".trace")})
    assert r.returncode == 0, r.output[-5000:]
    return work, r


@pytest.fixture(scope="session")
def cfg():
    """config/config.yaml, validated, defaults filled in (grainbreak.config)."""
    from grainbreak.config.validate import load_config
    from grainbreak.core.paths import CONFIG_FILE

    return load_config(CONFIG_FILE)


@pytest.fixture(scope="session")
def f64_py(derivation_json):
    """The numpy module generated from the session's derivation artefact (a file path)."""
    from grainbreak.symbolic import codegen

    path = str(Path(derivation_json).with_name("closed_form.py"))
    codegen.generate(derivation_json, path, key="tests")
    return path


@pytest.fixture(scope="session")
def mp_py(derivation_json):
    """The mpmath module generated from the session's derivation artefact (a file path)."""
    from grainbreak.symbolic import codegen

    path = str(Path(derivation_json).with_name("closed_form_mp.py"))
    codegen.generate_mp(derivation_json, path, key="tests")
    return path
