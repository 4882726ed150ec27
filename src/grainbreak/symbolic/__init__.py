"""The symbolic layer (sympy): one symbol per name, the restricted parser, the derivation from the
geometry and the contact laws, and the code generation (numpy and mpmath) from its artefact."""

from ..core.lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "symbols": ["S", "POSITIVE"],
    "parsing": ["parse"],
    "derivation": ["Derivation", "derive", "save", "load"],
    "codegen": ["generate", "generate_mp", "GROUPS"],
})
