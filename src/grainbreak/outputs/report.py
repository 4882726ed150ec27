"""The errata report's content (results/errata/errata.json): every entry, the claims, the impact,
the Fig. 5 headline numbers, the two routes through breakage, the accuracy of the benchmarks
(without their timings); and the text helpers shared by its Markdown and HTML forms
(grainbreak.outputs.report_md, report_html).
"""

from __future__ import annotations

from ..audit.entry import ERRATA, STATUSES
from ..model.parameters import ratios
from .manifest import TIMING_FILES
from .report_extra import release_view, robustness_view

__all__ = ["ERRATA", "STATUSES", "TIMING_FILES", "TIMING_NOTE", "build", "routes", "accuracy_view", "num", "sci",
           "impact_text", "bench_rows", "bench_parts", "verdict_text", "md_escape"]


def sci(x) -> str:
    """A number as the paper prints it: 1.5e5 (no plus sign, no leading zeros in the exponent)."""
    m, _, e = f"{x:.3g}".partition("e")
    return m + (f"e{int(e)}" if e else "")


def num(x, fmt="{:.4g}"):
    """x formatted with fmt, or '—' for None."""
    return "—" if x is None else fmt.format(x)


def routes(sec3_figs: dict) -> list:
    """The two routes through breakage side by side, per parameter set of Figs. 6 and 7."""
    rows = []
    for fig, data in sec3_figs.items():
        for name, s in data["sets"].items():
            for key, label in (("closed_derived", "energy balance (38)-(43), derived"),
                               ("closed_printed", "energy balance (38)-(43), printed"),
                               ("solver", f"mechanical: re-equilibrium ({data['solver']['rotations']} rotations)")):
                b = s[key]["breakage"] or {}
                rows.append({"figure": fig, "set": name, "route": label, "criterion": b.get("criterion"),
                             "Delta_b": b.get("Delta_b"), "F_b": b.get("F_b"), "F_after": b.get("F_after")})
    return rows


def build(checks: dict, claims: list, impact: dict, fig5: dict, equations_latex: dict, sec3_figs=None,
          bench=None, robustness=None) -> dict:
    """The report's content (module docstring) from the pipeline's results: checks.json, the claims, impact.json,
    the Fig. 5 data, the printed equations' LaTeX and, where given, the Figs. 6-7 data (routes), the benchmarks
    and the robustness study."""
    entries = checks["entries"] + impact["extra_entries"]
    by_id = {}
    for e in entries:
        by_id.setdefault(e["id"], []).append(e)
    counts = {s: sum(1 for e in entries if e["status"] == s) for s in STATUSES}
    eq_ids = sorted({e["id"] for e in entries if e["id"].isdigit()}, key=int)
    errata = [e for e in entries if e["status"] in ERRATA]
    figure_changing = [{"id": e["id"], "item": e["item"], "status": e["status"], "figures": e.get("changes_figure")}
                       for e in errata if e.get("changes_figure")]
    doubts = [{"id": eid, "notes": notes} for eid, notes in checks["transcription_notes"].items() if notes]
    derived, printed = fig5["sets"]["derived"]["result"], fig5["sets"]["printed"]["result"]
    headline = {q: {"derived": derived[q], "printed": printed[q],
                    "printed_vs_derived_percent": None if not derived[q] or printed[q] is None
                    else 100 * (printed[q] - derived[q]) / derived[q]}
                for q in ("K1e", "K2e", "Delta_b", "F_b", "F_after", "theta_b")}
    headline["criterion"] = {"derived": derived["criterion"], "printed": printed["criterion"]}
    return {
        "paper": "Liu, Liu, Chen & Fu (2015), CJGE 37(2):276-283, doi:10.11779/CJGE201502010",
        "summary": {"entries": len(entries), "counts": counts, "equations_covered": len(eq_ids),
                    "equations_missing": [str(i) for i in range(1, 58) if str(i) not in eq_ids],
                    "errata": len(errata), "figure_changing": figure_changing,
                    "claims": {c["id"]: c["verdict"] for c in claims}},
        "fig5": headline,
        "fig5_set": {**ratios(fig5["parameters"]), "k2s": fig5["parameters"]["k2s"]},
        "choices": fig5["choices"],
        "entries": entries,
        "claims": claims,
        "printed_vs_derived_percent": impact["summary"]["printed_vs_derived_percent"],
        "validity": impact["summary"]["validity"],
        "routes": routes(sec3_figs or {}),
        "release": release_view(entries),
        "robustness": robustness_view(robustness),
        "benchmarks": accuracy_view(bench or {}),
        "transcription_doubts": doubts,
        "equations_latex": equations_latex,
    }


