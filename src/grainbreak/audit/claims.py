"""Evaluation of the testable statements of Sec. 2.4 and Sec. 4 (paper/claims.yaml).

Every verdict comes from the generated closed-form code (derived and, where the printed formulas
say something, printed), at the paper's parameter sets and over a sweep of alpha and beta.
Verdicts: holds, fails, partial (holds only in part of the range, with the range), unverifiable.
Stress statements are judged on -sigma_d of (56) along the paper's route (grainbreak.homogenization,
config sec3); the verdict on the force counterpart (F_b, F_b - F_after) is given beside it.
"""

from __future__ import annotations

import os

import numpy as np

from ..core.errors import TranscriptionError
from ..model.homogenization import closed_form_path
from ..model.parameters import ratios, resolve, resolve_choices, sec4_rules
from ..paper.transcription import read_paper_yaml
from ..solve.closedform import evaluate

__all__ = ["TESTS", "ALPHAS", "BETAS", "load_claims", "evaluate_claims"]

ALPHAS = np.round(np.geomspace(1.05, 10.0, 40), 6)
BETAS = np.round(np.geomspace(0.2, 5.0, 40), 6)
#: the evaluations this module knows (the `test` of each claim of paper/claims.yaml)
TESTS = ("no_rotation", "tension_2_3", "compression_4_3", "fig5_drop", "alpha_peak", "alpha_drop",
         "alpha_strain", "alpha_contraction", "beta_peak", "beta_drop", "beta_contraction")


def load_claims(paper_dir) -> list:
    """paper/claims.yaml, checked: every claim names one of TESTS (TranscriptionError naming the file)."""
    path = os.path.join(paper_dir, "claims.yaml")
    where = os.path.relpath(path)
    data = read_paper_yaml(path)
    if not isinstance(data, dict) or not isinstance(data.get("claims"), list) or not data["claims"]:
        raise TranscriptionError(f"{where}: needs a non-empty list 'claims'")
    seen = set()
    for k, c in enumerate(data["claims"]):
        if not isinstance(c, dict):
            raise TranscriptionError(f"{where}: claims[{k}]: must be a mapping (id section printed reading test)")
        missing = [f for f in ("id", "section", "printed", "reading", "test") if not isinstance(c.get(f), str)]
        if missing:
            raise TranscriptionError(f"{where}: claims[{k}] ({c.get('id')}): missing or not text: {', '.join(missing)}")
        if c["test"] not in TESTS:
            raise TranscriptionError(f"{where}: claim {c['id']}: test = {c['test']!r}: must be one of {' '.join(TESTS)}")
        if c["id"] in seen:
            raise TranscriptionError(f"{where}: claim {c['id']}: id given twice")
        seen.add(c["id"])
    return data["claims"]


def _p(base, alpha, beta, k2s, kL_ratio):
    """A parameter set of the sweeps: the constants of `base`, the stiffnesses by the rules of Sec. 4."""
    return {**base, **sec4_rules(k2s, alpha, beta, kL_ratio)}


SEC3 = {}
#: _at_breakage results of one evaluate_claims call (the sweeps of several claims share their points)
_SEEN = {}


def _at_breakage(mod, p, choices):
    key = (id(mod), tuple(sorted((k, v) for k, v in p.items() if not k.startswith("_"))),
           tuple(sorted(choices.items())))
    if key not in _SEEN:
        _SEEN[key] = _breakage_quantities(mod, p, choices)
    return _SEEN[key]


def _breakage_quantities(mod, p, choices):
    r = evaluate(mod, p, choices)
    if r.Delta_b is None:
        return None
    path = closed_form_path(p, SEC3, r)  # the paper's route through Sec. 3
    sig_b, sig_a = -path[1]["sigma_d"], -path[2]["sigma_d"]
    D = -r.Delta_b  # signed Delta < 0
    eps1 = -r.K1e * D / (2 * p["R"])  # (44): u_x(3) / 2R with u_x(3) = -u = -K1e Delta
    eps2 = r.K2e * D / (2 * p["R"])  # (45): u_y(3) / 2R
    return {"F_b": r.F_b, "drop": (r.F_b - r.F_after) if r.F_after is not None else None, "Delta_b": r.Delta_b,
            "eps2_b": eps2, "eps1_b": eps1, "eps2_mag": abs(eps2), "contraction": -(eps1 + eps2) / 2,
            # the other reading of (44): lateral expansion counted positive (disc 3 on the right)
            "contraction_alt": -(-eps1 + eps2) / 2, "K1e": r.K1e,
            "sigma_peak": sig_b, "sigma_drop": sig_b - sig_a,
            "criterion": r.criterion}


