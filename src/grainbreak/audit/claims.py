"""Evaluation of the testable statements of Sec. 2.4 and Sec. 4 (paper/claims.yaml).

Every verdict comes from the generated closed-form code (derived and, where the printed formulas
say something, printed), at the paper's parameter sets and over a sweep of alpha and beta.
Verdicts: holds, fails, partial (holds only in part of the range, with the range), flat (the change
between the paper's two sets is within config claims.flat_tolerance_percent), unverifiable; beside each
trend verdict its size (per-cent change between the paper's two sets).  Stress statements are judged on
-sigma_d of (56) along the paper's route (grainbreak.homogenization, config sec3); the verdict on the
force counterpart (F_b, F_b - F_after) is given beside it, and the verdicts under the other readings
of Sec. 3 (READINGS); where a verdict holds by construction of the method ((42)-(43)), it says so.
"""

from __future__ import annotations

import numpy as np

from ..core.errors import TranscriptionError
from ..model.choices import EPS2_GAUGE, INTERNAL_VARIABLES, VOLUMETRIC_STRAIN
from ..model.homogenization import closed_form_path
from ..model.parameters import ratios, resolve, resolve_choices, sec4_rules
from ..solve.closedform import evaluate
from .claims_file import TESTS, load_claims

__all__ = ["TESTS", "TREND", "READINGS", "ALPHAS", "BETAS", "load_claims", "evaluate_claims"]

ALPHAS = np.round(np.geomspace(1.05, 10.0, 40), 6)
BETAS = np.round(np.geomspace(0.2, 5.0, 40), 6)
def _p(base, alpha, beta, k2s, kL_ratio):
    """A parameter set of the sweeps: the constants of `base`, the stiffnesses by the rules of Sec. 4."""
    return {**base, **sec4_rules(k2s, alpha, beta, kL_ratio)}


#: the trend claims: test -> (varied ratio, quantity at breakage, sign of the claimed trend, group)
TREND = {"alpha_peak": ("alpha", "sigma_peak", +1, "sigma"), "alpha_drop": ("alpha", "sigma_drop", +1, "sigma"),
         "alpha_strain": ("alpha", "eps2_mag", +1, "strain"),
         "alpha_contraction": ("alpha", "contraction", +1, "contraction"),
         "beta_peak": ("beta", "sigma_peak", +1, "sigma"), "beta_drop": ("beta", "sigma_drop", +1, "sigma"),
         "beta_contraction": ("beta", "contraction", -1, "contraction")}
SEC3_READINGS = {"internal_variables": INTERNAL_VARIABLES, "eps2_gauge": EPS2_GAUGE,
                 "volumetric_strain": VOLUMETRIC_STRAIN}

#: other readings of Sec. 3 under which the trend claims are judged as well (derived equations): the
#: readings of sec3.internal_variables with eps^p = 0 before breakage for the stress claims, the strain
#: axis and the volumetric strain for the strain and contraction claims
READINGS = {"sigma": ("internal_variables",), "strain": ("eps2_gauge",), "contraction": ("volumetric_strain", "eps2_gauge")}
#: _at_breakage results of one evaluate_claims call (the sweeps of several claims share their points)
_SEEN = {}


def _at_breakage(mod, p, choices, sec3):
    key = (id(mod), tuple(sorted((k, v) for k, v in p.items() if not k.startswith("_"))),
           tuple(sorted(choices.items())), tuple(sorted(sec3.items())))
    if key not in _SEEN:
        _SEEN[key] = _breakage_quantities(mod, p, choices, sec3)
    return _SEEN[key]


def _breakage_quantities(mod, p, choices, sec3):
    r = evaluate(mod, p, choices)
    if r.Delta_b is None:
        return None
    path = closed_form_path(p, sec3, r)  # the paper's route through Sec. 3
    sig_b, sig_a = -path[1]["sigma_d"], -path[2]["sigma_d"]
    eps1, eps2 = path[1]["eps1"], path[1]["eps2"]  # (44), (45) at breakage
    half = 0.5 if sec3["volumetric_strain"] == "half_trace" else 1.0
    return {"F_b": r.F_b, "drop": (r.F_b - r.F_after) if r.F_after is not None else None, "Delta_b": r.Delta_b,
            "F_after_over_F_b": None if r.F_after is None else r.F_after / r.F_b,
            "eps2_b": eps2, "eps1_b": eps1, "eps2_mag": abs(eps2), "contraction": -path[1]["eps_v"],
            # the other reading of (44): its sign of eps1 flipped (literal <-> expansion positive)
            "contraction_alt": -half * (-eps1 + eps2), "K1e": r.K1e,
            "sigma_peak": sig_b, "sigma_drop": sig_b - sig_a,
            "criterion": r.criterion}


