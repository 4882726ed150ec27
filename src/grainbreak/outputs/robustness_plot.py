"""The robustness figure (results/robustness/robustness.{pdf,png}): for every verdict, the share of the
box in which it holds / is partial / fails (our choice's verdict marked), and the first-order index of
every unknown; the Fig. 5 numbers as their range over the box relative to our value."""

from __future__ import annotations

import numpy as np

from .mpl import plt, save, tight_layout

__all__ = ["plot_robustness", "COLORS"]

COLORS = {"holds": "#3a9d5d", "True": "#3a9d5d", "partial": "#e0a030", "fails": "#c8453c", "False": "#c8453c"}


def _label(key):
    parts = key.split("|")
    if parts[0] == "claim":
        return " ".join(parts[1:])
    if parts[0] == "finding":
        return f"{parts[1]}: {parts[2]}"
    return " ".join(parts)


def plot_robustness(summary, unknowns, pdf_path, png_path):
    """summary: grainbreak.audit.robustness_summary.summarize(...); unknowns: the box's names, in order."""
    it = summary["items"]
    cat = [k for k, e in it.items() if e["kind"] != "fig5_number"]
    num = [k for k, e in it.items() if e["kind"] == "fig5_number"]
    h = 0.16 * len(cat) + 2.5
    fig = plt.figure(figsize=(15, h))
    gs = fig.add_gridspec(2, 3, width_ratios=[2.2, 1.4, 1.6], height_ratios=[len(cat), max(len(num), 1) * 0.9])
    ax = fig.add_subplot(gs[0, 0])
    y = np.arange(len(cat))[::-1]
    for yi, k in zip(y, cat):
        left = 0.0
        for v, share in sorted(it[k]["shares"].items(), key=lambda t: ("holds", "True", "partial", "fails",
                                                                        "False").index(t[0])
                               if t[0] in ("holds", "True", "partial", "fails", "False") else 9):
            ax.barh(yi, share, left=left, color=COLORS.get(v, "#999999"), height=0.8)
            left += share
        ours = str(it[k]["ours"])
        ax.text(1.01, yi, f"ours: {ours}", va="center", fontsize=6, color=COLORS.get(ours, "k"))
    ax.set_yticks(y)
    ax.set_yticklabels([_label(k) for k in cat], fontsize=6)
    ax.set_xlim(0, 1)
    ax.set_xlabel("share of the box (green: holds / present, orange: partial, red: fails / absent)")
    ax.set_title(f"verdicts over the box ({summary['n_evaluable']} of {summary['n']} points evaluable)", fontsize=9)
    ax2 = fig.add_subplot(gs[0, 1:])
    S = np.array([[next(d["first_order"] for d in it[k]["deciding"] if d["unknown"] == u) for u in unknowns]
                  for k in cat])
    im = ax2.imshow(S, aspect="auto", cmap="Greys", vmin=0, vmax=1)
    for i, k in enumerate(cat):
        for j, u in enumerate(unknowns):
            d = next(d for d in it[k]["deciding"] if d["unknown"] == u)
            if d["changes_alone"]:
                ax2.plot(j, i, "o", ms=3, mfc="none", mec="tab:blue")
    ax2.set_xticks(range(len(unknowns)))
    ax2.set_xticklabels(unknowns, rotation=40, ha="right", fontsize=7)
    ax2.set_yticks([])
    ax2.set_title("first-order index S of each unknown (o: changing it alone, from our choices, changes the verdict)",
                  fontsize=8)
    fig.colorbar(im, ax=ax2, fraction=0.03)
    ax3 = fig.add_subplot(gs[1, :2])
    rows = [k for k in num if it[k]["min"] is not None and it[k]["ours"] not in (None, 0) and "pct" not in k]
    for i, k in enumerate(rows):
        e = it[k]
        lo, q5, q50, q95, hi = (e["min"], *e["quantiles_5_50_95"], e["max"])
        f = lambda x: x / e["ours"]  # noqa: E731
        ax3.plot([f(lo), f(hi)], [i, i], color="0.6", lw=1)
        ax3.plot([f(q5), f(q95)], [i, i], color="k", lw=3)
        ax3.plot(1.0, i, "d", color="tab:red", ms=4)
    ax3.set_yticks(range(len(rows)))
    ax3.set_yticklabels([_label(k) for k in rows], fontsize=6)
    ax3.set_xlabel("value / our value (grey: min..max, black: 5-95 %, red: ours)")
    ax3.set_title("Fig. 5 numbers over the box", fontsize=9)
    ax4 = fig.add_subplot(gs[1, 2])
    if rows:
        S2 = np.array([[next(d["first_order"] for d in it[k]["deciding"] if d["unknown"] == u) for u in unknowns]
                       for k in rows])
        ax4.imshow(S2, aspect="auto", cmap="Greys", vmin=0, vmax=1)
        ax4.set_xticks(range(len(unknowns)))
        ax4.set_xticklabels(unknowns, rotation=40, ha="right", fontsize=6)
        ax4.set_yticks([])
        ax4.set_title("first-order index", fontsize=8)
    tight_layout(fig)
    save(fig, pdf_path, png_path, dpi=110)
