"""The cross-check at every parameter set of the paper's figures (config `figures`,
grainbreak.model.parameters.figure_sets): the base runs and repeats of each set merged into
results/crosscheck/lammps.json (reproducible bytes), their wall times into lammps_timing.json, and
one table row per set: the differences of Delta_b, F_b and F after against the solver, the average
stress of disc 3's cell from the DEM's contact forces against (56) and against the solver's average
stress, and the quasi-static (rate) and geometric (stiffness scaling) checks."""

from __future__ import annotations

from ...model.parameters import ratios

__all__ = ["TABLE_COLUMNS", "merge", "merge_timing", "table_row"]

#: the table's columns: key -> what it is
TABLE_COLUMNS = {
    "set": "parameter set",
    "alpha": "k1s/k2s", "beta": "k2n/k2s",
    "criterion": "governing criterion at the bond where it is met first (LAMMPS | solver)",
    "sliding_before_breakage": "solver contacts that slide before breakage",
    "K_rel": "stiffness as Delta -> 0, (LAMMPS - solver)/solver",
    "Delta_b_rel": "Delta_b, (LAMMPS - solver)/solver", "F_b_rel": "F_b, (LAMMPS - solver)/solver",
    "F_after_rel": "F after breakage, (LAMMPS - solver)/solver",
    "post_rel_rms": "F after breakage, rms over the branch, relative",
    "geometric_estimate": "0.1 Delta_b / R, the expected size of a finite-displacement difference",
    "cell_before_vs_average": "sigma_d of disc 3's cell just before breakage: DEM (1/V) sum f l vs the solver's",
    "cell_before_vs_eq56": "the same, DEM vs (56) on the solver's state",
    "cell_after_vs_average": "just after breakage: DEM vs the solver's average stress",
    "cell_after_vs_eq56": "just after breakage: DEM vs (56)",
    "cell_pre_rms_vs_average": "rms over the branch before breakage: DEM vs the solver's average stress",
    "rate_max": "half the loading rate: largest move of Delta_b, F_b, F after (relative)",
    "scaling_ratio_F_after": "F after difference at x1 / at the stiffness x factor (geometric: about the factor)",
}


def _get(d, *keys):
    for k in keys:
        if not isinstance(d, dict) or d.get(k) is None:
            return None
        d = d[k]
    return d


def table_row(name, rec):
    """One set's row of the table (TABLE_COLUMNS) from its merged record."""
    c, cs = rec["comparison"], rec["cell_stress"]
    lb, sb = rec["lammps"]["breakage"], rec["solver"]["breakage"]
    r = ratios(rec["parameters"])
    rate = rec.get("rate_sensitivity") or {}
    moves = [abs(rate[k]) for k in ("Delta_b_rel", "F_b_rel", "F_after_rel") if rate.get(k) is not None]
    return {
        "set": name, "alpha": r["alpha"], "beta": r["beta"],
        "criterion": f"{lb['criterion']} {lb['contact']} | {sb['criterion']} {sb['contact']}" if lb and sb else None,
        "sliding_before_breakage": ", ".join(rec["solver"]["sliding_before_breakage"]) or "none",
        "K_rel": c.get("K_rel"), "Delta_b_rel": c.get("Delta_b_rel"), "F_b_rel": c.get("F_b_rel"),
        "F_after_rel": c.get("F_after_rel"), "post_rel_rms": c.get("post_rel_rms"),
        "geometric_estimate": c.get("geometric_estimate_at_breakage"),
        "cell_before_vs_average": _get(cs, "points", "before_breakage", "dem_vs_average"),
        "cell_before_vs_eq56": _get(cs, "points", "before_breakage", "dem_vs_eq56"),
        "cell_after_vs_average": _get(cs, "points", "after_breakage", "dem_vs_average"),
        "cell_after_vs_eq56": _get(cs, "points", "after_breakage", "dem_vs_eq56"),
        "cell_pre_rms_vs_average": _get(cs, "pre_rms", "dem_vs_average"),
        "rate_max": max(moves) if moves else None,
        "scaling_ratio_F_after": _get(rec, "scaling", "ratio", "F_after_rel"),
    }


def merge(bases, reps):
    """results/crosscheck/lammps.json from the base record and the repeats of each set ({set: record},
    in figure order)."""
    sets = {name: dict(bases[name], **reps[name]) for name in bases}
    return {"what": "the six-disc assembly in LAMMPS against grainbreak's solver at every parameter set of the "
                    "paper's figures (docs/crosscheck.md)",
            "sets": sets, "columns": TABLE_COLUMNS,
            "table": [table_row(name, rec) for name, rec in sets.items()]}


def merge_timing(timings):
    """results/crosscheck/lammps_timing.json: the wall times of each set's base run."""
    return {"what": "wall times of the LAMMPS base runs and of the solver on the same push (this machine; they "
                    "vary from run to run)", "sets": timings}
