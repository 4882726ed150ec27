"""The parts of the audit that are not one printed equation item: sign conventions, the scope of
the energy balance, the text around the equations, the Sec. 4 parameters -- and the impact of
every erratum on the results a reader cares about.
"""

from __future__ import annotations

import math

from .eqcheck import Entry

SETS = {"fig5": (3.0, 2.0, 5.25e5), "fig6_alpha1.5": (1.5, 2.0, 5.25e4), "fig6_alpha3": (3.0, 2.0, 5.25e4),
        "fig7_beta0.6": (3.0, 0.6, 5.25e4), "fig7_beta2": (3.0, 2.0, 5.25e4)}
QUANTITIES = ("Delta_b", "F_b", "F_after", "drop", "theta_b")


def _entry(id, item, status, printed, evidence, corrected=None, reference="", note="", **kw):
    return Entry(id=id, item=item, status=status, printed=printed, printed_latex="", corrected=corrected,
                 corrected_latex=None, evidence=evidence, reference=reference, method=kw.pop("method", ["analysis"]),
                 dimension=kw.pop("dimension", ""), max_rel_diff=None, assumptions=kw.pop("assumptions", []),
                 transcription_notes=[], note=note, **kw)


# ----------------------------------------------------------------- symbolic extra entries
def extra_entries(derived: dict) -> list:
    """Entries computed with sympy from the derivation (run by the equation-check job)."""
    import sympy as sp

    from . import contact as cl
    from .geometry import CONTACTS
    from .symbols import S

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
    out.append(_entry("40", "rotation_scope", "inconsistent",
                      "psi_after counts the rotational energy 4 k2m R^2 theta^2 of the contacts 4-3 and 3-1 only",
                      "with the rotations the text states (discs 4 and 1 clockwise, 3 counter-clockwise, 2 fixed) "
                      "the contact laws (17) and kinematics (19)-(22) also give: " + "; ".join(missing) +
                      f". The omitted energy is {sp.sstr(diff)}. Our choice key theta_b_energy selects "
                      "paper_38 (as printed) or all_contacts (the full kinematics)",
                      reference="derivation: psi_after__all_contacts__spring - psi_after__paper_38__spring",
                      corrected="psi_after with all seven contacts (choice theta_b_energy: all_contacts)"))
    out.append(_entry("conventions", "Delta_sign", "ambiguous",
                      "Delta: the vertical displacement pushed down at the top of disc 4 (Sec. 2.4)",
                      "(27)-(37) follow from (19)-(21) only if Delta is the signed y-displacement of disc 4 "
                      "(Delta < 0 when pushed down): then (36) C_N = 2 k1n K1e Delta_b > 0 with K1e < 0. With "
                      "Delta read as the (positive) push, (36) and (37) need a minus sign. Sec. 3 reads Delta as "
                      "the push: (46) writes the distance of discs 1 and 4 as 2 sqrt(3) R - Delta. We derive with "
                      "the signed Delta and report magnitudes (Delta_b, F_b, F_after > 0)",
                      reference="grainbreak.geometry docstring; eqcheck of (27)-(37), (46)"))
    out.append(_entry("conventions", "disc_placement", "ambiguous",
                      "Fig. 2 (not in the source text): which lower disc is 2 and which is 3",
                      "the printed (27)-(31) hold with (20)'s n (from b to the contact) only if disc 3 is the LEFT "
                      "lower disc (x = -R) and disc 2 the right one; Sec. 3 agrees: theta_{4-3n} = "
                      "-arcsin((R - u_1^3)/2R) is the angle for a disc 3 at x = -R. With disc 3 on the left, (44) "
                      "counts the outward (lateral) motion of disc 3 as a negative strain eps_1",
                      reference="eqcheck of (27)-(31), (51), (53)"))
    for eid, what in (("15", "mu^s F^n"), ("17", "mu^m R F^n")):
        out.append(_entry(eid, "cap_sign", "ambiguous",
                          f"cap {what} with the branch condition written without absolute values",
                          "(20) makes (du)^n, hence F^n, positive in separation: a compressed contact has F^n < 0, so "
                          f"the printed cap {what} is negative. The law only makes sense as |F^s| <= mu^s max(-F^n, 0) "
                          "(resp. |M| <= mu^m R max(-F^n, 0)), which grainbreak.contact implements",
                          corrected=f"|.| <= {what.replace('F^n', 'max(-F^n, 0)')}",
                          reference="grainbreak.contact.capped_shear / capped_moment"))
    out.append(_entry("37", "text_label", "typo",
                      "text after (37): \"(\\Delta u)_b^{(3-2)s} 为破碎时颗粒 4 和 3 接触点的切向位移\"",
                      "the equation uses the 4-3 contact; the label (3-2)s of the explanatory sentence should be (4-3)s",
                      corrected="(\\Delta u)_b^{(4-3)s}"))
    out.append(_entry("39", "notation", "consistent",
                      "(39)-(42) write u_1, u_2 for the u, v of (23)-(35)",
                      "the identification u_1 = u, u_2 = v makes (39)-(42) agree with the derivation (see their entries)"))
    out.append(_entry("47", "theta_notation", "ambiguous",
                      "Sec. 3 uses theta for the contact angle; (38)-(41) use theta for the breakage rotation",
                      "two meanings of one letter; the transcription names them theta_c and theta"))
    return out


