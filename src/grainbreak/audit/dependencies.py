"""Which printed equations an item's reference is built from: declared once, here, without sympy.

Most references come from the derivation artefact or from the code (the contact laws, the
kinematics): editing a printed equation cannot change them.  The steps of the paper's own argument
are checked against other printed equations: (56) is (11) with Phi = N/(2 pi) and the integrals done,
(57) is (12) likewise.  `FROM_PRINTED` lists them; grainbreak.audit.references builds those
references from this table (and a builder sees only the equations it declares,
grainbreak.audit.context.Context.view), and grainbreak.audit.incremental keys each item's cached
entry on the transcription of the equations it reads.
"""

from __future__ import annotations

__all__ = ["FROM_PRINTED", "reads", "dependents"]

#: (equation, item) -> (equation, item) of the printed source, and the reference's description
FROM_PRINTED = {
    ("56", "sigma"): ("11", "sigma", "(11) with Phi = N/(2 pi), integrals done"),
    ("57", "mu"): ("12", "mu", "(12) with Phi = N/(2 pi), integrals done"),
}


def reads(eid, item) -> tuple:
    """The printed equations (ids) the reference of item (eid, item) is built from, besides the item
    itself; () for a reference from the derivation or the code."""
    src = FROM_PRINTED.get((eid, item))
    return (src[0],) if src else ()


def dependents(eid) -> list:
    """The items whose reference is built from the printed equation eid (checked again when
    eq<eid>.yaml changes, besides its own items)."""
    return sorted(k for k in FROM_PRINTED if eid in reads(*k))
