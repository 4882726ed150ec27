"""The `grainbreak` command line (`grainbreak.cli:main`): breakage, curve, crosscheck, fit."""

from ..core.lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "commands": ["main", "build_parser", "QUICK"],
    "fit": ["cmd_fit"],
})
