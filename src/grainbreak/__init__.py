"""grainbreak: executable re-derivation of Liu, Liu, Chen & Fu (2015), CJGE 37(2):276-283.

Modules (one per concept): geometry, contact, parsing, derivation, codegen, params, closedform,
printed, units, eqcheck, claims, figures, report, cli.  See docs/glossary.md for the map from code
names to the paper's symbols and equation numbers.
"""

__version__ = "0.1.0"