# -------------------------------------------------------------------------- parameters
def parameter_entries(printed_params: dict, config: dict) -> list:
    ch = config["choices"]
    pc = config["paper_constants"]
    listed = printed_params["listed_parameters"]
    printed = printed_params["printed"]
    values = {}
    for row in printed:
        values.setdefault(row["symbol"], []).append(row)
    out = []
    for sym in listed:
        rows = [r for r in values.get(sym, []) if "value" in r]
        rel = [r for r in values.get(sym, []) if "relation" in r]
        if sym == "mu_m":
            vals = ", ".join(f"{r['value']:g}" for r in rows)
            out.append(_entry("params", "mu_m", "duplicate", f"mu^m = {vals} (printed twice in one sentence)",
                              f"we choose mu_m = {ch['mu_m']:g} (choices.mu_m); it enters only the moment cap of (17) "
                              "after breakage. The impact entry shows what the other value changes",
                              corrected=f"mu^m = {ch['mu_m']:g} (our choice)"))
        elif sym in ("kL", "muL_sigmaL") and not rows and not rel:
            chosen = (f"kL = {ch['kL_over_k2s']:g} k2s (choices.kL_over_k2s)" if sym == "kL"
                      else f"mu^L sigma^L = {ch['muL_sigmaL']:g} N/m (choices.muL_sigmaL)")
            out.append(_entry("params", sym, "missing", f"{sym}: listed among the 14 parameters, no value printed",
                              f"we choose {chosen}", corrected=chosen))
        elif sym == "M_C":
            r = rows[0]
            out.append(_entry("params", "M_C", "unit", f"M_C = {r['value']:g} {r['unit']}",
                              "M_C bounds the moment M = k1m R^2 dw of (16): [N/m][m^2][1] = N*m, not N/m. We read "
                              f"M_C = {pc['M_C']:g} N*m. Under the paper's kinematics no moment acts before breakage, "
                              "so the moment criterion is never reached and M_C changes no result of the closed form",
                              corrected=f"M_C = {pc['M_C']:g} N*m", dimension="N*m"))
        elif rows:
            r = rows[0]
            cfg_val = pc.get(sym)
            ok = cfg_val is not None and math.isclose(float(cfg_val), float(r["value"]))
            out.append(_entry("params", sym, "consistent" if ok else "inconsistent",
                              f"{sym} = {r['value']:g} {r['unit']}".strip(),
                              "used as printed (config paper_constants)" if ok else "config differs from the print"))
        elif rel:
            r = rel[0]
            note = ""
            if sym == "k1m":
                note = ("printed k1m = alpha k2s; with k2m = k2s this equals alpha k2m, the analogue of k1n = "
                        "alpha k2n and k1s = alpha k2s: consistent either way")
            out.append(_entry("params", sym, "consistent", f"{sym} = {r['relation']}",
                              note or "used as printed (grainbreak.params.resolve)"))
    out.append(_entry("params", "muL_sigmaL_unit", "unit",
                      "(18): F^L capped at R mu^L sigma^L with sigma^L 'the maximum stress' of the lateral discs",
                      "R [m] times a stress [N/m^2] is N/m, not the force N of k^L (du)^L: the cap needs a line load, "
                      "or a length squared. We take mu^L sigma^L in N/m so that R mu^L sigma^L is a force",
                      dimension="N vs N/m"))
    for name, spec in printed_params.get("figure_sets", {}).items():
        parts = [f"{k} = {v['value']}" for k, v in spec.items() if isinstance(v, dict)]
        out.append(_entry("params", f"{name}_set", "consistent", f"{name}: " + ", ".join(parts),
                          "transcribed into config parameter_sets (fig5, fig6_*, fig7_*)"))
    return out


