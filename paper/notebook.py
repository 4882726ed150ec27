# ---
# jupyter:
#   jupytext:
#     formats: py:percent,ipynb
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # grainbreak: a guided tour of the re-derivation
#
# This notebook walks through the executable re-derivation of
#
# > Liu En-long, Liu Ming-xing, Chen Sheng-shui, Fu Zhong-zhi (2015). *Micromechanical modeling of
# > grain breakage based on thermomechanics and micropolar theory.* CJGE 37(2):276-283.
#
# It **computes nothing of the model itself**: every number and figure below is read from the
# artefacts the Snakemake pipeline builds (`results/errata/errata.json`, `results/data/fig{5,6,7}.json`,
# `results/benchmarks/work_precision.json`, `results/figures/*.png`). The pipeline runs this notebook
# (rule `notebook`); to explore it in Jupyter, open `paper/notebook.py` (paired with an `.ipynb` by
# jupytext). The environment variable `GRAINBREAK_RESULTS` points it at a results folder
# (default `results`, relative to the repository root).

# %%
import json
import os
from collections import Counter
from pathlib import Path

from IPython.display import Image, Markdown, display

RESULTS = Path(os.environ.get("GRAINBREAK_RESULTS", "results"))


def load(rel):
    with open(RESULTS / rel) as fh:
        return json.load(fh)


