"""Geometry of the six-disc assembly (Fig. 2) and its seven contacts.

Sign conventions (docs/conventions.md): x to the right, y up, rotations counter-clockwise positive.
Disc 3 is the *left* lower disc of the grain and disc 2 the right one: this is the only placement
for which the paper's printed kinematics (27)-(31) follow from (19)-(21) with n pointing from the
centre of disc b towards the contact, i.e. with the relative normal displacement (20) positive in
separation.  The prescribed displacement Delta is the signed y-displacement of disc 4's centre, so
Delta < 0 when disc 4 is pushed down (the algebra of (27)-(37) needs this reading).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

__all__ = ["SQRT3", "DISC_CENTRES", "Contact", "CONTACTS", "CONTACT_NAMES", "BONDS", "contact", "tangent"]

SQRT3 = 3 ** 0.5

#: Reference centres (a, b) meaning x = a R, y = b sqrt(3) R (Fig. 2, convention above): the
#: grain 2-3-4 is an equilateral triangle of side 2R, disc 1 sits below 2 and 3, the lateral
#: discs 5 and 6 at the height of 3 and 2 (Sec. 2.1).
DISC_CENTRES = {1: (0, -1), 2: (1, 0), 3: (-1, 0), 4: (0, 1), 5: (-3, 0), 6: (3, 0)}


@dataclass(frozen=True)
class Contact:
    """A contact a-b as the paper names it ((26): 4-3, 4-2, 3-2, 3-1, 2-1, 5-3, 6-2).

    kind: 'bond' (inside the grain 2-3-4: law (13),(16) before breakage, (14),(15),(17) after),
    'base' (with disc 1: always (14),(15),(17), Sec. 2.2 (4)), 'lateral' (discs 5, 6: law (18)).
    """

    a: int
    b: int
    kind: str

    @property
    def name(self) -> str:
        return f"{self.a}-{self.b}"

    def normal_parts(self):
        """n = (p, q sqrt(3)) with p, q integer halves: the exact unit normal of (19), from the centre
        of b towards the contact (the discs touch, so the centre gap is 2R).  The derivation builds
        its sympy normal from these; `normal()` is the float."""
        (xa, ya), (xb, yb) = DISC_CENTRES[self.a], DISC_CENTRES[self.b]
        return (Fraction(xa - xb, 2), Fraction(ya - yb, 2))

    def normal(self):
        """Unit vector n from the centre of b towards the contact point ((19)), as floats."""
        (xa, ya), (xb, yb) = DISC_CENTRES[self.a], DISC_CENTRES[self.b]
        return ((xa - xb) / 2, (ya - yb) * SQRT3 / 2)


CONTACTS = (
    Contact(4, 3, "bond"),
    Contact(4, 2, "bond"),
    Contact(3, 2, "bond"),
    Contact(3, 1, "base"),
    Contact(2, 1, "base"),
    Contact(5, 3, "lateral"),
    Contact(6, 2, "lateral"),
)

CONTACT_NAMES = tuple(c.name for c in CONTACTS)
#: indices of the bonded contacts (the grain 2-3-4) in CONTACTS
BONDS = tuple(i for i, c in enumerate(CONTACTS) if c.kind == "bond")


def contact(name: str) -> Contact:
    """The Contact named `name` (as in (26): '4-3', ...); KeyError naming the contacts otherwise."""
    for c in CONTACTS:
        if c.name == name:
            return c
    raise KeyError(f"no contact {name!r}; contacts are {', '.join(CONTACT_NAMES)}")


def tangent(n):
    """Contact tangent t = (n_y, -n_x): n turned clockwise, as Sec. 3's n=(-sin, cos), t=(cos, sin)."""
    return (n[1], -n[0])
