"""Figure data and drawing (matplotlib only; never sympy).

The force-displacement curve of the closed form is piecewise linear, so it is stored and drawn
from its event points: the origin, the breakage point, the drop to F_after.
"""

from __future__ import annotations

import math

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


def _save(fig, pdf_path, png_path, dpi):
    """PDF and PNG of a figure, without dates or hash salts (byte-reproducible), then closed."""
    import matplotlib.pyplot as plt

    meta = _reproducible(fig)
    fig.savefig(pdf_path, **meta["pdf"])
    fig.savefig(png_path, dpi=dpi, **meta["png"])
    plt.close(fig)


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
    import textwrap

    fig.text(0.01, 0.01, textwrap.fill(data["note"], 150) + f"\nChoices: {data['choices']}", fontsize=5.5,
             va="bottom")
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    _save(fig, pdf_path, png_path, dpi=150)


# ------------------------------------------------------------------- Figs. 6 and 7 (Sec. 3)
SEC3_X_NOTE = ("x-axis: -eps2 = -u_y(3)/2R, the axial (vertical) compressive strain of the element through "
               "disc 3 (45) -- the strain conjugate to the loading direction; the paper does not name its x-axis.")
SEC3_KEYS = ("Delta", "eps1", "eps2", "eps_v", "sigma_d", "sigma_d_avg", "X_t_43", "X_t_13")


def _slim(points):
    return [{k: float(pt[k]) for k in SEC3_KEYS} for pt in points]


def sec3_data(cfg, fig, derived_mod, printed_mod):
    """Every number Fig. 6 or 7 draws: per parameter set the paper's route (closed form, derived and
    printed equations) and the mechanical route (incremental solver), through Sec. 3."""
    from .closedform import breakage
    from .homogenization import along_curve, check_sec3, closed_form_path
    from .params import resolve, resolve_choices
    from .solver import solve

    sec3 = check_sec3(cfg.get("sec3") or {})
    sol = {"rotations": "free", "steps": 200, "dmax_over_delta_b": 1.6, **(cfg.get("solver") or {})}
    choices = resolve_choices(cfg)
    out = {"figure": fig, "sec3": sec3, "solver": sol, "choices": choices, "x_note": SEC3_X_NOTE, "sets": {}}
    for name in cfg["figures"][fig]["parameter_sets"]:
        p = resolve(cfg, name)
        entry = {"parameters": p, "alpha": p["k1s"] / p["k2s"], "beta": p["k2n"] / p["k2s"]}
        for label, mod in (("derived", derived_mod), ("printed", printed_mod)):
            res = breakage(mod, p, choices, label)
            entry[f"closed_{label}"] = {"breakage": {k: getattr(res, k) for k in
                                                     ("criterion", "Delta_b", "F_b", "F_after", "theta_b")},
                                        "points": _slim(closed_form_path(p, sec3, res)),
                                        "validity": res.validity}
        ref = entry["closed_derived"]["breakage"]["Delta_b"] or 1e-5
        curve = solve(p, dmax=sol["dmax_over_delta_b"] * ref, steps=sol["steps"], rotations=sol["rotations"],
                      broken_tension=choices["broken_contact_tension"])
        pts = _slim(along_curve(curve, sec3))
        entry["solver"] = {"breakage": curve.breakage and {k: curve.breakage[k] for k in
                                                           ("criterion", "Delta_b", "F_b", "F_after")},
                           "points": pts, "max_residual": float(curve.residual.max())}
        out["sets"][name] = entry
    return out


def plot_sec3(data, pdf_path, png_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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
    ax1.set_xlabel("−ε₂ (‰), axial compressive strain at disc 3")
    ax1.set_ylabel("−σ_d = (σ₁ − σ₂)/2 (N/m, 2-D; (56))")
    ax2.set_xlabel("−ε₂ (‰)")
    ax2.set_ylabel("−ε_v = −(ε₁ + ε₂)/2 (‰), contraction positive")
    ax1.set_xlim(left=0)
    ax2.set_xlim(left=0)
    ax1.legend(fontsize=6, loc="upper left")
    num = "6" if data["figure"] == "fig6" else "7"
    fig.suptitle(f"Fig. {num} reproduced: {'α' if vary == 'alpha' else 'β'} varied — stress–strain (left) and "
                 "volumetric strain (right)", fontsize=10)
    sec3 = data["sec3"]
    fig.text(0.01, 0.01, data["x_note"] + f"\nSec. 3 choices: N = {sec3['contacts_per_particle']}, V = "
             f"{sec3['cell_area']}, stiffness in (56): {sec3['stiffness_in_56']}, X from {sec3['tangential_from']}, "
             f"eps1 of (44): {sec3['eps1_sign']}. The original curves are not available (no figure images).",
             fontsize=6, va="bottom")
    fig.tight_layout(rect=(0, 0.07, 1, 0.95))
    _save(fig, pdf_path, png_path, dpi=150)


def plot_work_precision(data, pdf_path, png_path):
    """Error against run time (log-log), and the fixed-step solver's error against its step size."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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
    _save(fig, pdf_path, png_path, dpi=150)


def plot_study(name, study, rows, curves, pdf_path, png_path):
    """A study's figure: lines (one parameter), a map (two), or the curves of each value."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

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
            if isinstance(x[0], (int, float)) and min(x) > 0 and max(x) / min(x) > 50:
                ax.set_xscale("log")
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
    _save(fig, pdf_path, png_path, dpi=130)


def plot_crosscheck(rec, pdf_path, png_path):
    """The LAMMPS cross-check: F(Delta) of both, and their difference against 0.1 Delta/R."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    R = rec["parameters"]["R"]
    lc = rec["lammps_curve"]
    sc = np.array(rec["solver_curve"])
    lb = rec["lammps"]["breakage"]
    Fb = lb["F_b"] if lb else float(np.max(sc[:, 1]))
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
    _save(fig, pdf_path, png_path, dpi=150)
