"""The generated numerical code (numpy and mpmath) of the derivation and of the printed closed
forms: one loader for the jobs' input files, one per-user cache for everyone else."""

from ..core.lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "loader": ["load_module"],
    "keys": ["inputs_key", "derivation_inputs", "printed_inputs"],
    "cache": ["derived_module", "mp_module", "printed_module"],
})
