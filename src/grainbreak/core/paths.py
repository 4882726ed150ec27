"""Where things are: the checkout (for config/ and paper/), the per-user cache."""

from __future__ import annotations

import os

__all__ = ["PACKAGE", "REPO", "PAPER_DIR", "CONFIG_FILE", "SCHEMA_FILE", "cache_dir"]

PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPO = os.path.abspath(os.path.join(PACKAGE, "..", ".."))
PAPER_DIR = os.path.join(REPO, "paper")
CONFIG_FILE = os.path.join(REPO, "config", "config.yaml")
#: generated from grainbreak.config.schema (tests/test_config.py checks that it is up to date)
SCHEMA_FILE = os.path.join(REPO, "workflow", "schemas", "config.schema.yaml")


def cache_dir() -> str:
    """~/.cache/grainbreak (or $XDG_CACHE_HOME/grainbreak): generated code the CLI regenerates."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "grainbreak")
