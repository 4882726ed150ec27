"""Which keys of config `crosscheck` each LAMMPS job reads (light: the workflow imports it when it
is parsed, to give each rule exactly these as its config params)."""

from __future__ import annotations

__all__ = ["BASE_SETTINGS", "REPEAT_SETTINGS"]

#: the crosscheck settings the base run reads (grainbreak.verify.lammps.runs.base_run)
BASE_SETTINGS = ("dmax_over_delta_b", "loading_steps", "checks", "relax_steps", "timestep_fraction",
                 "cundall_damping", "density", "solver_steps")
#: and those its repeats read besides (runs.repeats)
REPEAT_SETTINGS = ("rate_check", "scaling_factor")
