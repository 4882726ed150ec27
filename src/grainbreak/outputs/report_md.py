"""The errata report as Markdown (results/errata/errata.md)."""

from __future__ import annotations

import json

from .report import (ERRATA, STATUSES, TIMING_FILES, TIMING_NOTE, bench_parts, impact_text, md_escape,
                     num, sci, verdict_text)
from .corrigendum import corrigendum_md
from .report_extra import release_md, robustness_md

__all__ = ["to_markdown"]


def bench_md(b):
    parts = bench_parts(b)
    if parts is None:
        return []
    rows, srows, wp, st = parts
    L = ["", "## Accuracy against the 50-digit reference", "",
         TIMING_NOTE + ", ".join(f"[{f}](../{f})" for f in TIMING_FILES) + ".", "",
         "| solver | setting | max rel. error |", "|---|---|---|"]
    L += [f"| {a} | {s} | {e} |" for a, s, e in rows]
    if wp:
        L += ["", f"Error targets met: {wp['meets']}."]
    if st:
        L += ["", f"Stress test: {st['n_random']} random sets over {st['decades']} decades + {st['n_edge']} edge "
              f"cases; set statuses (float64) {st['set_status_f64']}; mismatches {st['status_mismatch']}.", "",
              "| output | sets ok | max rel. error | 99.9 % | max error / (eps cond) | where |", "|---|---|---|---|---|---|"]
        L += [f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]} | {md_escape(r[5])} |" for r in srows]
    return L


def to_markdown(rep: dict) -> str:
    """The errata report `rep` (grainbreak.outputs.report.build) as Markdown text."""
    s = rep["summary"]
    L = [f"# Errata report: {rep['paper']}", "",
         "Built by the grainbreak pipeline from the transcription in `paper/`, the derivation and the figure data. "
         "Statuses: " + ", ".join(STATUSES) + "."]
    L += corrigendum_md(rep, impact_text, md_escape)
    L += ["## Summary", "",
         "| status | entries |", "|---|---|"]
    L += [f"| {k} | {v} |" for k, v in s["counts"].items()]
    L += ["", f"{s['entries']} entries; equations (1)-(57) covered: {s['equations_covered']} of 57"
          + (f" (missing: {', '.join(s['equations_missing'])})" if s["equations_missing"] else "") + ".", "",
          "### Errata that change a figure", ""]
    if s["figure_changing"]:
        L += [f"- ({e['id']}) {e['item']}: {e['status']} → {', '.join(e['figures'])}" for e in s["figure_changing"]]
    else:
        L.append("- none")
    f5 = rep["fig5"]
    fs = rep["fig5_set"]
    L += ["", f"### Fig. 5 (α = {fs['alpha']:g}, β = {fs['beta']:g}, k2s = {sci(fs['k2s'])} N/m)", "",
          "| quantity | derived | printed formulas | printed vs derived |", "|---|---|---|---|"]
    for q in ("K1e", "K2e", "Delta_b", "F_b", "F_after", "theta_b"):
        r = f5[q]
        L.append(f"| {q} | {num(r['derived'], '{:.6g}')} | {num(r['printed'], '{:.6g}')} | "
                 f"{num(r['printed_vs_derived_percent'], '{:+.2f} %')} |")
    L.append(f"| governing criterion | {f5['criterion']['derived']} | {f5['criterion']['printed']} | |")
    L += ["", f"Choices in force: `{json.dumps(rep['choices'], sort_keys=True)}`", "",
          "## Errata", "", "| id | item | status | printed | corrected | impact |", "|---|---|---|---|---|---|"]
    for e in rep["entries"]:
        if e["status"] in ERRATA:
            L.append(f"| ({e['id']}) | {e['item']} | **{e['status']}** | `{md_escape(e['printed'])[:160]}` | "
                     f"{'`' + md_escape(e['corrected'])[:160] + '`' if e['corrected'] else ''} | "
                     f"{md_escape(impact_text(e))} |")
    L += ["", "## Validity of the closed form at the paper's parameter sets (caps (15), (17), (18), contact opening)", ""]
    for name, notes in rep["validity"].items():
        L += [f"- {name}: " + "; ".join(notes)]
    L += ["", "## Two routes through breakage (Figs. 6 and 7 sets)", "",
          "| figure | set | route | criterion | Δ_b (m) | F_b (N) | F after (N) |", "|---|---|---|---|---|---|---|"]
    L += [f"| {r['figure']} | {r['set']} | {r['route']} | {r['criterion']} | {num(r['Delta_b'], '{:.5g}')} | "
          f"{num(r['F_b'], '{:.5g}')} | {num(r['F_after'], '{:.5g}')} |" for r in rep["routes"]]
    L += release_md(rep)
    L += bench_md(rep.get("benchmarks") or {})
    L += ["", "## Claims of Sec. 2.4 and Sec. 4", "", "| id | claim | verdict | evidence |", "|---|---|---|---|"]
    for c in rep["claims"]:
        v = verdict_text(c)
        L.append(f"| {c['id']} | {md_escape(c['reading'])} | {v} | {md_escape(' / '.join(c['evidence']))} |")
    L += robustness_md(rep)
    L += ["", "## Every entry", "", "| id | item | status | evidence |", "|---|---|---|---|"]
    for e in rep["entries"]:
        L.append(f"| ({e['id']}) | {e['item']} | {e['status']} | {md_escape(e['evidence'])} |")
    L += ["", "## Transcription doubts (machine transcription, not the paper's errors)", ""]
    L += [f"- ({d['id']}): " + "; ".join(d["notes"]) for d in rep["transcription_doubts"]] or ["- none"]
    L.append("")
    return "\n".join(L)
