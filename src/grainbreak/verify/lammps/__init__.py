"""The independent cross-check: the six-disc assembly in LAMMPS (a DEM engine we did not write)
against grainbreak's solver (docs/crosscheck.md)."""

from ...core.lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "errors": ["CrosscheckError", "CrosscheckUnavailable"],
    "engine": ["import_lammps", "lammps_version", "lammps_coefficients", "run_lammps"],
    "compare": ["SOLVER_OPTIONS", "dmax_for"],
    "runs": ["base_run", "repeats", "crosscheck"],
    "sets": ["merge", "merge_timing", "table_row"],
})
