"""Shared fixtures: the derivation artefact built into a temporary folder, so that no test depends
on a previous `snakemake` run (a clean checkout has no results/)."""

import pytest


@pytest.fixture(scope="session")
def derivation_json(tmp_path_factory):
    from grainbreak import derivation

    d = tmp_path_factory.mktemp("derivation")
    path = d / "derivation.json"
    derivation.save(derivation.derive(), str(path), str(d / "derivation.tex"))
    return str(path)
