"""The paper's figures drawn from their data files (matplotlib only; never sympy, never a solver):
Fig. 5 (force-displacement) and Figs. 6, 7 (Sec. 3 stress-strain and volumetric strain)."""

from __future__ import annotations

import textwrap

from .mpl import plt, save

__all__ = ["plot_fig5", "plot_sec3"]


def plot_fig5(data, pdf_path, png_path):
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
    fig.text(0.01, 0.01, textwrap.fill(data["note"], 150) + f"\nChoices: {data['choices']}", fontsize=5.5,
             va="bottom")
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    save(fig, pdf_path, png_path, dpi=150)


def plot_sec3(data, pdf_path, png_path):
    vary = "alpha" if data["figure"] == "fig6" else "beta"
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.6))
    routes = (("closed_derived", dict(ls="-", lw=2.0, marker="o", ms=4), "closed form, derived"),
              ("closed_printed", dict(ls="--", lw=1.3, marker="s", ms=4, mfc="none"), "closed form, printed"),
              ("solver", dict(ls="-.", lw=1.0), f"solver ({data['solver']['rotations']} rotations)"))
    for k, (name, s) in enumerate(data["sets"].items()):
        color = f"C{k}"
        tag = f"{'α' if vary == 'alpha' else 'β'} = {s[vary]:g}"
        for key, style, label in routes:
            pts = s[key]["points"]
            x = [-pt["eps2"] * 1e3 for pt in pts]
            ax1.plot(x, [-pt["sigma_d"] for pt in pts], color=color, label=f"{tag}: {label}", **style)
            ax2.plot(x, [-pt["eps_v"] * 1e3 for pt in pts], color=color, **style)
        pts = s["solver"]["points"]
        ax1.plot([-pt["eps2"] * 1e3 for pt in pts], [-pt["sigma_d_avg"] for pt in pts], color=color, ls=":",
                 lw=1.0, label=f"{tag}: solver, average stress (1/V) Σ f l")
    sec3 = data["sec3"]
    gauge = {"2R": "2R", "sqrt3R": "√3R"}[sec3["eps2_gauge"]]
    ax1.set_xlabel(f"−ε₂ = −u_y(3)/{gauge} (‰), axial compressive strain at disc 3")
    ax1.set_ylabel("−σ_d = (σ₁ − σ₂)/2 (N/m, 2-D; (56))")
    ax2.set_xlabel("−ε₂ (‰)")
    ax2.set_ylabel({"half_trace": "−ε_v = −(ε₁ + ε₂)/2 (‰)\nSec. 4's definition, contraction positive",
                    "trace": "−ε_v = −(ε₁ + ε₂) (‰)\nareal strain, contraction positive"}[sec3["volumetric_strain"]])
    ax1.set_xlim(left=0)
    ax2.set_xlim(left=0)
    ax1.legend(fontsize=6, loc="upper left")
    num = "6" if data["figure"] == "fig6" else "7"
    fig.suptitle(f"Fig. {num} reproduced: {'α' if vary == 'alpha' else 'β'} varied — stress–strain (left) and "
                 "volumetric strain (right)", fontsize=10)
    choices = textwrap.fill("Sec. 3 choices: " + ", ".join(f"{k} = {v}" for k, v in sec3.items())
                            + ". The original curves are not available (no figure images).", 210)
    fig.text(0.01, 0.01, data["x_note"] + "\n" + choices, fontsize=6, va="bottom")
    fig.tight_layout(rect=(0, 0.09, 1, 0.95))
    save(fig, pdf_path, png_path, dpi=150)
