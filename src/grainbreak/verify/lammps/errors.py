"""The two ways the LAMMPS cross-check can fail: LAMMPS cannot be loaded (exit 4), or a run goes
wrong (exit 3); grainbreak.core.errors."""

from __future__ import annotations

from ...core.errors import NumericalError, Unavailable

__all__ = ["CrosscheckUnavailable", "CrosscheckError"]


class CrosscheckUnavailable(Unavailable):
    """LAMMPS (or the MPI library it links) cannot be loaded."""


class CrosscheckError(NumericalError):
    """The LAMMPS run went wrong (lost atoms, no breakage where the solver has one, ...)."""
