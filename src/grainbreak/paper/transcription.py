"""Load the transcription in paper/ with sympy: symbols, equations (1)-(57), parameters.

Every string goes through grainbreak.symbolic.parsing (no eval); the shape of the files is checked
by grainbreak.paper.files (which validates everything without sympy).  Errors name the file and the
item.
"""

from __future__ import annotations

from ..core.errors import TranscriptionError
from ..symbolic.parsing import parse
from .files import (EQUATIONS, PAPER_DIR, Equation, Item, equation_path, equation_paths, load_parameters,
                    load_symbols, read_equation, read_paper_yaml, validate_paper)

__all__ = ["TranscriptionError", "PAPER_DIR", "EQUATIONS", "Item", "Equation", "load_symbols", "load_equation",
           "load_equations", "equation_path", "load_parameters", "validate_paper", "read_paper_yaml"]


def load_equation(path, names) -> Equation:
    """One equation file with the sympy form of every formula (the printed forms evaluated)."""
    return read_equation(path, names, parse)


def load_equations(paper_dir=PAPER_DIR, ids=None) -> dict:
    """The equations of paper_dir (those of `ids`, else all) with their sympy forms: {id: Equation};
    TranscriptionError if an equation is transcribed twice."""
    names = set(load_symbols(paper_dir))
    out = {}
    for path in equation_paths(paper_dir, ids):
        eq = load_equation(path, names)
        if eq.id in out:
            raise TranscriptionError(f"{path}: equation ({eq.id}) transcribed twice")
        out[eq.id] = eq
    return out
