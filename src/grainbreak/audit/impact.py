"""The impact of every erratum and named choice on the results a reader cares about: per cent changes
of Delta_b, F_b, F_after, the drop and theta_b at the paper's parameter sets (the sets of config
`figures`), and the validity of the closed form there."""

from __future__ import annotations

from ..model.parameters import figure_sets, resolve
from ..solve.closedform import breakage, evaluate
from .mechanics_impact import MECHANICS_IMPACTS

__all__ = ["QUANTITIES", "impacts", "attach", "summary", "validity_at_paper_sets"]

#: the equations whose corrections are evaluated as printed closed forms: each of their errata's impact
#: reads the corrections of every item of the same equation (and sympy, to parse them)
CORRECTED_CLOSED_FORMS = ("35", "41")

QUANTITIES = ("Delta_b", "F_b", "F_after", "drop", "theta_b")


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
    out = {}
    for name in figure_sets(config):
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


def impacts(entries, derived_mod, printed_mod, config, choices, printed_params, symbol_names):
    """Attach `impact` to every erratum (`attach`) and return the summary at the paper's sets
    (`summary`)."""
    attach(entries, derived_mod, printed_mod, config, choices, printed_params, symbol_names)
    return summary(derived_mod, printed_mod, config, choices)


def summary(derived_mod, printed_mod, config, choices):
    """The printed closed form against the derived one at the paper's parameter sets (config figures),
    and the validity of the closed form there: what no erratum changes."""
    base = _results(printed_mod, config, choices)
    derived = _results(derived_mod, config, choices)
    return {"printed_vs_derived_percent": _pct(base, derived), "derived": derived, "printed": base,
            "validity": validity_at_paper_sets(derived_mod, config, choices)}


def attach(entries, derived_mod, printed_mod, config, choices, printed_params, symbol_names):
    """Attach `impact` to every erratum: per cent change of Delta_b, F_b, F_after, the drop and
    theta_b at the paper's parameter sets (config figures).  printed_params: paper/parameters.yaml
    (the printed values of a duplicated parameter); symbol_names: the names of paper/symbols.yaml.
    An erratum's impact reads its own fields, and those of the other items of its equation where the
    equation is one of CORRECTED_CLOSED_FORMS; nothing else of the entries.  What an erratum does not
    need is not computed: the printed closed form is evaluated, and sympy imported, only for a
    correction of CORRECTED_CLOSED_FORMS."""
    _base = []

    def base():
        if not _base:
            _base.append(_results(printed_mod, config, choices))
        return _base[0]

    corrected_funcs = {}
    for e in entries:
        if e.status != "typo" or e.corrected is None or e.id not in CORRECTED_CLOSED_FORMS:
            continue
        import sympy as sp

        from ..symbolic.parsing import parse
        from ..symbolic.symbols import S

        rhs = e.corrected.split("=", 1)[1]
        expr = parse(rhs, list(symbol_names), evaluate=True)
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
        if (e.id, e.item) in MECHANICS_IMPACTS:
            imp = MECHANICS_IMPACTS[(e.id, e.item)](derived_mod, config, choices)
        elif e.id == "35" and e.item in corrected_funcs:
            new = _results(_Mod(printed_mod, {e.item: corrected_funcs[e.item]}), config, choices)
            pct = _pct(new, base())
            imp = {"scope": "printed closed form with this correction alone, vs as printed",
                   "percent": pct, "largest_percent": _largest(pct),
                   "changes_figure": ["fig5", "fig6 (printed lines)", "fig7 (printed lines)"]}
        elif e.id == "41" and e.item == "theta_b":
            new = _results(_Mod(printed_mod, {k: v for k, v in corrected_funcs.items() if k.startswith("theta_rad")}),
                           config, choices)
            pct = _pct(new, base())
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
            imp = _mu_m_impact(derived_mod, config, choices, printed_params)
        elif e.id == "params" and e.item == "kL":
            ours = config["choices"]["kL_over_k2s"]
            rows = {}
            for ratio in (0.1 * ours, ours, 10.0 * ours):
                cfg = {**config, "choices": {**config["choices"], "kL_over_k2s": ratio}}
                rows[f"kL_over_k2s={ratio:g}"] = _results(derived_mod, cfg, choices)
            ref = rows[f"kL_over_k2s={ours:g}"]
            pct = {k: _pct(v, ref) for k, v in rows.items() if k != f"kL_over_k2s={ours:g}"}
            imp = {"scope": f"derived model, kL = ({0.1 * ours:g}, {10 * ours:g}) k2s vs our choice kL = {ours:g} k2s",
                   "percent": pct,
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


def validity_at_paper_sets(derived_mod, config, choices):
    """Is the linear closed form valid up to breakage at each of the paper's sets (caps, openings)?"""
    out = {}
    for name in figure_sets(config):
        r = breakage(derived_mod, resolve(config, name), choices)
        out[name] = r.validity or ["valid: no cap reached, no contact opens before breakage"]
    return out


def _mu_m_impact(derived_mod, config, choices, printed_params):
    values = [r["value"] for r in printed_params["printed"] if r["symbol"] == "mu_m" and "value" in r]
    out = {}
    for mu in values:
        cfg = {**config, "choices": {**config["choices"], "mu_m": mu}}
        p = resolve(cfg, config["figures"]["fig5"]["parameter_set"])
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
    rows = {}
    for name in figure_sets(config):
        p = resolve(config, name)
        r = breakage(derived_mod, p, choices)
        FL = -r.contacts["5-3"]["Fn"]
        rows[name] = {"F_L_at_breakage_N": FL, "muL_sigmaL_threshold_N_per_m": FL / p["R"]}
    return {"scope": "closed form", "percent": None, "largest_percent": 0.0, "changes_figure": [],
            "thresholds": rows,
            "note": "the lateral cap binds before breakage only if mu^L sigma^L is below the threshold given "
                    "(then the closed form does not apply); above it the value changes nothing"}
