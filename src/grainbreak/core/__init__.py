"""The bottom layer: errors, paths, YAML/JSON/CSV input and output, the import closure of a module,
lazy re-exports.  Imports nothing else of grainbreak."""

from .lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "errors": ["GrainbreakError", "ConfigError", "TranscriptionError", "ParseError", "InputError",
               "NumericalError", "SolverError", "Unavailable", "report_line"],
    "yamlio": ["read_yaml"],
    "jsonio": ["write_json", "write_csv", "write_text", "dumps"],
    "imports": ["closure", "imports_of"],
    "paths": ["REPO", "PAPER_DIR", "CONFIG_FILE", "cache_dir"],
})
