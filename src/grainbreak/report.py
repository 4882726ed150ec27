"""The errata report: results/errata/errata.{json,md,html}.

HTML is self-contained: equations are rendered to MathML (latex2mathml, at build time), which
browsers display natively -- no script, no CDN, no network.
"""

from __future__ import annotations

import html
import json

from .eqcheck import STATUSES

ERRATA = ("typo", "inconsistent", "missing", "duplicate", "unit", "ambiguous")


def _num(x, fmt="{:.4g}"):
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
          bench=None) -> dict:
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
        "choices": fig5["choices"],
        "entries": entries,
        "claims": claims,
        "printed_vs_derived_percent": impact["summary"]["printed_vs_derived_percent"],
        "validity": impact["summary"]["validity"],
        "routes": routes(sec3_figs or {}),
        "benchmarks": accuracy_view(bench or {}),
        "transcription_doubts": doubts,
        "equations_latex": equations_latex,
    }


# --------------------------------------------------------------------------- markdown
def _impact_text(e):
    imp = e.get("impact")
    if not imp:
        return ""
    if imp.get("percent") and "fig5" in imp["percent"] and isinstance(imp["percent"]["fig5"], dict) \
            and "Delta_b" in imp["percent"]["fig5"]:
        f5 = imp["percent"]["fig5"]
        return (f"Fig. 5 set: Δ_b {_num(f5['Delta_b'], '{:+.2f}')} %, F_b {_num(f5['F_b'], '{:+.2f}')} %, "
                f"F_after {_num(f5['F_after'], '{:+.2f}')} %, θ_b {_num(f5['theta_b'], '{:+.2f}')} %; "
                f"largest over the paper's sets {_num(imp.get('largest_percent'), '{:+.2f}')} %")
    if imp.get("cap_check"):
        return "; ".join(f"{k}: moment/cap = {v['moment_over_cap']:.3g}" for k, v in imp["cap_check"].items()) + \
            " — " + imp.get("note", "")
    if imp.get("thresholds"):
        t = imp["thresholds"]
        return ("cap binds before breakage only below μ^Lσ^L = " +
                ", ".join(f"{k}: {v['muL_sigmaL_threshold_N_per_m']:.3g} N/m" for k, v in t.items()))
    if isinstance(imp.get("percent"), dict):
        return f"largest change {_num(imp.get('largest_percent'), '{:+.2f}')} % ({imp['scope']})"
    return imp.get("note", "")


#: where the timings live: the one part of the build that is not byte-reproducible (README).
TIMING_FILES = ("benchmarks/work_precision.json", "benchmarks/work_precision.csv", "benchmarks/work_precision.png",
                "benchmarks/stress_test_timing.json")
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


def _bench_rows(b):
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


def _bench_md(b):
    b = accuracy_view(b)
    if not b:
        return []
    rows, srows = _bench_rows(b)
    wp, st = b.get("work_precision") or {}, b.get("stress_test") or {}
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
        L += [f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]} | {_md_escape(r[5])} |" for r in srows]
    return L


def _bench_html(b):
    b = accuracy_view(b)
    if not b:
        return []
    rows, srows = _bench_rows(b)
    wp, st = b.get("work_precision") or {}, b.get("stress_test") or {}
    H = ["<h2>Accuracy against the 50-digit reference</h2><p>" + html.escape(TIMING_NOTE)
         + ", ".join(f"<a href='../{f}'>{f}</a>" for f in TIMING_FILES) + ".</p>"]
    H.append("<table><tr><th>solver</th><th>setting</th><th>max rel. error</th></tr>")
    H += [f"<tr><td>{html.escape(a)}</td><td>{s}</td><td>{e}</td></tr>" for a, s, e in rows]
    H.append("</table>")
    if wp:
        H.append(f"<p>Error targets met: {html.escape(str(wp['meets']))}.</p>")
    if st:
        H.append(f"<p>Stress test: {st['n_random']} random sets over {st['decades']} decades + {st['n_edge']} edge "
                 f"cases; statuses {html.escape(str(st['set_status_f64']))}.</p><table><tr><th>output</th>"
                 "<th>sets ok</th><th>max rel. error</th><th>99.9 %</th><th>error / (eps cond)</th><th>where</th></tr>")
        H += ["<tr>" + "".join(f"<td>{html.escape(str(x))}</td>" for x in r) + "</tr>" for r in srows]
        H.append("</table>")
    return H


