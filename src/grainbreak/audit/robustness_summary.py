"""Verdicts over the box (grainbreak.audit.robustness): for every verdict of the errata report -- each
claim (derived, printed, force counterpart), each validity finding at each paper set, the Fig. 5 numbers
-- the share of the box in which it holds, the value at our choices, and the unknowns that decide it.

Box verdict: the verdict itself where it is the same at every evaluable point ("holds", "partial" =
holds only in part of the paper's alpha / beta range, "fails"; for a finding "holds" = present),
otherwise "depends".  The deciding unknowns are ranked by a first-order (correlation-ratio) index
S_i = Var(E[Y | X_i]) / Var(Y) of Y = 1 where the verdict is ours, from the sample itself (X_i binned:
its levels, or `bins` equal-width bins of its range in its own scale; the estimator is biased upwards
by about (bins - 1) / n, 0.003 for 8 bins and 2048 points), and by the one-at-a-time scan: does
changing that unknown alone, from our choices, change the verdict?
"""

from __future__ import annotations

import math
from collections import Counter

import numpy as np

from .robustness import dimensions

__all__ = ["VERDICT_ORDER", "items", "summarize", "sentence"]

VERDICT_ORDER = ("holds", "partial", "fails", "unverifiable")
NUMBERS = ("Delta_b", "F_b", "F_after", "theta_b", "drop", "printed_vs_derived_pct")
#: a number counts as moved by an unknown of the one-at-a-time scan beyond this relative change
MOVED = 1e-9


def items(rows):
    """The verdict columns of the rows (claims, findings) and the Fig. 5 columns, each once, sorted."""
    keys = sorted({k for r in rows for k in r if k.startswith(("claim|", "finding|", "fig5|"))})
    return keys


def _bins(spec, values, nbins):
    if isinstance(spec, list):
        labels = [str(v) for v in spec]
        return np.array([labels.index(str(v)) for v in values]), labels
    (kind, (a, b)), = spec.items()
    f = (lambda x: math.log10(x)) if kind == "log" else (lambda x: x)
    lo, hi = f(a), f(b)
    idx = np.array([min(int((f(v) - lo) / (hi - lo) * nbins), nbins - 1) for v in values])
    edges = [a + (b - a) * j / nbins if kind == "lin" else 10 ** (lo + (hi - lo) * j / nbins) for j in range(nbins + 1)]
    return idx, [f"[{edges[j]:.3g}, {edges[j + 1]:.3g}]" for j in range(nbins)]


def _first_order(y, idx, nlev):
    var = float(np.var(y))
    if var <= (1e-12 * float(np.max(np.abs(y)))) ** 2:  # constant up to roundoff
        return 0.0
    means = np.array([y[idx == j].mean() if np.any(idx == j) else y.mean() for j in range(nlev)])
    w = np.array([np.mean(idx == j) for j in range(nlev)])
    return float(np.sum(w * (means - y.mean()) ** 2) / var)


def _value(row, key):
    v = row.get(key)
    if key.startswith("finding|"):
        return "holds" if v else "fails"
    return v


def _category(key):
    if key.startswith("finding|"):
        return "finding"
    if key.startswith("claim|"):
        return "claim"
    return "fig5_number" if key.split("|")[1] in NUMBERS else "fig5_category"


def summarize(rows, ours_row, oat, rob):
    """One summary per item.  rows: the sample's rows; ours_row: the row at our choices; oat: [(unknown,
    row)] of the one-at-a-time scan; rob: config `robustness`."""
    dims = dimensions(rob["box"])
    ok = [r for r in rows if r["status"] == "ok"]
    not_ok = Counter(r["status"] for r in rows if r["status"] != "ok")
    bins = {k: _bins(spec, [r[k] for r in ok], rob["bins"]) for k, spec in dims}
    out = {}
    for key in items(rows + [ours_row]):
        cat = _category(key)
        vals = [_value(r, key) for r in ok]
        mine = _value(ours_row, key)
        ent = {"item": key, "kind": cat, "ours": mine, "n": len(ok)}
        oat_changes = {}
        for k, r in oat:
            if r["status"] == "ok" and _differs(_value(r, key), mine, cat):
                oat_changes.setdefault(k, []).append([r[k], _value(r, key)])
        if cat == "fig5_number":
            x = np.array([np.nan if v is None else v for v in vals], dtype=float)
            fin = np.isfinite(x)
            ent.update({"min": float(np.nanmin(x)) if fin.any() else None,
                        "max": float(np.nanmax(x)) if fin.any() else None,
                        "quantiles_5_50_95": [float(q) for q in np.nanpercentile(x, [5, 50, 95])] if fin.any() else None,
                        "share_within_1pct_of_ours": None if mine in (None, 0) else
                        float(np.mean(np.abs(x[fin] / mine - 1) <= 0.01)) if fin.any() else None,
                        "share_undefined": float(np.mean(~fin))})
            y = np.where(fin, x, np.nanmean(x) if fin.any() else 0.0)
        else:
            shares = Counter("—" if v is None else str(v) for v in vals)
            ent["shares"] = {k: v / len(ok) for k, v in sorted(shares.items())}
            uniform = len(shares) == 1
            ent["box_verdict"] = next(iter(shares)) if uniform else "depends"
            y = np.array([1.0 if str(v) == str(mine) else 0.0 for v in vals])
        ranking = []
        for k, _ in dims:
            idx, labels = bins[k]
            s = _first_order(y, idx, len(labels))
            per = {}
            if cat != "fig5_number":
                for j, lab in enumerate(labels):
                    sel = [str(v) for v, i in zip(vals, idx) if i == j]
                    if sel:
                        c = Counter(sel)
                        per[lab] = {v: n / len(sel) for v, n in sorted(c.items())}
            ranking.append({"unknown": k, "first_order": round(s, 4), "changes_alone": k in oat_changes,
                            "oat": oat_changes.get(k, []), "by_level": per})
        ranking.sort(key=lambda d: (-d["first_order"], not d["changes_alone"], d["unknown"]))
        ent["deciding"] = ranking
        if cat != "fig5_number" and ent["box_verdict"] == "depends":
            ent["region"] = {str(v): _region(ok, vals, str(v), dims) for v in ent["shares"]}
        ent["sentence"] = sentence(ent)
        out[key] = ent
    return {"items": out, "n": len(rows), "n_evaluable": len(ok), "not_evaluable": dict(not_ok)}


