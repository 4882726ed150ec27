"""The other figures, drawn from their data files: the work-precision plot, a parameter study's
figure, the LAMMPS cross-check (matplotlib only)."""

from __future__ import annotations

import math

import numpy as np

from .mpl import plt, save

__all__ = ["plot_work_precision", "plot_study", "plot_crosscheck"]


def plot_work_precision(data, pdf_path, png_path):
    """Error against run time (log-log), and the fixed-step solver's error against its step size."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.4))
    floor = 1e-17
    for k, solver in enumerate(dict.fromkeys(r["solver"] for r in data["rows"])):
        rows = [r for r in data["rows"] if r["solver"] == solver]
        err = [max(v for v in (r["err_Delta_b"], r["err_F_b"], r["err_F_after"], r["err_curve"]) if v is not None)
               for r in rows]
        ax1.loglog([r["time_s"] for r in rows], [max(e, floor) for e in err], marker="os^v"[k % 4],
                   ls="-" if len(rows) > 1 else "none", label=solver)
    ax1.axvline(1e-3, color="grey", lw=0.6, ls=":")
    ax1.axhline(1e-12, color="grey", lw=0.6, ls=":")
    ax1.set_xlabel("median wall time per call (s), warm, in-process")
    ax1.set_ylabel("max relative error vs 50-digit reference")
    ax1.set_title("Fig. 5 set, rotations locked: Δ_b, F_b, F after, whole curve", fontsize=8)
    ax1.legend(fontsize=7)
    order = data["fixed_step_order"]["rows"]
    h = [r["h"] for r in order]
    ax2.loglog(h, [r["err_curve"] for r in order], "o-", label="fixed-step Newton: max curve error")
    ax2.loglog(h, [r["bound_first_order"] for r in order], "k--", lw=0.8,
               label="first-order bound |Δslope| h / 4 (theory)")
    ax2.set_xlabel("step h (m)")
    ax2.set_ylabel("max |F − F_exact| / max F")
    kinks = sorted({k for k in data["fixed_step_order"]["events"] if k not in ("start", "end", "re-equilibrated")
                    and not k.startswith("breakage")})
    ax2.set_title(f"{order[0]['set']}, rotations free; kinks between nodes: {', '.join(kinks)}", fontsize=8)
    ax2.legend(fontsize=7)
    thr = data["throughput"]
    fig.text(0.01, 0.01, f"Vectorized closed form: {thr['sets_per_s']:.3g} breakage points per second "
             f"({thr['n']} sets). Timings vary between runs and machines (2 cores here).", fontsize=7)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    save(fig, pdf_path, png_path, dpi=150)


def plot_study(name, study, rows, curves, pdf_path, png_path):
    """A study's figure: lines (one parameter), a map (two), or the curves of each value."""
    keys = list(study["vary"])
    title = f"study {name}: {' and '.join(keys)} varied around {study['base']} ({study['route']} route)"
    if study["plot"] == "map":
        xs = sorted({r[keys[0]] for r in rows})
        ys = sorted({r[keys[1]] for r in rows})
        fig, axes = plt.subplots(1, 4, figsize=(15, 3.8))
        for ax, (q, label) in zip(axes, (("Delta_b", "Δ_b (m)"), ("F_b", "F_b (N)"),
                                          ("rel_drop", "relative drop (F_b − F_after)/F_b"),
                                          ("criterion_code", "governing: 0 tension, 1 shear, −1 none"))):
            Z = np.full((len(ys), len(xs)), np.nan)
            for r in rows:
                v = r.get(q)
                if isinstance(v, (int, float)) and v is not None and math.isfinite(v):
                    Z[ys.index(r[keys[1]]), xs.index(r[keys[0]])] = v
            m = ax.pcolormesh(xs, ys, Z, shading="nearest", cmap="viridis")
            ax.set_yscale("log" if all(y > 0 for y in ys) and max(ys) / min(ys) > 10 else "linear")
            ax.set_xlabel(keys[0])
            ax.set_ylabel(keys[1])
            ax.set_title(label, fontsize=8)
            fig.colorbar(m, ax=ax)
    elif study["plot"] == "lines":
        x = [r[keys[0]] for r in rows]
        fig, axes = plt.subplots(1, 4, figsize=(15, 3.6))
        for ax, (q, label) in zip(axes, (("Delta_b", "Δ_b (m)"), ("F_b", "F_b (N)"), ("F_after", "F after (N)"),
                                          ("rel_drop", "relative drop"))):
            ax.plot(x, [r.get(q) if r.get(q) is not None else np.nan for r in rows], "o-", ms=3)
            if isinstance(x[0], (int, float)) and min(x) >= 0 and max(x) > 0:
                pos = [v for v in x if v > 0]
                if min(x) > 0 and max(x) / min(x) > 50:
                    ax.set_xscale("log")
                elif min(x) == 0 and max(pos) / min(pos) > 50:  # 0 beside a log range: linear near 0
                    ax.set_xscale("symlog", linthresh=min(pos))
            ax.set_xlabel(keys[0])
            ax.set_title(label, fontsize=8)
    else:
        fig, ax = plt.subplots(figsize=(6.4, 4.6))
        for r, c in zip(rows, curves):
            if not c:
                continue
            if study["plot"] == "force_displacement":
                ax.plot(np.array(c["Delta"]) * 1e6, c["F"], label=f"{keys[0]} = {r[keys[0]]}")
                ax.set_xlabel("Δ (µm)")
                ax.set_ylabel("F (N)")
            else:
                ax.plot(-np.array(c["eps2"]) * 1e3, -np.array(c["sigma_d"]), label=f"{keys[0]} = {r[keys[0]]}")
                ax.set_xlabel("−ε₂ (‰)")
                ax.set_ylabel("−σ_d (N/m)")
        ax.legend(fontsize=7)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    save(fig, pdf_path, png_path, dpi=130)


