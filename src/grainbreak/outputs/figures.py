"""The paper's figures drawn from their data files (matplotlib only; never sympy, never a solver):
Fig. 5 (force-displacement: closed forms, solver, our LAMMPS DEM run) and Figs. 6, 7 (Sec. 3
stress-strain and volumetric strain, one column per route).

Every breakage is marked on every curve: a filled marker just before it, an open one just after,
and a short label (the criterion)."""

from __future__ import annotations

import textwrap

import numpy as np

from .figdata import QUANTITIES, fig5_dem_differences
from .mpl import plt, save, tight_layout

__all__ = ["plot_fig5", "plot_sec3", "fig5_caption"]


def _mark(ax, x, y, ib, color, label, marker="o", dxy=(6, 6), size=6, at=0):
    """The breakage of one curve: filled marker before, open (larger) marker after, a short label
    beside the marker before (at=0) or after (at=1) breakage."""
    if ib is None:
        return
    i, j = ib if isinstance(ib, (list, tuple)) else (ib, ib + 1)
    ax.plot([x[i]], [y[i]], marker=marker, ms=size, color=color, ls="none", zorder=5)
    ax.plot([x[j]], [y[j]], marker=marker, ms=size + 2.5, mfc="none", mew=1.1, color=color, ls="none", zorder=5)
    if label:
        k = (i, j)[at]
        ax.annotate(label, (x[k], y[k]), xytext=dxy, textcoords="offset points", fontsize=6.5, color=color,
                    ha="left" if dxy[0] >= 0 else "right", va="bottom" if dxy[1] >= 0 else "top")


def _curve(ax, x, y, ib, color, lw, ls="-", label=None):
    """A curve through breakage: the rise, the jump at breakage (thin), the branch after (dashed)."""
    if ib is None:
        ax.plot(x, y, color=color, lw=lw, ls=ls, label=label)
        return
    i, j = ib
    ax.plot(x[:i + 1], y[:i + 1], color=color, lw=lw, ls=ls, label=label)
    ax.plot(x[i:j + 1], y[i:j + 1], color=color, lw=0.6, ls="-", alpha=0.7)
    if len(x) > j + 1:
        ax.plot(x[j:], y[j:], color=color, lw=lw * 0.8, ls=(0, (4, 2)) if ls == "-" else ls)


def fig5_caption(data, dem):
    """The LAMMPS - derived differences (and LAMMPS - solver with the DEM's conventions) in words."""
    d = fig5_dem_differences(data, dem)

    def row(against):
        parts = []
        for q, (sym, unit, _) in QUANTITIES.items():
            v = d[against][q]
            parts.append(f"{sym} {v[0]:+.4g} {unit} ({100 * v[1]:+.2f} %)" if v else f"{sym}: n/a")
        return ", ".join(parts)

    return (f"Our DEM (LAMMPS) − derived closed form: {row('derived')}.  LAMMPS − solver with the DEM's "
            f"conventions: {row('solver')}.")


