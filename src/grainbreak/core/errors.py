"""The one exception hierarchy of grainbreak.

Every error a user can cause or meet derives from `GrainbreakError`; its message is one line that
names the file or the flag, the key and what is allowed.  The command line (`grainbreak.cli`) and
the workflow (`workflow/rules/common.smk`) print `grainbreak: <kind>: <message>` on stderr and exit
with `exit_code`:

* 2, bad input (`ConfigError`, `TranscriptionError`, `InputError`): refused before anything runs;
* 3, numerical trouble (`NumericalError`: a singular system, a solver that does not converge, a
  LAMMPS run that goes wrong): reported as such, never as a silent NaN;
* 4, a missing optional engine (`Unavailable`: LAMMPS cannot be loaded).

Subclasses that stand for a bad value are also `ValueError`s, the numerical ones
`ArithmeticError`s, so that callers may catch either family.
"""

from __future__ import annotations

__all__ = ["GrainbreakError", "ConfigError", "TranscriptionError", "ParseError", "DimensionError",
           "InputError", "NumericalError", "SolverError", "Unavailable", "report_line"]


class GrainbreakError(Exception):
    """Base class: a one-line message, a kind for the prefix, an exit code."""

    kind = "error"
    exit_code = 2


class ConfigError(GrainbreakError, ValueError):
    """A configuration or parameter value outside what the model allows."""

    kind = "configuration error"


class TranscriptionError(GrainbreakError, ValueError):
    """A file of paper/ that does not parse or does not have the expected shape."""

    kind = "transcription error"


class ParseError(TranscriptionError):
    """A string that the restricted grammar of grainbreak.symbolic.parsing does not accept."""


class DimensionError(GrainbreakError, ValueError):
    """A sum of unlike quantities, or a function of a dimensioned argument (grainbreak.paper.units)."""

    kind = "dimension error"


class InputError(GrainbreakError, ValueError):
    """A bad command-line argument."""

    kind = "error"


class NumericalError(GrainbreakError, ArithmeticError):
    """Numerical trouble: a singular system, non-finite values, no convergence."""

    kind = "numerical trouble"
    exit_code = 3


class SolverError(NumericalError):
    """Non-convergence, singular tangent or non-finite iterate: step, contact(s) and reason."""

    def __init__(self, step, contact, reason, Delta=None):
        self.step, self.contact, self.reason, self.Delta = step, contact, reason, Delta
        where = f"step {step}" + (f" (Delta = {Delta:.6g} m)" if Delta is not None else "")
        super().__init__(f"{where}, contact {contact}: {reason}")


class Unavailable(GrainbreakError, RuntimeError):
    """An optional engine (LAMMPS) that cannot be loaded."""

    kind = "not available"
    exit_code = 4


def report_line(exc: GrainbreakError) -> str:
    """The one line printed for an error: `grainbreak: <kind>: <message>` (whitespace folded)."""
    return f"grainbreak: {exc.kind}: {' '.join(str(exc).split())}"