def _monotone(mod, base, which, key, sign, fixed, k2s, kL_ratio, choices):
    """Is `key` at breakage increasing (sign=+1) or decreasing (-1) along alpha or beta?"""
    grid = ALPHAS if which == "alpha" else BETAS
    vals = []
    for g in grid:
        a, b = (g, fixed) if which == "alpha" else (fixed, g)
        res = _at_breakage(mod, _p(base, a, b, k2s, kL_ratio), choices, base["_sec3"])
        vals.append(np.nan if res is None or res[key] is None else res[key])
    vals = np.array(vals)
    ok = sign * np.diff(vals) > 0
    good = [(grid[i], grid[i + 1]) for i in range(len(ok)) if ok[i]]
    return vals, ok, good, grid


def _pairs(mod, base, sets, key):
    out = {}
    for label, p in sets.items():
        res = _at_breakage(mod, p, base["_choices"], base["_sec3"])
        out[label] = None if res is None else res[key]
    return out


def _effect(v0, v1):
    """Per-cent change from the first to the second of the paper's sets (None where undefined)."""
    if v0 is None or v1 is None or v0 == 0:
        return None
    return 100.0 * (v1 - v0) / abs(v0)


def _trend_claim(mods, base, which, key, sign, fixed, k2s, pair_sets, proxy=""):
    """Verdicts (holds, partial, fails; flat when the change between the paper's two sets is within
    base['_tol'] per cent), evidence lines, and the per-cent change at the paper's sets, per module."""
    lines, verdicts, effects = [], {}, {}
    tol = base["_tol"]
    for label, mod in mods.items():
        pairs = _pairs(mod, base, pair_sets, key)
        names = list(pairs)
        v0, v1 = pairs[names[0]], pairs[names[1]]
        at_paper = (v0 is not None and v1 is not None and sign * (v1 - v0) > 0)
        effect = _effect(v0, v1)
        vals, ok, good, grid = _monotone(mod, base, which, key, sign, fixed, k2s, base["_kL_ratio"], base["_choices"])
        if ok.all():
            verdict = "holds"
            where = f"for all {which} in [{grid[0]:g}, {grid[-1]:g}]"
        elif not ok.any():
            verdict = "fails"
            where = f"nowhere in {which} = [{grid[0]:g}, {grid[-1]:g}]"
        else:
            verdict = "partial"
            spans = _spans(good)
            where = f"only for {which} in " + ", ".join(f"[{a:g}, {b:g}]" for a, b in spans)
        if not at_paper and verdict == "holds":
            verdict = "partial"
        flat = effect is not None and abs(effect) < tol
        if flat:
            verdict = "flat"
        verdicts[label] = verdict
        effects[label] = None if effect is None else round(effect, 4)
        change = "—" if effect is None else f"{effect:+.2f} %"
        lines.append(f"{label}: {key} = {_fmt(v0)} ({names[0]}) -> {_fmt(v1)} ({names[1]}), {change}: "
                     f"{'as claimed' if at_paper else 'NOT as claimed'} at the paper's values"
                     f"{f' but within the tolerance of {tol:g} %: flat' if flat else ''}; "
                     f"monotone {'increase' if sign > 0 else 'decrease'} {where}")
    if proxy:
        lines.append(proxy)
    return verdicts, lines, effects


def _readings(mods, base, group, which, key, sign, fixed, k2s, pair_sets):
    """The claim under every other value of the sec3 choices of READINGS[group] (derived equations)."""
    out, lines = {}, []
    for choice in READINGS[group]:
        for alt in SEC3_READINGS[choice]:
            if alt == base["_sec3"][choice]:
                continue
            b = {**base, "_sec3": {**base["_sec3"], choice: alt}}
            v, ls, eff = _trend_claim({"derived": mods["derived"]}, b, which, key, sign, fixed, k2s, pair_sets)
            out[f"{choice}={alt}"] = {"verdict": v["derived"], "effect_percent": eff["derived"]}
            lines += [f"reading {choice} = {alt}: {x}" for x in ls]
    return out, lines


def _by_construction(mod, base, fixed, k2s):
    """max |alpha F_after / F_b - 1| over the alpha sweep: (43) gives F_after = F_b / alpha by construction."""
    dev = 0.0
    for a in ALPHAS:
        res = _at_breakage(mod, _p(base, a, fixed, k2s, base["_kL_ratio"]), base["_choices"], base["_sec3"])
        if res is not None and res["F_after_over_F_b"] is not None:
            dev = max(dev, abs(a * res["F_after_over_F_b"] - 1.0))
    return dev


def _spans(good):
    spans = []
    for a, b in good:
        if spans and abs(spans[-1][1] - a) < 1e-12:
            spans[-1] = (spans[-1][0], b)
        else:
            spans.append((a, b))
    return spans


def _fmt(x):
    return "—" if x is None else f"{x:.4g}"


