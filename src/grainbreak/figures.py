"""Figure data and drawing (matplotlib only; never sympy).

The force-displacement curve of the closed form is piecewise linear, so it is stored and drawn
from its event points: the origin, the breakage point, the drop to F_after.
"""

from __future__ import annotations

NOT_AVAILABLE = ("The test data and DEM curves of the original Fig. 5 are not available "
                 "(the source text has no figure images); only the model is drawn. The closed form ends at "
                 "breakage: the rise, and the drop to the force just after breakage (43).")


def curve_points(res, d_max=None):
    """Event points (push, force) of a Breakage result: rise to breakage, drop at breakage."""
    if res.Delta_b is None:
        d = d_max or 0.0
        return [[0.0, 0.0], [d, res.k_pre * d]]
    pts = [[0.0, 0.0], [res.Delta_b, res.F_b]]
    if res.F_after is not None:
        pts.append([res.Delta_b, res.F_after])
    return pts


def fig5_data(derived_mod, printed_mod, p, choices, delta_max_over_delta_b=1.25):
    from .closedform import breakage

    out = {"parameters": p, "choices": choices, "note": NOT_AVAILABLE, "sets": {}}
    for label, mod in (("derived", derived_mod), ("printed", printed_mod)):
        res = breakage(mod, p, choices, label)
        out["sets"][label] = {"result": res.to_dict(), "points": curve_points(res)}
    dbs = [s["result"]["Delta_b"] for s in out["sets"].values() if s["result"]["Delta_b"]]
    out["delta_max"] = delta_max_over_delta_b * max(dbs) if dbs else None
    return out


def _reproducible(fig):
    import matplotlib

    matplotlib.rcParams["svg.hashsalt"] = "grainbreak"
    return {"pdf": {"metadata": {"CreationDate": None, "ModDate": None, "Producer": "grainbreak"}},
            "png": {"metadata": {"Software": "grainbreak"}}}


def plot_fig5(data, pdf_path, png_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    style = {"derived": dict(color="C0", lw=2.0, ls="-", marker="o"),
             "printed": dict(color="C3", lw=1.4, ls="--", marker="s", mfc="none")}
    for label, s in data["sets"].items():
        r = s["result"]
        x = [pt[0] * 1e6 for pt in s["points"]]
        y = [pt[1] for pt in s["points"]]
        text = (f"{label} equations: {r['criterion'] or 'no'} breakage at Δ_b = {r['Delta_b'] * 1e6:.3f} µm, "
                f"F_b = {r['F_b']:.3f} N → {r['F_after']:.3f} N") if r["Delta_b"] else f"{label}: no breakage"
        ax.plot(x, y, label=text, **style[label])
    ax.set_xlim(0, data["delta_max"] * 1e6)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("Δ, downward displacement of disc 4 (µm)")
    ax.set_ylabel("F, force on disc 4 (N)")
    p = data["parameters"]
    ax.set_title(f"Fig. 5 reproduced: α = {p['k1s'] / p['k2s']:g}, β = {p['k2n'] / p['k2s']:g}, "
                 f"k2s = {p['k2s']:.3g} N/m, kL = {p['kL']:.3g} N/m", fontsize=9)
    ax.legend(fontsize=7, loc="upper left")
    fig.text(0.01, 0.01, data["note"] + f"\nChoices: {data['choices']}", fontsize=5.5, va="bottom")
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    meta = _reproducible(fig)
    fig.savefig(pdf_path, **meta["pdf"])
    fig.savefig(png_path, dpi=150, **meta["png"])
    plt.close(fig)