def plot_fig5(data, dem, pdf_path, png_path):
    """Fig. 5 from results/data/fig5.json (closed forms, solver) and the DEM run of the same set
    (results/dem/<set>.json): force-displacement, and the DEM's difference from the solver."""
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 6.2), gridspec_kw={"width_ratios": [2.1, 1]})
    um = 1e6
    style = {"derived": dict(color="C0", lw=2.0, ls="-"), "printed": dict(color="C3", lw=1.4, ls="--")}
    marker = {"derived": "o", "printed": "s"}
    for label, s in data["sets"].items():
        r = s["result"]
        x = [pt[0] * um for pt in s["points"]]
        y = [pt[1] for pt in s["points"]]
        text = (f"closed form, {label} equations: Δ_b = {r['Delta_b'] * um:.3f} µm, F_b = {r['F_b']:.3f} N → "
                f"{r['F_after']:.3f} N") if r["Delta_b"] else f"closed form, {label}: no breakage"
        ax.plot(x, y, label=text, **style[label])
        if r["Delta_b"]:
            _mark(ax, x, y, 1, style[label]["color"], f"{label}: breaks ({r['criterion']})", marker[label],
                  dxy=(-9, 0) if label == "printed" else (9, 0), at=1)
    sv = data["solver"]
    x = [pt[0] * um for pt in sv["points"]]
    y = [pt[1] for pt in sv["points"]]
    b = sv["breakage"]
    ax.plot(x, y, color="C2", lw=1.4, ls="-.", label=f"solver, exact event path ({sv['rotations']} rotations, broken "
            f"contacts: {sv['broken_tension']})" + (f": F after = {b['F_after']:.3f} N" if b else ""))
    if b:
        _mark(ax, x, y, sv["break_index"], "C2", f"solver: breaks ({b['criterion']} at {b['contact']})", "D",
              dxy=(9, 2), at=1)
    lc = dem["lammps_curve"]
    xl = [q[0] * um for q in lc]
    yl = [q[1] for q in lc]
    lb = dem["lammps"]["breakage"]
    sc = dem["solver_curve"]
    ax.plot([q[0] * um for q in sc], [q[1] for q in sc], color="0.35", lw=0.9, ls=":",
            label="solver with the DEM's conventions (new contacts unstretched, no tension)")
    ax.plot(xl, yl, color="k", lw=0, marker=".", ms=3.0, markevery=6,
            label=f"our DEM (LAMMPS {dem['lammps_version']}) of the same assembly" +
                  (f": Δ_b = {lb['Delta_b'] * um:.3f} µm, F_b = {lb['F_b']:.3f} N → {lb['F_after']:.3f} N" if lb else ""))
    if lb:
        i = [q[2] for q in lc].index("before")
        _mark(ax, xl, yl, (i, i + 1), "k", f"DEM: breaks ({lb['criterion']} at {lb['contact']})", "v", dxy=(9, -6),
              at=1)
    ax.set_xlim(0, data["delta_max"] * um)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("Δ, downward displacement of disc 4 (µm)")
    ax.set_ylabel("F, force on disc 4 (N)")
    p = data["parameters"]
    ax.set_title(f"Fig. 5 reproduced: α = {p['k1s'] / p['k2s']:g}, β = {p['k2n'] / p['k2s']:g}, "
                 f"k2s = {p['k2s']:.3g} N/m, kL = {p['kL']:.3g} N/m", fontsize=9)
    ax.legend(fontsize=6.5, loc="upper left", bbox_to_anchor=(0.0, -0.11), ncol=1, frameon=False)
    c = dem["comparison"]
    R = dem["parameters"]["R"]
    pre = c["pre_curve"]
    bx.plot(np.array(pre["Delta"]) * um, pre["rel"], color="k", lw=1.0, label="before breakage: secant F/Δ")
    if "post_curve" in c:
        bx.plot(np.array(c["post_curve"]["Delta"]) * um, c["post_curve"]["rel"], color="C2", lw=1.0,
                label="after breakage: F")
    xx = np.linspace(0, dem["dmax"], 50)
    bx.plot(xx * um, -0.1 * xx / R, color="0.5", lw=0.8, ls=":", label="±0.1 Δ/R (finite-displacement geometry)")
    bx.plot(xx * um, 0.1 * xx / R, color="0.5", lw=0.8, ls=":")
    if lb:
        bx.axvline(lb["Delta_b"] * um, color="k", lw=0.5, ls="--")
    bx.axhline(0, color="0.8", lw=0.6)
    lo = max(abs(v) for v in pre["rel"][len(pre["rel"]) // 10:] + [0.1 * dem["dmax"] / R]) * 2
    bx.set_ylim(-lo, lo)
    bx.set_xlim(0, dem["dmax"] * um)
    bx.set_xlabel("Δ (µm)")
    bx.set_ylabel("(LAMMPS − solver) / solver")
    bx.set_title("Our DEM against the solver with its conventions\n(first increments: start-up transient)",
                 fontsize=8)
    bx.legend(fontsize=6, loc="lower left")
    note = textwrap.fill(fig5_caption(data, dem), 200) + "\n" + textwrap.fill(data["note"], 200)
    fig.text(0.01, 0.01, note + f"\nChoices: {data['choices']}", fontsize=5.8, va="bottom")
    tight_layout(fig, rect=(0, 0.09, 1, 1))
    save(fig, pdf_path, png_path, dpi=150)


def _x(pts):
    return [-pt["eps2"] * 1e3 for pt in pts]


def plot_sec3(data, pdf_path, png_path):
    """Figs. 6, 7: one column per route, same axes -- the closed form with the derived equations, with
    the printed ones, the exact event-driven solver through (56) and through the average stress of
    disc 3's cell; stress-strain above, volumetric strain below (with an inset of its lateral part on
    its own scale; the solver's two stresses share one strain path)."""
    vary = "alpha" if data["figure"] == "fig6" else "beta"
    sym = "α" if vary == "alpha" else "β"
    rot = data["solver"]["rotations"]
    sec3 = data["sec3"]
    gauge = {"2R": "2R", "sqrt3R": "√3R"}[sec3["eps2_gauge"]]
    cols = (("closed_derived", "sigma_d", "closed form, derived equations (ω = 0):\nσ_d of (56)"),
            ("closed_printed", "sigma_d", "closed form, printed equations (ω = 0):\nσ_d of (56)"),
            ("solver", "sigma_d", f"solver, exact event path ({rot} rotations):\nσ_d of (56)"),
            ("solver", "sigma_d_avg", f"solver, exact event path ({rot} rotations):\naverage stress (1/V) Σ f l"))
    fig, axes = plt.subplots(2, 4, figsize=(16, 8.6), sharex=True)
    for a in axes[0, 1:]:
        a.sharey(axes[0, 0])
    for a in axes[1, 1:3]:
        a.sharey(axes[1, 0])
    sets = list(data["sets"].items())
    xmax = max(max(_x(s[k]["points"]) or [0]) for _, s in sets for k, _, _ in cols)
    for col, (key, q, title) in enumerate(cols):
        ax = axes[0, col]
        vx = axes[1, col] if col < 3 else None
        ins = vx.inset_axes([0.56, 0.07, 0.42, 0.31]) if vx is not None else None
        for k, (name, s) in enumerate(sets):
            color = f"C{k}"
            tag = f"{sym} = {s[vary]:g}"
            r = s[key]
            pts, ib, b = r["points"], r["break_index"], r["breakage"]
            if not pts:
                continue
            x = _x(pts)
            crit = (b or {}).get("criterion")
            lab = (crit + (f" at {b['contact']}" if b.get("contact") else "")) if crit else "no breakage"
            off = (7, -9) if k % 2 == 0 else (-7, 7)
            if ib and x[ib[0]] > 0.7 * xmax:  # near the right edge: the label to the left
                off = (-7, off[1])
            y = [-pt[q] for pt in pts]
            _curve(ax, x, y, ib, color, 1.8, label=tag)
            _mark(ax, x, y, ib, color, f"breaks: {lab}", "o", dxy=off)
            if vx is None:
                continue
            yv = [-pt["eps_v"] * 1e3 for pt in pts]
            _curve(vx, x, yv, ib, color, 1.6, label=tag)
            _mark(vx, x, yv, ib, color, f"breaks: {lab}", "o", dxy=(-7, 7) if k % 2 == 0 else (7, -9))
            yl = [(-pt["eps_v"] + pt["eps2"] / 2) * 1e3 for pt in pts]
            _curve(ins, x, yl, ib, color, 1.1)
            _mark(ins, x, yl, ib, color, "", "o", size=3.5)
        ax.set_title(title, fontsize=8.5)
        ax.legend(fontsize=6.5, loc="lower right")
        if vx is not None:
            ins.set_title("lateral part −ε_v + ε₂/2 = −ε₁/2 (‰)", fontsize=6)
            ins.tick_params(labelsize=5.5)
            ins.axhline(0, color="0.8", lw=0.5)
            ins.set_xlim(0, xmax * 1.04)
            vx.set_xlabel(f"−ε₂ = −u_y(3)/{gauge} (‰), axial strain at disc 3", fontsize=8)
            vx.legend(fontsize=6.5, loc="upper left")
    axes[0, 0].set_xlim(0, xmax * 1.04)
    axes[0, 0].set_ylim(bottom=0)
    axes[1, 0].set_ylim(bottom=0)
    axes[0, 0].set_ylabel("−σ_d = (σ₁ − σ₂)/2 (N/m, 2-D)")
    axes[1, 0].set_ylabel({"half_trace": "−ε_v = −(ε₁ + ε₂)/2 (‰)\nSec. 4's definition, contraction positive",
                           "trace": "−ε_v = −(ε₁ + ε₂) (‰)\nareal strain, contraction positive"}[sec3["volumetric_strain"]])
    axes[0, 3].set_xlabel("−ε₂ (‰)")
    axes[0, 3].xaxis.set_tick_params(labelbottom=True)
    num = "6" if data["figure"] == "fig6" else "7"
    fig.suptitle(f"Fig. {num} reproduced: {sym} varied — one column per route, same axes; stress–strain (top), "
                 "volumetric strain (bottom)", fontsize=10)
    note = axes[1, 3]
    note.axis("off")
    why = [
        "How to read it",
        "• Breakage: filled marker just before, open ring just after, labelled with the criterion (and, for the "
        "solver, the bond where it is met first). Dashed: the branch after breakage.",
        "• The closed form keeps the displacements at Δ_b, so only the stress drops. The solver re-equilibrates at "
        "the same Δ: disc 3 moves, and the element's strain jumps back (thin line).",
        "• Insets: −ε_v = −ε₂/2 + (−ε₁/2) with a small lateral part −ε₁/2, so at full scale every curve lies close "
        "to −ε₂/2 and the sets overlap; the insets show the lateral part on its own scale, where they differ.",
        "• The solver's two stresses share one strain path, so its volumetric panel is drawn once.",
        "• " + data["x_note"],
        "• Sec. 3 choices: " + ", ".join(f"{k} = {v}" for k, v in sec3.items()) + ".",
        "• The original curves are not available (the source text has no figure images).",
    ]
    note.text(0.0, 1.0, "\n".join(textwrap.fill(t, 62, subsequent_indent="  ") for t in why), fontsize=6.6,
              va="top", ha="left", transform=note.transAxes)
    tight_layout(fig, rect=(0, 0, 1, 0.96))
    save(fig, pdf_path, png_path, dpi=150)
