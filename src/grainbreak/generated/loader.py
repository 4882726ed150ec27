"""Import a generated numerical module from its path: once per process and file content.

Light on purpose (no sympy, nothing of the symbolic layer): this is what the jobs use, which get
the generated files as inputs; grainbreak.generated.cache makes and finds them for everyone else.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys

__all__ = ["load_module", "key_of"]

_LOADED = {}


def load_module(py_path, name=None):
    """Import a generated module from its path (our own generated code, not data); once per process
    and file content (path and sha256)."""
    with open(py_path, "rb") as fh:
        sha = hashlib.sha256(fh.read()).hexdigest()
    key = (os.path.abspath(py_path), sha)
    if key in _LOADED:
        return _LOADED[key]
    name = name or f"grainbreak_generated_{hashlib.sha256(repr(key).encode()).hexdigest()[:12]}"
    spec = importlib.util.spec_from_file_location(name, py_path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    _LOADED[key] = mod
    return mod


def key_of(py_path):
    """The INPUTS_KEY recorded in a generated file (None if absent or unreadable)."""
    try:
        with open(py_path) as fh:
            for line in fh:
                if line.startswith("INPUTS_KEY = "):
                    return line.split("=", 1)[1].split("#")[0].strip().strip("'\"")
    except OSError:
        return None
    return None