def _monotone(mod, base, which, key, sign, fixed, k2s, kL_ratio, choices):
    """Is `key` at breakage increasing (sign=+1) or decreasing (-1) along alpha or beta?"""
    grid = ALPHAS if which == "alpha" else BETAS
    vals = []
    for g in grid:
        a, b = (g, fixed) if which == "alpha" else (fixed, g)
        res = _at_breakage(mod, _p(base, a, b, k2s, kL_ratio), choices)
        vals.append(np.nan if res is None or res[key] is None else res[key])
    vals = np.array(vals)
    ok = sign * np.diff(vals) > 0
    good = [(grid[i], grid[i + 1]) for i in range(len(ok)) if ok[i]]
    return vals, ok, good, grid


def _pairs(mod, base, sets, key):
    out = {}
    for label, p in sets.items():
        res = _at_breakage(mod, p, base["_choices"])
        out[label] = None if res is None else res[key]
    return out


def _trend_claim(mods, base, which, key, sign, fixed, k2s, pair_sets, proxy=""):
    lines, verdicts = [], {}
    for label, mod in mods.items():
        pairs = _pairs(mod, base, pair_sets, key)
        names = list(pairs)
        v0, v1 = pairs[names[0]], pairs[names[1]]
        at_paper = (v0 is not None and v1 is not None and sign * (v1 - v0) > 0)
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
        verdicts[label] = verdict
        lines.append(f"{label}: {key} = {_fmt(v0)} ({names[0]}) -> {_fmt(v1)} ({names[1]}): "
                     f"{'as claimed' if at_paper else 'NOT as claimed'} at the paper's values; "
                     f"monotone {'increase' if sign > 0 else 'decrease'} {where}")
    if proxy:
        lines.append(proxy)
    return verdicts, lines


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


def evaluate_claims(claims, derived_mod, printed_mod, config):
    """Every claim of paper/claims.yaml at the parameter sets of config `figures` (Fig. 5, the alpha
    pair of Fig. 6, the beta pair of Fig. 7) and over sweeps of alpha (at Fig. 6's beta and k2s) and of
    beta (at Fig. 7's alpha and k2s); stresses along the paper's route through Sec. 3 (config sec3)."""
    SEC3.clear()
    SEC3.update(config["sec3"])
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
            ent.update(verdict=verdicts, evidence=lines)
        elif t in ("alpha_peak", "alpha_drop", "alpha_strain", "alpha_contraction"):
            key = {"alpha_peak": "sigma_peak", "alpha_drop": "sigma_drop", "alpha_strain": "eps2_mag",
                   "alpha_contraction": "contraction"}[t]
            proxy = STRESS_NOTE if t in ("alpha_peak", "alpha_drop") else (
                "strain at breakage |eps2| = K2e Delta_b / 2R ((45)); K2e barely changes, so it follows Delta_b"
                if t == "alpha_strain" else "contraction = -(eps1 + eps2)/2 at breakage, strains of (44)-(45)")
            v, lines = _trend_claim(mods, {**base}, "alpha", key, +1, beta6, k2s6, alpha_sets, proxy)
            if t in ("alpha_peak", "alpha_drop"):
                vf, lf = _trend_claim(mods, {**base}, "alpha", "F_b" if t == "alpha_peak" else "drop", +1, beta6,
                                      k2s6, alpha_sets)
                lines += [f"force counterpart: {x}" for x in lf]
                ent["force_verdict"] = vf
            if t == "alpha_contraction":
                v2, l2 = _trend_claim(mods, {**base}, "alpha", "contraction_alt", +1, beta6, k2s6, alpha_sets)
                lines += [f"other reading of (44) (lateral expansion positive): {x}" for x in l2]
                ent["verdict_other_reading_of_44"] = v2
            ent.update(verdict=v, evidence=lines)
        elif t in ("beta_peak", "beta_drop", "beta_contraction"):
            key = {"beta_peak": "sigma_peak", "beta_drop": "sigma_drop", "beta_contraction": "contraction"}[t]
            sign = -1 if t == "beta_contraction" else +1
            proxy = STRESS_NOTE if t != "beta_contraction" else "contraction = -(eps1 + eps2)/2 at breakage"
            v, lines = _trend_claim(mods, {**base}, "beta", key, sign, alpha7, k2s7, beta_sets, proxy)
            if t != "beta_contraction":
                vf, lf = _trend_claim(mods, {**base}, "beta", "F_b" if t == "beta_peak" else "drop", +1, alpha7,
                                      k2s7, beta_sets)
                lines += [f"force counterpart: {x}" for x in lf]
                ent["force_verdict"] = vf
            if t == "beta_contraction":
                v2, l2 = _trend_claim(mods, {**base}, "beta", "contraction_alt", sign, alpha7, k2s7, beta_sets)
                lines += [f"other reading of (44) (lateral expansion positive): {x}" for x in l2]
                ent["verdict_other_reading_of_44"] = v2
            ent.update(verdict=v, evidence=lines)
        else:
            ent.update(verdict={"derived": "unverifiable"}, evidence=[f"no evaluation named {t!r}"])
        out.append(ent)
    return out