STRESS_NOTE = ("stress = -sigma_d of (56) at the element through disc 3 (grainbreak.homogenization, config "
               "sec3), along the paper's route (closed form, energy-balance step); peak = just before breakage, "
               "drop = before minus just after")


def _labelled(config, names, which):
    """{'alpha=1.5': resolved set, ...} for the named parameter sets, labelled by the varied ratio."""
    out = {}
    for name in names:
        p = resolve(config, name)
        out[f"{which}={ratios(p)[which]:g}"] = p
    return out


def _common(sets, which):
    """The value of a ratio (or k2s) that a figure's sets share (the first set's if they differ)."""
    vals = [(ratios(p) | {"k2s": p["k2s"]})[which] for p in sets.values()]
    return vals[0]


def evaluate_claims(claims, derived_mod, printed_mod, config, readings=True):
    """Every claim of paper/claims.yaml at the parameter sets of config `figures` (Fig. 5, the alpha
    pair of Fig. 6, the beta pair of Fig. 7) and over sweeps of alpha (at Fig. 6's beta and k2s) and of
    beta (at Fig. 7's alpha and k2s); stresses along the paper's route through Sec. 3 (config sec3)."""
    sec3 = config["sec3"]
    _SEEN.clear()
    figs = config["figures"]
    choices = resolve_choices(config)
    kL_ratio = config["choices"]["kL_over_k2s"]
    p_fig5 = resolve(config, figs["fig5"]["parameter_set"])
    alpha_sets = _labelled(config, figs["fig6"]["parameter_sets"], "alpha")
    beta_sets = _labelled(config, figs["fig7"]["parameter_sets"], "beta")
    mods = {"derived": derived_mod, "printed": printed_mod}
    base = dict(next(iter(alpha_sets.values())))
    base["_kL_ratio"] = kL_ratio
    base["_choices"] = choices
    base["_sec3"] = sec3
    base["_tol"] = config["claims"]["flat_tolerance_percent"]
    clean = {k: v for k, v in base.items() if not k.startswith("_")}
    beta6, k2s6 = _common(alpha_sets, "beta"), _common(alpha_sets, "k2s")
    alpha7, k2s7 = _common(beta_sets, "alpha"), _common(beta_sets, "k2s")
    out = []
    for c in claims:
        t = c["test"]
        ent = {"id": c["id"], "section": c["section"], "printed": c["printed"], "reading": c["reading"]}
        if t == "no_rotation":
            f, args = derived_mod.FUNCTIONS["torque_3"]
            lines = []
            for name, p in {figs["fig5"]["parameter_set"]: p_fig5, **alpha_sets, **beta_sets}.items():
                r = evaluate(derived_mod, p, choices)
                tau = float(f(*[p[x] for x in args])) * p["R"] * -r.Delta_b  # torque on disc 3 at breakage
                lines.append(f"{name}: unbalanced moment on disc 3 at breakage = {tau:.3g} N*m "
                             f"= {tau / (p['R'] * p['C_S']):.3g} R C_S (discs 1 and 4: exactly 0 by symmetry)")
            ent.update(verdict={"derived": "fails"}, evidence=lines + [
                "the symmetry fixes only the discs on the axis (1 and 4); discs 2 and 3 carry unequal shear "
                "forces from 4 and from 1, whose moments about their centres do not cancel, so with "
                "boundary condition 3 (all but 5, 6 free to rotate) they would rotate; omega = 0 is an "
                "extra constraint (the full solver's rotations: free|locked option quantifies it)"])
        elif t == "tension_2_3":
            lines, verdicts = [], {}
            for label, mod in mods.items():
                signs = []
                for b in BETAS:
                    r = evaluate(mod, _p(clean, alpha7, b, k2s7, kL_ratio), choices)
                    signs.append(r.K1e < 0)  # u = K1e Delta > 0 for Delta < 0: 2 and 3 separate
                signs = np.array(signs)
                if signs.all():
                    verdicts[label] = "holds"
                    lines.append(f"{label}: tensile for all beta in [{BETAS[0]:g}, {BETAS[-1]:g}] (alpha = {alpha7:g})")
                else:
                    first = BETAS[np.argmax(signs)] if signs.any() else None
                    verdicts[label] = "partial" if signs.any() else "fails"
                    low = [f"{k}" for k, p in beta_sets.items() if ratios(p)["beta"] < first]
                    lines.append(f"{label}: tensile only for beta >= {first:g} on the grid (alpha = {alpha7:g}); "
                                 "compressive below" + (f", e.g. Fig. 7's {low[0].replace('=', ' = ')}, where the "
                                                        "tension criterion cannot be met" if low else ""))
            lines.append("derived sign: K1e < 0 <=> 3 k1n k2n - k1n k2s - k1s k2n - k1s k2s > 0, which with the "
                         "Sec. 4 ratios is alpha (3 beta + 1)(beta - 1) > 0, i.e. beta > 1 for every alpha")
            ent.update(verdict=verdicts, evidence=lines)
        elif t == "compression_4_3":
            f, args = derived_mod.FUNCTIONS["rn_43"]
            ok = []
            for a in ALPHAS:
                for b in BETAS[::4]:
                    p = _p(clean, a, b, k2s6, kL_ratio)
                    ok.append(float(f(*[p[x] for x in args])) > 0)  # du_n = rn Delta < 0 for Delta < 0
            ent.update(verdict={"derived": "holds" if all(ok) else ("partial" if any(ok) else "fails")},
                       evidence=[f"4-3 normal displacement per unit Delta positive (compression under Delta < 0) in "
                                 f"{sum(ok)} of {len(ok)} (alpha, beta) grid points; the shear forces of 4-3 and "
                                 "4-2 are equal and opposite by the mirror symmetry (tested)"])
        elif t == "fig5_drop":
            lines, verdicts = [], {}
            for label, mod in mods.items():
                r = evaluate(mod, p_fig5, choices)
                verdicts[label] = "holds" if r.F_after is not None and r.F_after < r.F_b else "fails"
                lines.append(f"{label}: F rises linearly to F_b = {r.F_b:.4g} N and drops to {_fmt(r.F_after)} N "
                             f"({100 * (1 - r.F_after / r.F_b):.1f} % drop)")
            r = evaluate(derived_mod, p_fig5, choices)
            dev = _by_construction(derived_mod, base, beta6, k2s6)
            ent["by_construction"] = (
                f"the drop to F_after/F_b = {r.F_after / r.F_b:.6g} = 1/alpha (alpha = {ratios(p_fig5)['alpha']:g}) is "
                "built into (42)-(43), not predicted (entry (42)/equilibrium): the displacements are kept and every "
                f"bond stiffness is divided by alpha; max |alpha F_after/F_b - 1| = {dev:.1g} over alpha in "
                f"[{ALPHAS[0]:g}, {ALPHAS[-1]:g}]")
            lines.append("by construction: " + ent["by_construction"])
            ent.update(verdict=verdicts, evidence=lines)
        elif t in TREND:
            which, key, sign, group = TREND[t]
            fixed, k2s, pair_sets = (beta6, k2s6, alpha_sets) if which == "alpha" else (alpha7, k2s7, beta_sets)
            proxy = {"sigma": STRESS_NOTE,
                     "strain": f"strain at breakage |eps2| = |u_y(3)| / {sec3['eps2_gauge']} ((45)) at Delta_b",
                     "contraction": f"contraction = -eps_v at breakage (volumetric_strain = "
                                    f"{sec3['volumetric_strain']}), strains of (44)-(45)"}[group]
            v, lines, eff = _trend_claim(mods, base, which, key, sign, fixed, k2s, pair_sets, proxy)
            ent["effect_percent"], ent["flat_tolerance_percent"] = eff, base["_tol"]
            if group == "sigma":
                vf, lf, ef = _trend_claim(mods, base, which, "F_b" if t.endswith("peak") else "drop", +1, fixed, k2s,
                                          pair_sets)
                lines += [f"force counterpart: {x}" for x in lf]
                ent["force_verdict"], ent["force_effect_percent"] = vf, ef
            if group == "contraction":
                v2, l2, e2 = _trend_claim(mods, base, which, "contraction_alt", sign, fixed, k2s, pair_sets)
                lines += [f"other reading of (44) (eps1 of the other sign): {x}" for x in l2]
                ent["verdict_other_reading_of_44"], ent["effect_other_reading_of_44"] = v2, e2
            if readings:  # the claim under the other readings of Sec. 3 (the robustness study varies them itself)
                ent["readings"], lr = _readings(mods, base, group, which, key, sign, fixed, k2s, pair_sets)
                lines += lr
            if t == "alpha_drop":
                rel = _pairs(derived_mod, base, pair_sets, "F_after_over_F_b")
                dev = _by_construction(derived_mod, base, fixed, k2s)
                ent["by_construction"] = (
                    "the force drop is F_b (1 - F_after/F_b) with F_after/F_b = 1/alpha built into (42)-(43) (entry "
                    "(42)/equilibrium): F_after/F_b = " + ", ".join(f"{k}: {x:.6g}" for k, x in rel.items()) +
                    f"; max |alpha F_after/F_b - 1| = {dev:.1g} over alpha in [{ALPHAS[0]:g}, {ALPHAS[-1]:g}]")
                lines.append("by construction: " + ent["by_construction"])
            ent.update(verdict=v, evidence=lines)
        else:
            ent.update(verdict={"derived": "unverifiable"}, evidence=[f"no evaluation named {t!r}"])
        out.append(ent)
    return out