# --------------------------------------------------------------------------- text helpers
def impact_text(e):
    """An entry's impact in one line: its summary, the Fig. 5 changes, the cap check, the thresholds or the
    largest change; '' if it has none."""
    imp = e.get("impact")
    if not imp:
        return ""
    if imp.get("summary"):
        return imp["summary"]
    if imp.get("percent") and "fig5" in imp["percent"] and isinstance(imp["percent"]["fig5"], dict) \
            and "Delta_b" in imp["percent"]["fig5"]:
        f5 = imp["percent"]["fig5"]
        return (f"Fig. 5 set: Δ_b {num(f5['Delta_b'], '{:+.2f}')} %, F_b {num(f5['F_b'], '{:+.2f}')} %, "
                f"F_after {num(f5['F_after'], '{:+.2f}')} %, θ_b {num(f5['theta_b'], '{:+.2f}')} %; "
                f"largest over the paper's sets {num(imp.get('largest_percent'), '{:+.2f}')} %")
    if imp.get("cap_check"):
        return "; ".join(f"{k}: moment/cap = {v['moment_over_cap']:.3g}" for k, v in imp["cap_check"].items()) + \
            " — " + imp.get("note", "")
    if imp.get("thresholds"):
        t = imp["thresholds"]
        return ("cap binds before breakage only below μ^Lσ^L = " +
                ", ".join(f"{k}: {v['muL_sigmaL_threshold_N_per_m']:.3g} N/m" for k, v in t.items()))
    if isinstance(imp.get("percent"), dict):
        return f"largest change {num(imp.get('largest_percent'), '{:+.2f}')} % ({imp['scope']})"
    return imp.get("note", "")


TIMING_KEYS = ("time_s", "median_s", "sets_per_s", "seconds_reference", "seconds_total")


def accuracy_view(bench: dict) -> dict:
    """The benchmarks without their timings: the errors against the 50-digit reference, the
    statuses of the stress test, the error targets.  What the report shows, so that the report is
    byte-reproducible; the timings stay in their own files (TIMING_FILES)."""
    def strip(x):
        if isinstance(x, dict):
            return {k: strip(v) for k, v in x.items() if k not in TIMING_KEYS}
        if isinstance(x, list):
            return [strip(v) for v in x]
        return x

    out = {}
    wp = (bench or {}).get("work_precision")
    if wp:
        out["work_precision"] = {
            "reference": wp.get("reference"), "rows": strip(wp.get("rows", [])),
            "fixed_step_order": strip(wp.get("fixed_step_order")),
            "targets": {k: v for k, v in (wp.get("targets") or {}).items() if "error" in k},
            "meets": {k: v for k, v in (wp.get("meets") or {}).items() if "error" in k},
        }
    if (bench or {}).get("stress_test"):
        out["stress_test"] = strip(bench["stress_test"])
    if out:
        out["timings"] = ["results/" + f for f in TIMING_FILES]
    return out


def bench_parts(bench):
    """The benchmarks without timings, as rows: (rows, stress rows, work precision, stress test), or None."""
    b = accuracy_view(bench)
    if not b:
        return None
    rows, srows = bench_rows(b)
    return rows, srows, b.get("work_precision") or {}, b.get("stress_test") or {}


def bench_rows(b):
    """The rows of the benchmark tables: (solver, setting, largest error) of the work-precision runs, and
    (output, n ok, max and 99.9 % quantile of the relative error, largest ratio to eps kappa, where) of the
    stress test."""
    wp, st = b.get("work_precision"), b.get("stress_test")
    rows = []
    if wp:
        for r in wp["rows"]:
            errs = [v for v in (r["err_Delta_b"], r["err_F_b"], r["err_F_after"], r["err_curve"]) if v is not None]
            rows.append((r["solver"], r["setting"], f"{max(errs):.2g}"))
    srows = []
    if st:
        for k, v in st["outputs"].items():
            srows.append((k, v.get("n_ok"), f"{v.get('max_rel', float('nan')):.2g}", f"{v.get('p999_rel', float('nan')):.2g}",
                          f"{v.get('max_ratio', float('nan')):.2g}", str(v.get("argmax", ""))))
    return rows, srows


TIMING_NOTE = ("Run times are not shown here: they are this machine's, vary from run to run, and live in their "
               "own files (the one part of the build that is not byte-reproducible): ")


def verdict_text(c):
    """A claim's verdicts with their size (per-cent change between the paper's two sets), the
    force-proxy, other-reading and other-Sec.-3-reading verdicts where there are any, and whether it
    holds by construction."""
    def join(d, eff=None):
        eff = eff or {}
        return ", ".join(f"{k}: {x}" + (f" ({eff[k]:+.2f} %)" if eff.get(k) is not None else "") for k, x in d.items())

    v = join(c["verdict"], c.get("effect_percent"))
    if c.get("force_verdict"):
        v += f" (force counterpart: {join(c['force_verdict'], c.get('force_effect_percent'))})"
    if c.get("verdict_other_reading_of_44"):
        v += f" (other sign reading of (44): {join(c['verdict_other_reading_of_44'], c.get('effect_other_reading_of_44'))})"
    if c.get("readings"):
        v += " (other Sec. 3 readings, derived: " + "; ".join(
            f"{k}: {r['verdict']}" + ("" if r["effect_percent"] is None else f" ({r['effect_percent']:+.2f} %)")
            for k, r in c["readings"].items()) + ")"
    if c.get("flat_tolerance_percent") is not None and "flat" in v:
        v += f" [flat: within ±{c['flat_tolerance_percent']:g} %]"
    if c.get("by_construction"):
        v += " [by construction of (42)-(43)]"
    return v


def md_escape(s):
    """s fit for a Markdown table cell: '|' escaped, newlines as spaces."""
    return str(s).replace("|", "\\|").replace("\n", " ")
