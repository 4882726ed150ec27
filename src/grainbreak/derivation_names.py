"""Names shared by the derivation and the sympy-free code (no sympy import here)."""

from .geometry import CONTACTS


def contact_stiffness_names():
    """Contact name -> (normal, shear) stiffness parameter in the elastic stage (Sec. 2.2)."""
    out = {}
    for c in CONTACTS:
        if c.kind == "lateral":
            out[c.name] = ("kL", None)
        elif c.kind == "bond":
            out[c.name] = ("k1n", "k1s")
        else:
            out[c.name] = ("k2n", "k2s")
    return out


#: The printed equations the printed closed form (Fig. 5 overlay) is built from.
PRINTED_USED = ("34", "35", "36", "37", "41", "43")