# ------------------------------------------------------------------------ Sec. 3 choices
SEC3_ALTERNATIVES = {
    "contacts_per_particle": ("missing", "N of (56): the number of contacts per particle is used but not given",
                              [3, 6]),
    "cell_area": ("missing", "V of (56): the Voronoi cell area is used but not given", [4.0]),  # x R^2
    "stiffness_in_56": ("ambiguous", "(56) has one k^n, k^t, but the element's contacts have k1 (bonded) and k2 "
                        "(after breakage, and with disc 1)", ["k2"]),
    "tangential_from": ("inconsistent", "(54) and (55) determine the same combination "
                        "(eps2 - eps2^pt) - (eps1 - eps1^pt) twice; before breakage the two values differ", ["1-3", "mean"]),
    "eps1_sign": ("ambiguous", "(44): with disc 3 on the left, its outward motion counts as a negative eps1",
                  ["expansion_positive"]),
}


def sec3_entries(derived_mod, config, choices) -> list:
    """One entry per Sec. 3 choice, with what each alternative does to -sigma_d at breakage (peak and
    drop) and to the volumetric strain, along the paper's route at the Fig. 6/7 sets."""
    from .closedform import breakage
    from .homogenization import check_sec3, closed_form_path
    from .params import resolve

    base = check_sec3(config.get("sec3") or {})
    sets = ("fig6_alpha1.5", "fig6_alpha3", "fig7_beta0.6", "fig7_beta2")

    def quantities(sec3):
        out = {}
        for name in sets:
            p = resolve(config, name)
            path = closed_form_path(p, sec3, breakage(derived_mod, p, choices))
            out[name] = {"sigma_peak": -path[1]["sigma_d"], "sigma_drop": path[2]["sigma_d"] - path[1]["sigma_d"],
                         "eps_v_b": -path[1]["eps_v"]}
        return out

    ref = quantities(base)
    entries = []
    for key, (status, why, alts) in SEC3_ALTERNATIVES.items():
        pct = {}
        for alt in alts:
            value = alt * resolve(config, "fig6_alpha3")["R"] ** 2 if key == "cell_area" else alt
            q = quantities({**base, key: value})
            pct[f"{key}={alt if key != 'cell_area' else f'{alt:g} R^2'}"] = {
                s: {k: None if ref[s][k] == 0 else round(100 * (q[s][k] - ref[s][k]) / ref[s][k], 4)
                    for k in ref[s]} for s in sets}
        largest = max((abs(v) for a in pct.values() for s in a.values() for v in s.values() if v is not None),
                      default=0.0)
        e = _entry("sec3", key, status, f"sec3.{key}: {why}",
                   f"our choice {key} = {base[key]!r} (config sec3); the impact lists the alternatives",
                   corrected=f"{key} = {base[key]!r} (our choice)")
        e.impact = {"scope": "paper's route through Sec. 3 (-sigma_d at breakage, its drop, -eps_v), Figs. 6-7 sets",
                    "percent": pct, "largest_percent": largest, "changes_figure": ["fig6", "fig7"]}
        e.changes_figure = ["fig6", "fig7"]
        entries.append(e)
    return entries


# ------------------------------------------------------------------------------ impact
class _Mod:
    """A generated module with some functions replaced (a corrected printed equation set)."""

    def __init__(self, base, replace=None):
        self.FUNCTIONS = dict(base.FUNCTIONS)
        self.FUNCTIONS.update(replace or {})


def _lambdified(expr):
    import sympy as sp

    args = sorted(expr.free_symbols, key=str)
    return (sp.lambdify(args, expr, "math"), tuple(str(a) for a in args))


