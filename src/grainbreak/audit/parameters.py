"""The audit of the Sec. 4 parameters: each listed parameter against its printed value, relation,
unit, or its absence (then our named choice)."""

from __future__ import annotations

import math

from .entry import make_entry

__all__ = ["parameter_entries"]


def parameter_entries(printed_params: dict, config: dict) -> list:
    """The entries of the Sec. 4 parameters: each listed parameter of paper/parameters.yaml (`printed_params`)
    against its printed value, relation and unit, or our named choice (config) where it is printed twice or not at
    all; then the unit of mu^L sigma^L in (18), and one entry per figure set."""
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
            out.append(make_entry("params", "mu_m", "duplicate", f"mu^m = {vals} (printed twice in one sentence)",
                              f"we choose mu_m = {ch['mu_m']:g} (choices.mu_m); it enters only the moment cap of (17) "
                              "after breakage. The impact entry shows what the other value changes",
                              corrected=f"mu^m = {ch['mu_m']:g} (our choice)"))
        elif sym in ("kL", "muL_sigmaL") and not rows and not rel:
            chosen = (f"kL = {ch['kL_over_k2s']:g} k2s (choices.kL_over_k2s)" if sym == "kL"
                      else f"mu^L sigma^L = {ch['muL_sigmaL']:g} N/m (choices.muL_sigmaL)")
            out.append(make_entry("params", sym, "missing", f"{sym}: listed among the 14 parameters, no value printed",
                              f"we choose {chosen}", corrected=chosen))
        elif sym == "M_C":
            r = rows[0]
            out.append(make_entry("params", "M_C", "unit", f"M_C = {r['value']:g} {r['unit']}",
                              "M_C bounds the moment M = k1m R^2 dw of (16): [N/m][m^2][1] = N*m, not N/m. We read "
                              f"M_C = {pc['M_C']:g} N*m. Under the paper's kinematics no moment acts before breakage, "
                              "so the moment criterion is never reached and M_C changes no result of the closed form",
                              corrected=f"M_C = {pc['M_C']:g} N*m", dimension="N*m"))
        elif rows:
            r = rows[0]
            cfg_val = pc.get(sym)
            ok = cfg_val is not None and math.isclose(float(cfg_val), float(r["value"]))
            out.append(make_entry("params", sym, "consistent" if ok else "inconsistent",
                              f"{sym} = {r['value']:g} {r['unit']}".strip(),
                              "used as printed (config paper_constants)" if ok else "config differs from the print"))
        elif rel:
            r = rel[0]
            note = ""
            if sym == "k1m":
                note = ("printed k1m = alpha k2s; with k2m = k2s this equals alpha k2m, the analogue of k1n = "
                        "alpha k2n and k1s = alpha k2s: consistent either way")
            out.append(make_entry("params", sym, "consistent", f"{sym} = {r['relation']}",
                              note or "used as printed (grainbreak.model.parameters.resolve)"))
    out.append(make_entry("params", "muL_sigmaL_unit", "unit",
                      "(18): F^L capped at R mu^L sigma^L with sigma^L 'the maximum stress' of the lateral discs",
                      "R [m] times a stress [N/m^2] is N/m, not the force N of k^L (du)^L: the cap needs a line load, "
                      "or a length squared. We take mu^L sigma^L in N/m so that R mu^L sigma^L is a force",
                      dimension="N vs N/m"))
    for name, spec in printed_params.get("figure_sets", {}).items():
        parts = [f"{k} = {v['value']}" for k, v in spec.items() if isinstance(v, dict)]
        out.append(make_entry("params", f"{name}_set", "consistent", f"{name}: " + ", ".join(parts),
                          f"transcribed into config parameter_sets ({', '.join(config['parameter_sets'])})"))
    return out
