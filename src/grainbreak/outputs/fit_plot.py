"""The figure of a curve fit (grainbreak.verify.fit): data, the fitted event path, residuals."""

from __future__ import annotations

import numpy as np

from .mpl import plt, save, tight_layout

__all__ = ["plot_fit"]


def plot_fit(out, pdf_path, png_path):
    """out: the result of grainbreak.verify.fit.fit."""
    c = out["curve"]
    D, F, Fm = (np.array(c[k]) for k in ("Delta", "F", "F_model"))
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True, gridspec_kw={"height_ratios": [3, 1.3]})
    ax1.plot(np.array(c["path_Delta"]) * 1e6, c["path_F"], "-", color="tab:blue", lw=1.2, label="fitted model (event path)")
    ax1.plot(D * 1e6, F, "o", ms=3, mfc="none", color="k", label="data")
    ax1.set_ylabel("F (N)")
    vals = ", ".join(f"{k} = {v['value']:.5g}" + ("" if v["ci95"][0] is None else
                                                  f" [{v['ci95'][0]:.4g}, {v['ci95'][1]:.4g}]")
                     for k, v in out["values"].items())
    ax1.set_title(f"fit: {vals}", fontsize=8)
    ax1.legend(fontsize=8)
    for s in out["identifiability"]["sentences"]:
        ax1.text(0.01, 0.02, s[:140], transform=ax1.transAxes, fontsize=6, color="tab:red")
    ax2.axhline(0, color="0.6", lw=0.8)
    ax2.plot(D * 1e6, F - Fm, "o", ms=3, color="tab:red")
    ax2.set_ylabel("data − model (N)")
    ax2.set_xlabel("Δ (µm)")
    ax2.set_title(f"residual: rms {out['residual']['rms']:.3g} N, {out['residual']['n']} points", fontsize=8)
    tight_layout(fig)
    save(fig, pdf_path, png_path, dpi=130)