def _verdict_text(c):
    """A claim's verdicts, with the force-proxy and other-reading verdicts where there are any."""
    join = lambda d: ", ".join(f"{k}: {x}" for k, x in d.items())  # noqa: E731
    v = join(c["verdict"])
    if c.get("force_verdict"):
        v += f" (force counterpart: {join(c['force_verdict'])})"
    if c.get("verdict_other_reading_of_44"):
        v += f" (other sign reading of (44): {join(c['verdict_other_reading_of_44'])})"
    return v


def _md_escape(s):
    return str(s).replace("|", "\\|").replace("\n", " ")


def to_markdown(rep: dict) -> str:
    s = rep["summary"]
    L = [f"# Errata report: {rep['paper']}", "",
         "Built by the grainbreak pipeline from the transcription in `paper/`, the derivation and the figure data. "
         "Statuses: " + ", ".join(STATUSES) + ".", "", "## Summary", "",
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
    L += ["", "### Fig. 5 (α = 3, β = 2, k2s = 5.25e5 N/m)", "",
          "| quantity | derived | printed formulas | printed vs derived |", "|---|---|---|---|"]
    for q in ("K1e", "K2e", "Delta_b", "F_b", "F_after", "theta_b"):
        r = f5[q]
        L.append(f"| {q} | {_num(r['derived'], '{:.6g}')} | {_num(r['printed'], '{:.6g}')} | "
                 f"{_num(r['printed_vs_derived_percent'], '{:+.2f} %')} |")
    L.append(f"| governing criterion | {f5['criterion']['derived']} | {f5['criterion']['printed']} | |")
    L += ["", f"Choices in force: `{json.dumps(rep['choices'], sort_keys=True)}`", "",
          "## Errata", "", "| id | item | status | printed | corrected | impact |", "|---|---|---|---|---|---|"]
    for e in rep["entries"]:
        if e["status"] in ERRATA:
            L.append(f"| ({e['id']}) | {e['item']} | **{e['status']}** | `{_md_escape(e['printed'])[:160]}` | "
                     f"{'`' + _md_escape(e['corrected'])[:160] + '`' if e['corrected'] else ''} | "
                     f"{_md_escape(_impact_text(e))} |")
    L += ["", "## Validity of the closed form at the paper's parameter sets (caps (15), (17), (18), contact opening)", ""]
    for name, notes in rep["validity"].items():
        L += [f"- {name}: " + "; ".join(notes)]
    L += ["", "## Two routes through breakage (Figs. 6 and 7 sets)", "",
          "| figure | set | route | criterion | Δ_b (m) | F_b (N) | F after (N) |", "|---|---|---|---|---|---|---|"]
    L += [f"| {r['figure']} | {r['set']} | {r['route']} | {r['criterion']} | {_num(r['Delta_b'], '{:.5g}')} | "
          f"{_num(r['F_b'], '{:.5g}')} | {_num(r['F_after'], '{:.5g}')} |" for r in rep["routes"]]
    L += _bench_md(rep.get("benchmarks") or {})
    L += ["", "## Claims of Sec. 2.4 and Sec. 4", "", "| id | claim | verdict | evidence |", "|---|---|---|---|"]
    for c in rep["claims"]:
        v = _verdict_text(c)
        L.append(f"| {c['id']} | {_md_escape(c['reading'])} | {v} | {_md_escape(' / '.join(c['evidence']))} |")
    L += ["", "## Every entry", "", "| id | item | status | evidence |", "|---|---|---|---|"]
    for e in rep["entries"]:
        L.append(f"| ({e['id']}) | {e['item']} | {e['status']} | {_md_escape(e['evidence'])} |")
    L += ["", "## Transcription doubts (machine transcription, not the paper's errors)", ""]
    L += [f"- ({d['id']}): " + "; ".join(d["notes"]) for d in rep["transcription_doubts"]] or ["- none"]
    L.append("")
    return "\n".join(L)


# ------------------------------------------------------------------------------- html
def _mathml(tex: str) -> str:
    if not tex:
        return ""
    try:
        from latex2mathml.converter import convert

        clean = (tex.replace("\\left.", "").replace("\\right\\}", "").replace("\\right.", "")
                 .replace("&=", "=").replace("&", "").replace("\\quad", " "))
        return convert(clean.strip().rstrip(",").rstrip("."))
    except Exception:  # noqa: BLE001  (an unsupported construct: show the source)
        return f"<code>{html.escape(tex)}</code>"


CSS = """
body{font-family:system-ui,sans-serif;max-width:75em;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0;width:100%;table-layout:fixed}
td{overflow-wrap:anywhere}td math{display:block;overflow-x:auto;overflow-y:hidden;max-width:100%}td,th{border:1px solid #ccc;padding:.3em .5em;
vertical-align:top;font-size:.9em}th{background:#f3f3f3}code{font-size:.85em;word-break:break-all}
.typo,.inconsistent,.unit,.missing,.duplicate{background:#fde2e2}.ambiguous{background:#fff4d6}
.consistent{background:#e6f4e6}.unverifiable{background:#eee}math{font-size:1.05em}
"""


def to_html(rep: dict) -> str:
    s = rep["summary"]
    esc = html.escape
    H = ["<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>",
         f"<title>Errata: {esc(rep['paper'])}</title><style>{CSS}</style></head><body>",
         f"<h1>Errata report</h1><p>{esc(rep['paper'])}. Built by the grainbreak pipeline; equations rendered "
         "as MathML (no network needed).</p><h2>Summary</h2><table><tr><th>status</th><th>entries</th></tr>"]
    H += [f"<tr class='{k}'><td>{k}</td><td>{v}</td></tr>" for k, v in s["counts"].items()]
    H.append(f"</table><p>{s['entries']} entries; equations covered: {s['equations_covered']} of 57.</p>")
    H.append("<h3>Errata that change a figure</h3><ul>")
    H += [f"<li>({esc(e['id'])}) {esc(e['item'])}: {e['status']} → {esc(', '.join(e['figures']))}</li>"
          for e in s["figure_changing"]] or ["<li>none</li>"]
    H.append("</ul><h3>Fig. 5: derived vs printed formulas</h3><table><tr><th>quantity</th><th>derived</th>"
             "<th>printed</th><th>printed vs derived</th></tr>")
    for q in ("K1e", "K2e", "Delta_b", "F_b", "F_after", "theta_b"):
        r = rep["fig5"][q]
        H.append(f"<tr><td>{q}</td><td>{_num(r['derived'], '{:.6g}')}</td><td>{_num(r['printed'], '{:.6g}')}</td>"
                 f"<td>{_num(r['printed_vs_derived_percent'], '{:+.2f} %')}</td></tr>")
    H.append("</table><h2>Entries</h2><table class='entries'><colgroup><col style='width:4em'>"
             "<col style='width:8em'><col style='width:7em'><col style='width:28%'><col style='width:18%'>"
             "<col style='width:26%'><col style='width:14%'></colgroup><tr><th>eq.</th><th>item</th><th>status</th><th>as printed</th>"
             "<th>corrected</th><th>evidence</th><th>impact</th></tr>")
    for e in rep["entries"]:
        printed = _mathml(e.get("printed_latex")) if e.get("printed_latex") else f"<code>{esc(e['printed'])}</code>"
        corr = _mathml(e["corrected_latex"]) if e.get("corrected_latex") else (
            f"<code>{esc(e['corrected'])}</code>" if e.get("corrected") else "")
        H.append(f"<tr class='{e['status']}'><td>({esc(e['id'])})</td><td>{esc(e['item'])}</td><td>{e['status']}</td>"
                 f"<td>{printed}</td><td>{corr}</td><td>{esc(e['evidence'])}</td><td>{esc(_impact_text(e))}</td></tr>")
    H.append("</table><h2>Equations as printed</h2><table><tr><th>eq.</th><th>rendered</th></tr>")
    for eid, tex in sorted(rep["equations_latex"].items(), key=lambda kv: int(kv[0])):
        H.append(f"<tr><td>({eid})</td><td>{_mathml(tex)}</td></tr>")
    H.append("</table><h2>Validity of the closed form at the paper's parameter sets (caps (15), (17), (18), contact opening)</h2><ul>")
    H += [f"<li>{esc(n)}: {esc('; '.join(v))}</li>" for n, v in rep["validity"].items()]
    H.append("</ul><h2>Two routes through breakage</h2><table><tr><th>figure</th><th>set</th><th>route</th>"
             "<th>criterion</th><th>Δ_b (m)</th><th>F_b (N)</th><th>F after (N)</th></tr>")
    H += [f"<tr><td>{r['figure']}</td><td>{esc(r['set'])}</td><td>{esc(r['route'])}</td><td>{r['criterion']}</td>"
          f"<td>{_num(r['Delta_b'], '{:.5g}')}</td><td>{_num(r['F_b'], '{:.5g}')}</td>"
          f"<td>{_num(r['F_after'], '{:.5g}')}</td></tr>" for r in rep["routes"]]
    H.append("</table>")
    H += _bench_html(rep.get("benchmarks") or {})
    H.append("<h2>Claims</h2><table><tr><th>id</th><th>claim</th><th>verdict</th><th>evidence</th></tr>")
    for c in rep["claims"]:
        v = _verdict_text(c)
        H.append(f"<tr><td>{esc(c['id'])}</td><td>{esc(c['printed'])}<br><i>{esc(c['reading'])}</i></td>"
                 f"<td>{esc(v)}</td><td>{'<br>'.join(esc(x) for x in c['evidence'])}</td></tr>")
    H.append("</table><h2>Transcription doubts</h2><ul>")
    H += [f"<li>({esc(d['id'])}): {esc('; '.join(d['notes']))}</li>" for d in rep["transcription_doubts"]] or ["<li>none</li>"]
    H.append("</ul></body></html>")
    return "\n".join(H)


def site_html(results_dir, figures, studies, notebook=None, errata_json=None, work_precision=None) -> str:
    """results/report.html: one offline page linking every artefact of the build (relative links),
    with the figures shown and a caption each."""
    import json
    import os

    esc = html.escape
    rel = lambda p: os.path.relpath(p, results_dir)  # noqa: E731
    H = ["<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>grainbreak: the build</title>",
         f"<style>{CSS} img{{max-width:100%;border:1px solid #ddd}} figure{{margin:1.5em 0}}</style></head><body>",
         "<h1>grainbreak: everything this build made</h1>",
         "<p>Liu, Liu, Chen &amp; Fu (2015), CJGE 37(2):276-283, rebuilt by <code>snakemake -j2</code>. "
         "All links are local files; no network is needed.</p><ul>",
         f"<li><a href='{rel(os.path.join(results_dir, 'errata', 'errata.html'))}'>Errata report</a> "
         "(every printed equation and parameter checked; also .md and .json)</li>",
         "<li><a href='derivation/derivation.tex'>The symbolic derivation</a> (LaTeX) and "
         "<a href='derivation/derivation.json'>its artefact</a></li>",
         "<li><a href='benchmarks/work_precision.csv'>Work-precision data</a>, "
         "<a href='benchmarks/stress_test.json'>stress test</a></li>"]
    if notebook:
        H.append(f"<li><a href='{rel(notebook)}'>The narrative notebook</a></li>")
    H.append("</ul>")
    if errata_json:
        e = json.load(open(errata_json))
        H.append("<h2>Errata summary</h2><p>" + ", ".join(f"{k}: {v}" for k, v in e["summary"]["counts"].items())
                 + "</p>")
    caps = {
        "fig5": "Fig. 5: force-displacement of the assembly, derived vs printed closed forms (α = 3, β = 2).",
        "fig6": "Fig. 6: −σ_d and −ε_v against −ε₂, α varied; closed form derived/printed, solver, average stress.",
        "fig7": "Fig. 7: the same, β varied.",
    }
    H.append("<h2>Figures</h2>")
    for f in figures:
        key = os.path.splitext(os.path.basename(f))[0]
        H.append(f"<figure><a href='{rel(f)[:-4]}.pdf'><img src='{rel(f)}' alt='{esc(key)}'></a>"
                 f"<figcaption>{esc(caps.get(key, key))} (<a href='{rel(f)[:-4]}.pdf'>PDF</a>)</figcaption></figure>")
    if work_precision:
        H.append("<h2>Speed and accuracy</h2><figure><img src='benchmarks/work_precision.png' alt='work-precision'>"
                 "<figcaption>Run time against error, and the fixed-step solver's error against its step "
                 "(results/benchmarks/).</figcaption></figure>")
    H.append("<h2>Parameter studies</h2>")
    for name, (png, summary) in studies.items():
        s = json.load(open(summary))
        moves = "; ".join(f"{q}: {s[q]['min']:.4g} .. {s[q]['max']:.4g}" for q in ("Delta_b", "F_b", "rel_drop")
                          if q in s)
        H.append(f"<figure><img src='{rel(png)}' alt='{esc(name)}'><figcaption>{esc(name)}: {esc(str(s['vary']))} "
                 f"around {esc(s['base'])} ({esc(s['route'])}); {esc(moves)}; criteria {esc(str(s['criteria']))}. "
                 f"<a href='{rel(os.path.dirname(png))}/data.csv'>data</a></figcaption></figure>")
    H.append("</body></html>")
    return "\n".join(H)