def plot_crosscheck(rec, pdf_path, png_path):
    """The LAMMPS cross-check: F(Delta) of both, and their difference against 0.1 Delta/R."""
    R = rec["parameters"]["R"]
    lc = rec["lammps_curve"]
    sc = np.array(rec["solver_curve"])
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.2))
    ax.plot(sc[:, 0] * 1e6, sc[:, 1], color="C0", lw=2.2, label="grainbreak solver (free rotations)")
    Dl = np.array([q[0] for q in lc])
    Fl = np.array([q[1] for q in lc])
    ax.plot(Dl * 1e6, Fl, color="C3", lw=1.0, ls="--", marker=".", ms=2.5, label=f"LAMMPS {rec['lammps_version']}")
    ax.set_xlabel("Δ, downward displacement of disc 4 (µm)")
    ax.set_ylabel("F, force on disc 4 (N)")
    ax.set_xlim(0, rec["dmax"] * 1e6)
    ax.set_ylim(bottom=0)
    c = rec["comparison"]
    txt = (f"K (Δ→0): {c['K_rel']:+.1e}   Δ_b: {c.get('Delta_b_rel', float('nan')):+.1e}\n"
           f"F_b: {c.get('F_b_rel', float('nan')):+.1e}   F after: {c.get('F_after_rel', float('nan')):+.1e}\n"
           f"post-breakage rms: {c.get('post_rel_rms', float('nan')):.1e}   (LAMMPS − solver) / solver")
    ax.text(0.02, 0.97, txt, transform=ax.transAxes, va="top", fontsize=7, family="monospace")
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title("Six-disc assembly: LAMMPS (bpm/rotational + granular) vs solver", fontsize=9)
    pre = c["pre_curve"]
    bx.plot(np.array(pre["Delta"]) / R * 1e3, pre["rel"], color="C3", lw=1.2, label="before breakage: secant K")
    if "post_curve" in c:
        post = c["post_curve"]
        bx.plot(np.array(post["Delta"]) / R * 1e3, post["rel"], color="C2", lw=1.2, label="after breakage: F")
    x = np.linspace(0, rec["dmax"] / R, 50)
    bx.plot(x * 1e3, -0.1 * x, color="k", lw=0.8, ls=":", label="∓0.1 Δ/R (finite-displacement geometry)")
    bx.plot(x * 1e3, 0.1 * x, color="k", lw=0.8, ls=":")
    bx.set_xlabel("Δ/R (×10⁻³)")
    bx.set_ylabel("(LAMMPS − solver) / solver")
    lo = max(abs(v) for v in pre["rel"][len(pre["rel"]) // 10:] + [0.1 * rec["dmax"] / R]) * 2
    bx.set_ylim(-lo, lo)
    bx.axhline(0, color="0.7", lw=0.6)
    bx.legend(fontsize=7, loc="lower left")
    bx.set_title("Relative difference (the first increments: start-up transient)", fontsize=9)
    fig.tight_layout()
    save(fig, pdf_path, png_path, dpi=150)