def _results(mod, config, choices):
    from .closedform import evaluate
    from .params import resolve

    out = {}
    for name in SETS:
        r = evaluate(mod, resolve(config, name), choices)
        out[name] = {"Delta_b": r.Delta_b, "F_b": r.F_b, "F_after": r.F_after,
                     "drop": None if r.F_after is None else r.F_b - r.F_after, "theta_b": r.theta_b,
                     "criterion": r.criterion}
    return out


def _pct(new, old):
    out = {}
    for s in new:
        out[s] = {}
        for q in QUANTITIES:
            a, b = new[s].get(q), old[s].get(q)
            out[s][q] = None if a is None or b in (None, 0) else round(100.0 * (a - b) / b, 4)
    return out


def _largest(pct):
    best = 0.0
    for s in pct.values():
        for v in s.values():
            if v is not None and abs(v) > abs(best):
                best = v
    return best


def impacts(entries, derived_mod, printed_mod, config, choices):
    """Attach `impact` to every erratum: per cent change of Delta_b, F_b, F_after, the drop and
    theta_b at the paper's parameter sets."""
    import sympy as sp

    from .symbols import S

    base = _results(printed_mod, config, choices)
    derived = _results(derived_mod, config, choices)
    corrected_funcs = {}
    for e in entries:
        if e.status != "typo" or e.corrected is None or e.id not in ("35", "41"):
            continue
        from .parsing import parse

        rhs = e.corrected.split("=", 1)[1]
        expr = parse(rhs, [str(s) for s in _names()], evaluate=True)
        if e.id == "35":
            corrected_funcs[e.item] = _lambdified(expr)
        else:
            rad = sp.expand((expr / S("Delta_b")) ** 2)
            for k in printed_mod.FUNCTIONS:
                if k.startswith("theta_rad__"):
                    corrected_funcs[k] = _lambdified(rad)
    for e in entries:
        if e.status in ("consistent", "unverifiable"):
            continue
        imp = None
        if e.id == "35" and e.item in corrected_funcs:
            new = _results(_Mod(printed_mod, {e.item: corrected_funcs[e.item]}), config, choices)
            pct = _pct(new, base)
            imp = {"scope": "printed closed form with this correction alone, vs as printed",
                   "percent": pct, "largest_percent": _largest(pct),
                   "changes_figure": ["fig5", "fig6 (printed lines)", "fig7 (printed lines)"]}
        elif e.id == "41" and e.item == "theta_b":
            new = _results(_Mod(printed_mod, {k: v for k, v in corrected_funcs.items() if k.startswith("theta_rad")}),
                           config, choices)
            pct = _pct(new, base)
            imp = {"scope": "printed closed form with the corrected theta_b, vs as printed; theta_b is not drawn "
                   "and F_after of (43) does not depend on it", "percent": pct, "largest_percent": _largest(pct),
                   "changes_figure": []}
        elif e.id == "40" and e.item == "rotation_scope":
            alt = _results(derived_mod, config, {**choices, "theta_b_energy": "all_contacts"})
            ref = _results(derived_mod, config, {**choices, "theta_b_energy": "paper_38"})
            pct = _pct(alt, ref)
            imp = {"scope": "derived model, theta_b_energy all_contacts vs paper_38", "percent": pct,
                   "largest_percent": _largest(pct), "changes_figure": ["fig5, fig6, fig7 (closed-form lines) under all_contacts"]}
        elif (e.id, e.item) == ("47", "du_en"):
            imp = {"scope": "Sec. 3 stress-strain (Figs. 6-7)", "percent": None, "largest_percent": 0.0,
                   "changes_figure": [],
                   "note": "none on Figs. 6-7: the internal variables (50), (51) as printed follow from the first, "
                           "correct line of (47), and grainbreak.homogenization uses them; only a reader who "
                           "worked from the second line would get 2R^2 and cos(theta) into eps^pn"}
        elif (e.id, e.item) == ("57", "mu"):
            imp = {"scope": "Sec. 3 couple stress", "percent": None, "largest_percent": 0.0, "changes_figure": [],
                   "note": "none on Figs. 6-7 (they draw sigma_d and eps_v, not the couple stress); as printed, "
                           "mu_1 = mu_2 = N R^4 (kt + kr)(kappa_1 + kappa_2 - ...)/V, not mu_i ~ kappa_i"}
        elif e.id == "params" and e.item == "mu_m":
            imp = _mu_m_impact(derived_mod, config, choices)
        elif e.id == "params" and e.item == "kL":
            rows = {}
            for ratio in (0.1, 1.0, 10.0):
                cfg = {**config, "choices": {**config["choices"], "kL_over_k2s": ratio}}
                rows[f"kL_over_k2s={ratio:g}"] = _results(derived_mod, cfg, choices)
            ref = rows["kL_over_k2s=1"]
            pct = {k: _pct(v, ref) for k, v in rows.items() if k != "kL_over_k2s=1"}
            imp = {"scope": "derived model, kL = (0.1, 10) k2s vs our choice kL = k2s", "percent": pct,
                   "largest_percent": max((abs(_largest(v)) for v in pct.values()), default=0.0),
                   "changes_figure": ["fig5", "fig6", "fig7"]}
        elif e.id == "params" and e.item == "muL_sigmaL":
            imp = _lateral_threshold(derived_mod, config, choices)
        elif e.id == "params" and e.item == "M_C":
            imp = {"scope": "closed form", "percent": None, "largest_percent": 0.0, "changes_figure": [],
                   "note": "the moment criterion is unreachable under the paper's kinematics: M_C changes nothing"}
        else:
            imp = {"scope": "closed form", "percent": None, "largest_percent": 0.0, "changes_figure": [],
                   "note": "changes no number of the closed form (a convention fixed by our reading, a cap that is "
                           "inactive before breakage, or text only)"}
        if imp is not None:
            e.impact = imp
            e.changes_figure = imp.get("changes_figure", [])
    summary = {"printed_vs_derived_percent": _pct(base, derived), "derived": derived, "printed": base,
               "validity": validity_at_paper_sets(derived_mod, config, choices)}
    return summary


