"""Lazy re-exports for the subpackages' public APIs (PEP 562).

A subpackage's `__init__.py` calls `exports(__name__, {"module": ["name", ...], ...})`: the names
are its public API (`__all__`), each imported from its module on first access.  Importing one
module of a subpackage therefore does not import its siblings, so a job (and the import closure
that `grainbreak.core.imports` derives for it) contains what it uses and nothing else.
"""

from __future__ import annotations

import importlib
import os
import sys

__all__ = ["exports"]


def exports(package: str, table: dict):
    """(__all__, __getattr__, __dir__) of `package` for the table {module: [name, ...]}: each name imported from
    its module on first access; ImportError if a name would shadow a submodule."""
    where = {name: mod for mod, names in table.items() for name in names}
    here = sys.modules[package].__path__[0]
    clash = [n for n in where if os.path.exists(os.path.join(here, n + ".py")) or os.path.isdir(os.path.join(here, n))]
    if clash:  # `from package import name` would give the attribute, not the submodule
        raise ImportError(f"{package}: exported names shadow submodules: {', '.join(clash)}")

    def __getattr__(name):
        if name in where:
            value = getattr(importlib.import_module(f"{package}.{where[name]}"), name)
            setattr(importlib.import_module(package), name, value)
            return value
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__():
        return sorted(where)

    return sorted(where), __getattr__, __dir__
