"""The one table of which stiffnesses each contact uses (Sec. 2.2 (1)-(4)): a bonded contact has
the k1 springs (13), (16) until breakage and the k2 springs (14), (15), (17) after; a contact with
disc 1 always has the k2 springs; a lateral contact has kL only (18).

Used by the derivation (as sympy symbols of these names), the closed form's contact states, both
solvers and the Sec. 3 homogenization.
"""

from __future__ import annotations

from .geometry import CONTACTS

__all__ = ["STIFFNESS", "stage", "stiffness_names", "contact_stiffness_names"]

#: (kind, stage) -> (normal, shear, moment) parameter names; None where the law has no such spring
STIFFNESS = {
    ("bond", "pre"): ("k1n", "k1s", "k1m"),
    ("bond", "post"): ("k2n", "k2s", "k2m"),
    ("base", "pre"): ("k2n", "k2s", "k2m"),
    ("base", "post"): ("k2n", "k2s", "k2m"),
    ("lateral", "pre"): ("kL", None, None),
    ("lateral", "post"): ("kL", None, None),
}


def stage(broken: bool) -> str:
    """'pre' while the bonds hold, 'post' after breakage."""
    return "post" if broken else "pre"


def stiffness_names(contact, stage_: str) -> tuple:
    """(kn, ks, km) parameter names of a geometry.Contact before ('pre') or after ('post') breakage."""
    return STIFFNESS[(contact.kind, stage_)]


def contact_stiffness_names(stage_: str = "pre") -> dict:
    """Contact name -> (normal, shear) stiffness parameter names (elastic stage by default)."""
    return {c.name: STIFFNESS[(c.kind, stage_)][:2] for c in CONTACTS}
