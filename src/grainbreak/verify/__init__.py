"""Verification: the 50-digit mpmath reference through the same equations, the stress test of the
float64 closed form over many decades, the work-precision benchmark, the LAMMPS cross-check, and the
calibration of the model from a measured curve."""

from ..core.lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "precision": ["reference_breakage", "DPS"],
    "stress_test": ["run", "summarize"],
    "stress_cases": ["sample", "edge_cases"],
    "benchmark": ["work_precision", "throughput", "fixed_step_order"],
    "fit": ["read_curve", "Problem"],
    "fit_stats": ["report", "identifiability"],
})
