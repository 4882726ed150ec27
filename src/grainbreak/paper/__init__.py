"""The transcription of the paper (files of paper/): the loader with its one-line errors, the units
of the symbols and dimensional analysis, and the printed closed forms as an equation set."""

from ..core.lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "files": ["validate_paper", "PRINTED_USED"],
    "transcription": ["load_symbols", "load_equations", "load_parameters", "equation_path"],
    "units": ["dims", "parse_unit"],
    "printed": ["USED", "build"],
})