def table(header, rows):
    """A Markdown table (rendered as HTML by nbconvert, readable as text in the .ipynb)."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c).replace("|", "\\|").replace("\n", " ") for c in r) + " |"
              for r in rows]
    return Markdown("\n".join(lines))


errata = load("errata/errata.json")
fig5 = load("data/fig5.json")
fig6 = load("data/fig6.json")
fig7 = load("data/fig7.json")
wp = load("benchmarks/work_precision.json")
print("results folder:", RESULTS)
print("paper:", errata["paper"])

# %% [markdown]
# ## 1. The model: six discs
#
# Six equal discs of radius $R$. Discs 2, 3 and 4 are bonded into one grain; disc 1 lies below it,
# discs 5 and 6 are lateral supports held by springs $k^L$ (18). Disc 4 is pushed down by a
# displacement $\Delta$. Before breakage the bonded contacts 4-3, 4-2 and 3-2 carry normal, shear
# and rolling stiffnesses $k_1^n, k_1^s, k_1^m$ (13), (16); the contacts with disc 1, and every
# contact after breakage, carry $k_2^n, k_2^s, k_2^m$ (14), (15), (17), with Coulomb-type caps
# ($\mu^s$ on sliding, $\mu^m$ on rolling). A bond breaks when its normal force, shear force or
# moment reaches the strengths $C_N$, $C_S$ or $M_C$.
#
# ## 2. The derivation
#
# The pipeline (rule `derive`) builds the geometry and the contact laws (13)-(22) in sympy, writes
# the free energy $\psi$, solves the equilibrium of the grain for the elastic displacements
# $u = K_1^e\Delta$, $v = K_2^e\Delta$ (35), the force $F(\Delta)$, the displacement $\Delta_b$ at which
# each breakage criterion is met, and the rotation $\theta_b$ and force just after breakage (38)-(43).
# It writes the result as strings, LaTeX and generated numpy code; the printed equations are then
# checked item by item against it. Here we only read the outcome.

# %%
params = fig5["parameters"]
display(table(["parameter", "value (SI)"], sorted(params.items())))
print("modelling choices:", fig5["choices"])

# %% [markdown]
# ## 3. Fig. 5: derived against printed
#
# The Fig. 5 parameter set through the derived closed form and through the paper's printed
# (34)-(37), (41), (43). The last column is (printed − derived) / derived.

# %%
der, pri = fig5["sets"]["derived"]["result"], fig5["sets"]["printed"]["result"]
rows = []
for q in ("K1e", "K2e", "Delta_b", "F_b", "F_after", "theta_b"):
    d, p = der.get(q), pri.get(q)
    pct = "" if d in (None, 0) or p is None else f"{100 * (p - d) / d:+.2f} %"
    rows.append([q, "" if d is None else f"{d:.6g}", "" if p is None else f"{p:.6g}", pct])
display(table(["quantity", "derived", "printed", "printed vs derived"], rows))
print("breakage criterion: derived", der["criterion"], "/ printed", pri["criterion"])
for v in der.get("validity", []):
    print("validity note:", v)

# %% [markdown]
# ## 4. The errata
#
# Every printed equation item gets one status. `consistent` agrees with the derivation,
# `unverifiable` has nothing in the model to check it against; every other status is an erratum.

# %%
summary = errata["summary"]
counts = Counter(e["status"] for e in errata["entries"])
assert counts == Counter({k: v for k, v in summary["counts"].items() if v}), "errata.json is inconsistent"
display(table(["status", "items"], sorted(counts.items(), key=lambda kv: -kv[1])))
print(f"{summary['entries']} items, {summary['equations_covered']} equations covered, "
      f"{summary['errata']} errata")

# %% [markdown]
# The errata, with their status and their impact on the numbers (the impact text is the
# pipeline's own: `results/errata/impact.json`, from the report's job).

# %%
NOT_ERRATA = ("consistent", "unverifiable")


def impact_text(e):
    imp = e.get("impact")
    if not imp:
        return "-"
    text = imp.get("note") or imp.get("scope") or ""
    if imp.get("largest_percent"):
        text += f" (largest change {imp['largest_percent']:+.2f} %)"
    if imp.get("changes_figure"):
        text += "; changes " + ", ".join(imp["changes_figure"])
    return text


rows = [[e["id"], e["item"], e["status"], impact_text(e)]
        for e in errata["entries"] if e["status"] not in NOT_ERRATA]
assert len(rows) == summary["errata"]
display(table(["eq.", "item", "status", "impact"], rows))

# %% [markdown]
# The testable statements of Sec. 2.4 and Sec. 4, with the verdict under the derived and the printed
# equations:

# %%
display(table(["claim", "derived", "printed"],
              [[cid, v.get("derived", "-"), v.get("printed", "-")] for cid, v in sorted(summary["claims"].items())]))

# %% [markdown]
# ## 5. Figures 5-7
#
# Fig. 5: force against displacement of disc 4: the derived and the printed closed forms, the exact
# event path of the solver, and our DEM (LAMMPS) simulation of the same assembly, with their differences.

# %%
display(Image(filename=str(RESULTS / "figures" / "fig5.png")))

# %% [markdown]
# Figs. 6 and 7: deviatoric stress and volumetric strain against axial strain (Sec. 3), with the
# stiffness ratio $\alpha$ (Fig. 6) and $\beta$ (Fig. 7) varied. Breakage points per set:

# %%
rows = []
for fig in (fig6, fig7):
    for name, s in sorted(fig["sets"].items()):
        b = s["closed_derived"]["breakage"]
        rows.append([fig["figure"], name, s["alpha"], s["beta"], b["criterion"],
                     f"{b['Delta_b']:.4g}", f"{b['F_b']:.4g}", f"{b['F_after']:.4g}"])
display(table(["figure", "set", "alpha", "beta", "criterion", "Delta_b", "F_b", "F_after"], rows))
display(Image(filename=str(RESULTS / "figures" / "fig6.png")))
display(Image(filename=str(RESULTS / "figures" / "fig7.png")))

# %% [markdown]
# ## 6. Accuracy against the 50-digit reference
#
# The errors of the closed form, the event-driven path and the fixed-step solver against the
# 50-digit mpmath reference. The run times of the same benchmark (`results/benchmarks/work_precision.*`)
# are not shown here: they vary from run to run, and this notebook, like every artefact of the build
# but the timings, is byte-reproducible (`results/manifest.json`).

# %%
def fmt(x):
    return "-" if x is None else f"{x:.2g}"


display(table(["solver", "setting", "err Delta_b", "err F_b", "err curve"],
              [[r["solver"], r["setting"], fmt(r["err_Delta_b"]), fmt(r["err_F_b"]), fmt(r["err_curve"])]
               for r in wp["rows"]]))
print("error targets met:", {k: v for k, v in wp["meets"].items() if "error" in k})
print("timings: results/benchmarks/work_precision.json (not reproduced here)")
