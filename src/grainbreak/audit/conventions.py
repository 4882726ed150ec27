"""The parts of the audit that are not one printed equation item: sign conventions, the scope of
the energy balance, the text around the equations (computed with sympy from the derivation; run by
the equation-check job)."""

from __future__ import annotations

import sympy as sp

from ..model import contact as cl
from ..model.geometry import CONTACTS
from ..symbolic.symbols import S
from .entry import make_entry

__all__ = ["extra_entries"]


def extra_entries(derived: dict) -> list:
    """Entries computed with sympy from the derivation (run by the equation-check job)."""
    out = []
    # energy-balance scope: what (38)/(40) leave out under the paper's own disc rotations
    theta, R = S("theta"), S("R")
    rot = {1: -theta, 2: 0, 3: theta, 4: -theta, 5: 0, 6: 0}
    missing = []
    for c in CONTACTS:
        if c.kind == "lateral":
            continue
        dw = cl.relative_rotation(rot[c.a], rot[c.b])
        shear = R * (rot[c.a] + rot[c.b])
        if c.name not in ("4-3", "3-1") and dw != 0:
            missing.append(f"moment spring of {c.name} (dw = {sp.sstr(dw)})")
        if shear != 0:
            missing.append(f"shear increment R(w_a + w_b) = {sp.sstr(shear)} at {c.name}")
    diff = sp.factor(sp.expand(derived["psi_after__all_contacts__spring"] - derived["psi_after__paper_38__spring"]))
    out.append(make_entry("40", "rotation_scope", "inconsistent",
                      "psi_after counts the rotational energy 4 k2m R^2 theta^2 of the contacts 4-3 and 3-1 only",
                      "with the rotations the text states (discs 4 and 1 clockwise, 3 counter-clockwise, 2 fixed) "
                      "the contact laws (17) and kinematics (19)-(22) also give: " + "; ".join(missing) +
                      f". The omitted energy is {sp.sstr(diff)}. Our choice key theta_b_energy selects "
                      "paper_38 (as printed) or all_contacts (the full kinematics)",
                      reference="derivation: psi_after__all_contacts__spring - psi_after__paper_38__spring",
                      corrected="psi_after with all seven contacts (choice theta_b_energy: all_contacts)"))
    out.append(make_entry("conventions", "Delta_sign", "ambiguous",
                      "Delta: the vertical displacement pushed down at the top of disc 4 (Sec. 2.4)",
                      "(27)-(37) follow from (19)-(21) only if Delta is the signed y-displacement of disc 4 "
                      "(Delta < 0 when pushed down): then (36) C_N = 2 k1n K1e Delta_b > 0 with K1e < 0. With "
                      "Delta read as the (positive) push, (36) and (37) need a minus sign. Sec. 3 reads Delta as "
                      "the push: (46) writes the distance of discs 1 and 4 as 2 sqrt(3) R - Delta. We derive with "
                      "the signed Delta and report magnitudes (Delta_b, F_b, F_after > 0)",
                      reference="grainbreak.geometry docstring; eqcheck of (27)-(37), (46)"))
    out.append(make_entry("conventions", "disc_placement", "ambiguous",
                      "Fig. 2 (not in the source text): which lower disc is 2 and which is 3",
                      "the printed (27)-(31) hold with (20)'s n (from b to the contact) only if disc 3 is the LEFT "
                      "lower disc (x = -R) and disc 2 the right one; Sec. 3 agrees: theta_{4-3n} = "
                      "-arcsin((R - u_1^3)/2R) is the angle for a disc 3 at x = -R. With disc 3 on the left, (44) "
                      "counts the outward (lateral) motion of disc 3 as a negative strain eps_1",
                      reference="eqcheck of (27)-(31), (51), (53)"))
    for eid, what in (("15", "mu^s F^n"), ("17", "mu^m R F^n")):
        out.append(make_entry(eid, "cap_sign", "ambiguous",
                          f"cap {what} with the branch condition written without absolute values",
                          "(20) makes (du)^n, hence F^n, positive in separation: a compressed contact has F^n < 0, so "
                          f"the printed cap {what} is negative. The law only makes sense as |F^s| <= mu^s max(-F^n, 0) "
                          "(resp. |M| <= mu^m R max(-F^n, 0)), which grainbreak.contact implements",
                          corrected=f"|.| <= {what.replace('F^n', 'max(-F^n, 0)')}",
                          reference="grainbreak.contact.capped_shear / capped_moment"))
    out.append(make_entry("37", "text_label", "typo",
                      "text after (37): \"(\\Delta u)_b^{(3-2)s} 为破碎时颗粒 4 和 3 接触点的切向位移\"",
                      "the equation uses the 4-3 contact; the label (3-2)s of the explanatory sentence should be (4-3)s",
                      corrected="(\\Delta u)_b^{(4-3)s}"))
    out.append(make_entry("39", "notation", "consistent",
                      "(39)-(42) write u_1, u_2 for the u, v of (23)-(35)",
                      "the identification u_1 = u, u_2 = v makes (39)-(42) agree with the derivation (see their entries)"))
    out.append(make_entry("47", "theta_notation", "ambiguous",
                      "Sec. 3 uses theta for the contact angle; (38)-(41) use theta for the breakage rotation",
                      "two meanings of one letter; the transcription names them theta_c and theta"))
    return out
