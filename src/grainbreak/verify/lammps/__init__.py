"""The independent cross-check: the six-disc assembly in LAMMPS (a DEM engine we did not write)
against grainbreak's solver (docs/crosscheck.md)."""

from ...core.lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "engine": ["import_lammps", "lammps_version", "lammps_coefficients", "run_lammps", "CrosscheckError",
               "CrosscheckUnavailable"],
    "compare": ["crosscheck", "SOLVER_OPTIONS"],
})