def _differs(a, b, cat):
    if cat != "fig5_number" or a is None or b is None:
        return str(a) != str(b)
    return abs(a - b) > MOVED * max(abs(a), abs(b))


def _region(ok, vals, verdict, dims):
    """Where in the box the points with this verdict lie: per unknown, the levels they take (if not all)
    or the 2.5-97.5 % range of their values (if it covers < 80 % of the box's range, in its own scale)."""
    sel = [r for r, v in zip(ok, vals) if str(v) == verdict]
    out = {}
    for k, spec in dims:
        xs = [r[k] for r in sel]
        if isinstance(spec, list):
            levels = [v for v in spec if sum(1 for x in xs if str(x) == str(v)) >= max(1, 0.02 * len(xs))]
            if len(levels) < len(spec):
                out[k] = levels
        else:
            (kind, (a, b)), = spec.items()
            f = np.log10 if kind == "log" else (lambda x: x)
            lo, hi = np.percentile(xs, [2.5, 97.5])
            if (f(hi) - f(lo)) < 0.8 * (f(b) - f(a)):
                out[k] = [float(f"{lo:.3g}"), float(f"{hi:.3g}")]
    return out


def _describe(region):
    parts = []
    for k, v in region.items():
        if v and isinstance(v[0], float) and len(v) == 2 and not isinstance(v[0], str):
            parts.append(f"{k} in [{v[0]:g}, {v[1]:g}]")
        else:
            parts.append(f"{k} = {' or '.join(map(str, v))}")
    return " and ".join(parts)


def _pct(x):
    return f"{100 * x:.1f} %"


def _where(ent, verdict):
    """Where in the box `verdict` is found (ent['region'])."""
    reg = (ent.get("region") or {}).get(verdict)
    return f", where {_describe(reg)}" if reg else ""


def sentence(ent):
    """The plain-language verdict of one item over the box."""
    if ent["kind"] == "fig5_number":
        if ent["min"] is None:
            return "undefined in the whole box"
        dec = [d for d in ent["deciding"] if d["first_order"] >= 0.05 or d["changes_alone"]]
        return (f"ours {ent['ours']:.4g}; over the box {ent['min']:.4g} .. {ent['max']:.4g} (5-95 %: "
                f"{ent['quantiles_5_50_95'][0]:.4g} .. {ent['quantiles_5_50_95'][2]:.4g}); within 1 % of ours in "
                f"{_pct(ent['share_within_1pct_of_ours'] or 0.0)} of the box"
                + (f"; decided by {', '.join(_rank(d, 'it') for d in dec[:3])}" if dec else "; no unknown moves it"))
    sh, ours = ent["shares"], str(ent["ours"])
    word = {"holds": "present", "fails": "absent"} if ent["kind"] == "finding" else {}
    w = lambda v: word.get(v, v)  # noqa: E731
    if ent["box_verdict"] != "depends":
        return f"{w(ent['box_verdict'])} in the whole box ({ent['n']} points)"
    parts = ", ".join(f"{w(v)} in {_pct(x)}" for v, x in sorted(sh.items(), key=lambda t: -t[1]))
    dec = [d for d in ent["deciding"] if d["first_order"] >= 0.05 or d["changes_alone"]]
    text = f"depends: {parts} of the box; at our choices {w(ours)}"
    if dec:
        text += f"; decided by {', '.join(_rank(d) for d in dec[:3])}"
    if ours != "holds" and sh.get("holds", 0) > 0:
        text += f"; {w(ours)} at our choices but {w('holds')} in {_pct(sh['holds'])} of the box" + _where(ent, "holds")
    other = [v for v in sh if v not in (ours, "holds")]
    text += "".join(f"; {w(v)} in {_pct(sh[v])}" + _where(ent, v) for v in other if _where(ent, v))
    return text


def _rank(d, what="the verdict"):
    return f"{d['unknown']} (S = {d['first_order']:.2f}{', alone it changes ' + what if d['changes_alone'] else ''})"
