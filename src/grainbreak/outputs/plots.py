"""The other figures, drawn from their data files: the work-precision plot, a parameter study's
figure, the LAMMPS cross-check (matplotlib only)."""

from __future__ import annotations

import math
import textwrap

import numpy as np

from .mpl import plt, save, tight_layout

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
    tight_layout(fig, rect=(0, 0.05, 1, 1))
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
    tight_layout(fig, rect=(0, 0, 1, 0.94))
    save(fig, pdf_path, png_path, dpi=130)


def _fmt(v, spec="+.1e"):
    return "—" if v is None else (f"{v:{spec}}" if isinstance(v, float) else str(v))


def plot_crosscheck(rec, pdf_path, png_path):
    """The LAMMPS cross-check at every paper set (results/crosscheck/lammps.json): per set F(Delta) of
    both, their relative difference against 0.1 Delta/R, and sigma_d of disc 3's cell (DEM, the
    solver's average stress, (56) on the solver's state); the table below."""
    sets = rec["sets"]
    n = len(sets)
    fig, axes = plt.subplots(3, n, figsize=(3.5 * n, 11.5), squeeze=False)
    for k, (name, r) in enumerate(sets.items()):
        ax, bx, cx = axes[:, k]
        R = r["parameters"]["R"]
        um = 1e6
        sc = np.array(r["solver_curve"])
        ax.plot(sc[:, 0] * um, sc[:, 1], color="C0", lw=2.0, label="solver (DEM's conventions)")
        lc = r["lammps_curve"]
        Dl = np.array([q[0] for q in lc]) * um
        Fl = np.array([q[1] for q in lc])
        ax.plot(Dl, Fl, color="C3", lw=0, marker=".", ms=2.0, label=f"LAMMPS {r['lammps_version']}")
        lb, sb = r["lammps"]["breakage"], r["solver"]["breakage"]
        for b, color, mk, dy in ((sb, "C0", "o", -22), (lb, "C3", "v", -12)):
            if b:
                ax.plot([b["Delta_b"] * um], [b["F_b"]], marker=mk, color=color, ms=5, ls="none")
                ax.plot([b["Delta_b"] * um], [b["F_after"]], marker=mk, color=color, ms=7, mfc="none", ls="none")
                ax.annotate(f"breaks: {b['criterion']} at {b['contact']}", (b["Delta_b"] * um, b["F_b"]),
                            xytext=(-4, dy), textcoords="offset points", fontsize=6, color=color, ha="right")
        p = r["parameters"]
        ax.set_title(f"{name}: α = {p['k1s'] / p['k2s']:g}, β = {p['k2n'] / p['k2s']:g}, k2s = {p['k2s']:.3g} N/m",
                     fontsize=8)
        ax.set_xlim(0, r["dmax"] * um)
        ax.set_ylim(bottom=0)
        ax.set_xlabel("Δ (µm)", fontsize=7)
        ax.legend(fontsize=6, loc="lower right")
        c = r["comparison"]
        pre = c["pre_curve"]
        bx.plot(np.array(pre["Delta"]) / R * 1e3, pre["rel"], color="C3", lw=1.1, label="before breakage: secant F/Δ")
        if "post_curve" in c:
            bx.plot(np.array(c["post_curve"]["Delta"]) / R * 1e3, c["post_curve"]["rel"], color="C2", lw=1.1,
                    label="after breakage: F")
        x = np.linspace(0, r["dmax"] / R, 50)
        bx.plot(x * 1e3, -0.1 * x, color="k", lw=0.7, ls=":", label="±0.1 Δ/R (geometry)")
        bx.plot(x * 1e3, 0.1 * x, color="k", lw=0.7, ls=":")
        bx.axhline(0, color="0.8", lw=0.6)
        vals = pre["rel"][len(pre["rel"]) // 10:] + (c.get("post_curve") or {}).get("rel", []) + [0.1 * r["dmax"] / R]
        lo = 1.3 * max(abs(v) for v in vals)
        bx.set_ylim(-lo, lo)
        bx.set_xlabel("Δ/R (×10⁻³)", fontsize=7)
        bx.legend(fontsize=5.5, loc="lower left")
        cs = r["cell_stress"]
        Dc = np.array(cs["curve"]["Delta"]) * um
        cx.plot(Dc, -np.array(cs["curve"]["dem"]), color="C3", lw=0, marker=".", ms=2.0,
                label="DEM: (1/V) Σ f l, LAMMPS's forces")
        Ds = np.array(cs["solver_curve"]["Delta"]) * um
        cx.plot(Ds, -np.array(cs["solver_curve"]["average"]), color="C0", lw=1.6, label="solver: (1/V) Σ f l")
        cx.plot(Ds, -np.array(cs["solver_curve"]["eq56"]), color="C1", lw=1.2, ls="--", label="solver: (56)")
        cx.set_xlim(0, r["dmax"] * um)
        cx.set_ylim(bottom=0)
        cx.set_xlabel("Δ (µm)", fontsize=7)
        cx.legend(fontsize=5.5, loc="lower right")
        for a in (ax, bx, cx):
            a.tick_params(labelsize=6.5)
    axes[0, 0].set_ylabel("F, force on disc 4 (N)")
    axes[1, 0].set_ylabel("(LAMMPS − solver) / solver")
    axes[2, 0].set_ylabel("−σ_d of disc 3's cell (N/m)")
    cols = ("set", "criterion", "sliding_before_breakage", "Delta_b_rel", "F_b_rel", "F_after_rel", "post_rel_rms",
            "geometric_estimate", "cell_before_vs_average", "cell_before_vs_eq56", "cell_after_vs_average",
            "cell_after_vs_eq56", "rate_max", "scaling_ratio_F_after")
    heads = ("set", "criterion LAMMPS | solver", "slides before", "Δ_b", "F_b", "F after", "F after rms",
             "0.1Δ_b/R", "σ_d bef. vs avg", "bef. vs (56)", "aft. vs avg", "aft. vs (56)", "rate", "×f ratio")
    widths = (14, 27, 14, 9, 9, 9, 11, 9, 16, 13, 12, 13, 9, 9)
    lines = [" ".join(f"{h:>{w}}" for h, w in zip(heads, widths))]
    for row in rec["table"]:
        cells = [_fmt(row[c], ".3g" if c == "scaling_ratio_F_after" else "+.1e") for c in cols]
        lines.append(" ".join(f"{v:>{w}}" for v, w in zip(cells, widths)))
    note = ("(LAMMPS − solver)/solver, relative; σ_d: DEM (1/V) Σ f l against the solver's average stress and "
            "against (56) on the solver's state; rate: largest move of Δ_b, F_b, F after at half the loading rate "
            "(quasi-static); ×f ratio: F after difference at ×1 over that with every stiffness ×f (geometric "
            "differences shrink by about f).")
    fig.text(0.01, 0.01, "\n".join(lines) + "\n" + textwrap.fill(note, 200), fontsize=6.3, family="monospace",
             va="bottom")
    fig.suptitle("Our DEM (LAMMPS: bpm/rotational bonds, granular contacts) against the solver at every paper set",
                 fontsize=10)
    tight_layout(fig, rect=(0, 0.09, 1, 0.97))
    save(fig, pdf_path, png_path, dpi=120)
