"""The key of a generated module: a hash of the sources it is produced from -- the files of the
import closure of the code that makes it (grainbreak.core.imports) and, for the printed closed
forms, the transcription files they read.  Recorded in the generated file as INPUTS_KEY."""

from __future__ import annotations

import hashlib
import os

from ..core.imports import closure, module_file
from ..core.paths import REPO

__all__ = ["DERIVATION_CODE", "PRINTED_CODE", "inputs_key", "code_files", "derivation_inputs", "printed_inputs"]

#: the modules whose import closure produces each generated module
DERIVATION_CODE = ("grainbreak.symbolic.derivation", "grainbreak.symbolic.codegen")
PRINTED_CODE = ("grainbreak.paper.printed", "grainbreak.symbolic.codegen")


def inputs_key(paths) -> str:
    """The key of a list of files: sha256 over each file's base name and bytes, in the given order (20 hex digits)."""
    h = hashlib.sha256()
    for path in paths:
        h.update(os.path.basename(path).encode())
        with open(path, "rb") as fh:
            h.update(fh.read())
    return h.hexdigest()[:20]


def code_files(modules) -> list:
    """The source files of the import closure of `modules` (dotted names): absolute, sorted by their path
    in the repo."""
    files = closure([module_file(m) for m in modules])
    return sorted((os.path.abspath(f) for f in files), key=lambda f: os.path.relpath(f, REPO))


def derivation_inputs() -> list:
    """The source files the derivation artefact and its generated code are made from."""
    return code_files(DERIVATION_CODE)


def printed_inputs(paper_dir, used) -> list:
    """The source files and transcription files of the printed closed forms (used: the ids of the
    equations they read, grainbreak.paper.printed.USED)."""
    return (code_files(PRINTED_CODE) + [os.path.join(paper_dir, "symbols.yaml")]
            + [os.path.join(paper_dir, "equations", f"eq{int(e):02d}.yaml") for e in used])