def validity_at_paper_sets(derived_mod, config, choices):
    """Is the linear closed form valid up to breakage at each of the paper's sets (caps, openings)?"""
    from .closedform import breakage
    from .params import resolve

    out = {}
    for name in SETS:
        r = breakage(derived_mod, resolve(config, name), choices)
        out[name] = r.validity or ["valid: no cap reached, no contact opens before breakage"]
    return out


def _names():
    from .transcription import load_symbols

    return list(load_symbols())


def _mu_m_impact(derived_mod, config, choices):
    from .closedform import breakage
    from .params import resolve

    out = {}
    for mu in (0.02, 0.55):
        cfg = {**config, "choices": {**config["choices"], "mu_m": mu}}
        p = resolve(cfg, "fig5")
        r = breakage(derived_mod, p, choices)
        Fn = p["k2n"] / p["k1n"] * r.contacts["4-3"]["Fn"]
        M = p["k2m"] * p["R"] ** 2 * 2 * r.theta_b
        out[f"mu_m={mu:g}"] = {"moment_after_breakage_Nm": M, "cap_Nm": mu * p["R"] * -Fn,
                               "moment_over_cap": M / (mu * p["R"] * -Fn)}
    return {"scope": "Fig. 5 set: the 4-3 moment after breakage implied by theta_b vs the cap of (17)",
            "percent": None, "largest_percent": 0.0, "changes_figure": [], "cap_check": out,
            "note": "mu^m changes no closed-form number; with either value the energy-balance rotation exceeds "
                    "the moment cap, by the factors given"}


def _lateral_threshold(derived_mod, config, choices):
    from .closedform import breakage
    from .params import resolve

    rows = {}
    for name in SETS:
        p = resolve(config, name)
        r = breakage(derived_mod, p, choices)
        FL = -r.contacts["5-3"]["Fn"]
        rows[name] = {"F_L_at_breakage_N": FL, "muL_sigmaL_threshold_N_per_m": FL / p["R"]}
    return {"scope": "closed form", "percent": None, "largest_percent": 0.0, "changes_figure": [],
            "thresholds": rows,
            "note": "the lateral cap binds before breakage only if mu^L sigma^L is below the threshold given "
                    "(then the closed form does not apply); above it the value changes nothing"}
