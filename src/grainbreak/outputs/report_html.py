"""The errata report as one self-contained HTML page (results/errata/errata.html): equations are
rendered to MathML (latex2mathml, at build time), which browsers display natively -- no script, no
CDN, no network.

Rendering the report's ~190 formulas is most of the page's cost (0.5 s of CPU on the 2-core machine of
the README's bench, of the errata report job's 0.9 s), and it is the same for every rebuild that leaves a
formula unchanged (a note edited, an erratum's evidence, a figure's data).  `to_html` therefore takes a
memo (grainbreak.core.memo; the pipeline's, in .snakemake/grainbreak/): `MathMemo` keeps the MathML of
each formula under one key over what the conversion is made of -- latex2mathml's files (its code and
its symbol table) and this module's import closure (`mathml`'s clean-up among them) -- and converts
only the formulas it does not hold.  A converted formula is what `mathml` gives, byte for byte; the
memo holds the formulas of the last page only.
"""

from __future__ import annotations

import html
import os

from ..core.memo import Memo, digest, file_digests
from ..generated.keys import code_files, inputs_key
from .report import TIMING_FILES, TIMING_NOTE, bench_parts, impact_text, num, verdict_text
from .corrigendum import ORDER, anchor, corrigendum_html, filter_controls, filter_css
from .report_extra import release_html, robustness_html

__all__ = ["to_html", "mathml", "MathMemo", "CSS"]


def mathml(tex: str, display: str = "inline") -> str:
    """LaTeX as MathML (display 'inline' or 'block'), alignment marks, unpaired delimiters and a final comma or
    full stop dropped; the source in <code> where latex2mathml fails, '' for no tex."""
    if not tex:
        return ""
    try:
        from latex2mathml.converter import convert

        clean = (tex.replace("\\left.", "").replace("\\right\\}", "").replace("\\right.", "")
                 .replace("&=", "=").replace("&", "").replace("\\quad", " "))
        return convert(clean.strip().rstrip(",").rstrip("."), display=display)
    except Exception:  # noqa: BLE001  (an unsupported construct: show the source)
        return f"<code>{html.escape(tex)}</code>"


class MathMemo:
    """`mathml` with the formulas of the last page kept in `memo` (module docstring); memo None: each
    formula converted.  Call it as `mathml`; `save()` stores the formulas this page used, and only them."""

    KIND = "report_mathml"

    def __init__(self, memo: Memo | None):
        self.memo, self.used = memo, {}
        self.key = self.held = None
        if memo is not None:
            self.key = digest(self.KIND, _converter_digest(), inputs_key(code_files([__name__])))
            self.held = memo.get(self.KIND, self.key) or {}

    def __call__(self, tex: str, display: str = "inline") -> str:
        k = f"{display}:{tex}"
        if k not in self.used:
            held = self.held.get(k) if self.held else None
            self.used[k] = held if isinstance(held, str) else mathml(tex, display)
        return self.used[k]

    def save(self) -> None:
        if self.memo is not None and self.used != self.held:
            self.memo.put(self.KIND, self.key, self.used)
            self.memo.keep_only(self.KIND, {self.key})


def _converter_digest() -> str:
    """sha256 over latex2mathml's files (code and symbol table) as installed, found without importing it
    (a page whose formulas are all held does not import it)."""
    import importlib.util

    spec = importlib.util.find_spec("latex2mathml")
    if spec is None or not spec.submodule_search_locations:
        return "latex2mathml missing"
    root = list(spec.submodule_search_locations)[0]
    return digest(*[x for item in file_digests(root, suffix="").items() for x in item], os.path.basename(root))


CSS = """
body{font-family:system-ui,sans-serif;max-width:75em;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0;width:100%;table-layout:fixed}
td{overflow-wrap:anywhere}td math{display:block;overflow-x:auto;overflow-y:hidden;max-width:100%}td,th{border:1px solid #ccc;padding:.3em .5em;
vertical-align:top;font-size:.9em}th{background:#f3f3f3}code{font-size:.85em;word-break:break-all}
.typo,.inconsistent,.unit,.missing,.duplicate{background:#fde2e2}.ambiguous{background:#fff4d6}
.consistent{background:#e6f4e6}.unverifiable{background:#eee}math{font-size:1.05em}
section.erratum{border:1px solid #ccc;border-left:.4em solid #c33;margin:1em 0;padding:.2em 1em;background:#fff}
section.erratum.ambiguous{border-left-color:#d9a400}section.erratum.unverifiable{border-left-color:#999}
section.erratum dt{font-weight:600;margin-top:.5em}section.erratum dd{margin:.2em 0 .2em 1em;overflow-x:auto}
section.erratum dd math{display:block;overflow-x:auto;max-width:100%;text-align:left}.evidence{font-size:.85em;color:#444}
section.erratum dd math mfrac>*,section.erratum dd math msqrt>*{math-style:normal}
menclose{text-decoration:line-through;text-decoration-thickness:.12em}
.toc{columns:3;font-size:.9em}.toc span{padding:0 .3em;font-size:.85em}.mark{color:#b00000}
"""


def bench_html(b):
    parts = bench_parts(b)
    if parts is None:
        return []
    rows, srows, wp, st = parts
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


def entries_table(rep, mathml=mathml) -> list:
    """Every entry, in equation order, one row each (class 'row' and its status: the filter's target);
    mathml: the formula renderer (`mathml`, or a MathMemo)."""
    esc = html.escape
    H = ["<table class='entries'><colgroup><col style='width:4em'>"
         "<col style='width:8em'><col style='width:7em'><col style='width:28%'><col style='width:18%'>"
         "<col style='width:26%'><col style='width:14%'></colgroup><tr><th>eq.</th><th>item</th><th>status</th>"
         "<th>transcription</th><th>corrected</th><th>evidence</th><th>impact</th></tr>"]
    for e in rep["entries"]:
        printed = mathml(e.get("printed_latex")) if e.get("printed_latex") else f"<code>{esc(e['printed'])}</code>"
        corr = mathml(e.get("corrected_latex_marked") or e.get("corrected_latex")) if e.get("corrected_latex") else (
            f"<code>{esc(e['corrected'])}</code>" if e.get("corrected") else "")
        eq = (f"<a href='#{esc(anchor(e))}'>({esc(e['id'])})</a>" if e["status"] in ORDER else f"({esc(e['id'])})")
        H.append(f"<tr class='row {e['status']}'><td>{eq}</td><td>{esc(e['item'])}</td><td>{e['status']}</td>"
                 f"<td>{printed}</td><td>{corr}</td><td>{esc(e['evidence'])}</td><td>{esc(impact_text(e))}</td></tr>")
    H.append("</table>")
    return H


def to_html(rep: dict, memo: Memo | None = None) -> str:
    """The errata report `rep` (grainbreak.outputs.report.build) as one self-contained HTML page; memo:
    where the MathML of the formulas is kept between builds (MathMemo), None for none."""
    mathml = MathMemo(memo)
    page = _page(rep, mathml)
    mathml.save()
    return page


def _page(rep, mathml) -> str:
    s = rep["summary"]
    esc = html.escape
    shown = [k for k, v in s["counts"].items() if v]
    H = ["<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>",
         f"<title>Errata: {esc(rep['paper'])}</title><style>{CSS}{filter_css(shown)}</style></head><body>",
         f"<h1>Errata report</h1><p>{esc(rep['paper'])}. Built by the grainbreak pipeline; equations rendered "
         f"as MathML (no network needed). {s['entries']} entries over {s['equations_covered']} of the 57 "
         "equations: " + ", ".join(f"{v} {k}" for k, v in s["counts"].items() if v) +
         ". <a href='#corrigendum'>Corrigendum</a> · <a href='#entries'>all entries</a> · "
         "<a href='#summary'>summary and Fig. 5</a> · <a href='#claims'>claims</a></p>"]
    H += corrigendum_html(rep, mathml, impact_text)
    H.append("<h2 id='entries'>All entries</h2>" + filter_controls(shown))
    H += entries_table(rep, mathml)
    H.append("</div>")  # the filterable block
    H.append("<h2 id='summary'>Summary</h2><table><tr><th>status</th><th>entries</th></tr>")
    H += [f"<tr class='{k}'><td>{k}</td><td>{v}</td></tr>" for k, v in s["counts"].items()]
    H.append(f"</table><p>{s['entries']} entries; equations covered: {s['equations_covered']} of 57.</p>")
    H.append("<h3>Errata that change a figure</h3><ul>")
    H += [f"<li>({esc(e['id'])}) {esc(e['item'])}: {e['status']} → {esc(', '.join(e['figures']))}</li>"
          for e in s["figure_changing"]] or ["<li>none</li>"]
    H.append("</ul><h3>Fig. 5: derived vs printed formulas</h3><table><tr><th>quantity</th><th>derived</th>"
             "<th>printed</th><th>printed vs derived</th></tr>")
    for q in ("K1e", "K2e", "Delta_b", "F_b", "F_after", "theta_b"):
        r = rep["fig5"][q]
        H.append(f"<tr><td>{q}</td><td>{num(r['derived'], '{:.6g}')}</td><td>{num(r['printed'], '{:.6g}')}</td>"
                 f"<td>{num(r['printed_vs_derived_percent'], '{:+.2f} %')}</td></tr>")
    H.append("</table><h2>Equations as printed</h2><table><tr><th>eq.</th><th>rendered</th></tr>")
    for eid, tex in sorted(rep["equations_latex"].items(), key=lambda kv: int(kv[0])):
        H.append(f"<tr><td>({eid})</td><td>{mathml(tex)}</td></tr>")
    H.append("</table><h2>Validity of the closed form at the paper's parameter sets (caps (15), (17), (18), contact opening)</h2><ul>")
    H += [f"<li>{esc(n)}: {esc('; '.join(v))}</li>" for n, v in rep["validity"].items()]
    H.append("</ul><h2>Two routes through breakage</h2><table><tr><th>figure</th><th>set</th><th>route</th>"
             "<th>criterion</th><th>Δ_b (m)</th><th>F_b (N)</th><th>F after (N)</th></tr>")
    H += [f"<tr><td>{r['figure']}</td><td>{esc(r['set'])}</td><td>{esc(r['route'])}</td><td>{r['criterion']}</td>"
          f"<td>{num(r['Delta_b'], '{:.5g}')}</td><td>{num(r['F_b'], '{:.5g}')}</td>"
          f"<td>{num(r['F_after'], '{:.5g}')}</td></tr>" for r in rep["routes"]]
    H.append("</table>")
    H += release_html(rep)
    H += bench_html(rep.get("benchmarks") or {})
    H.append("<h2 id='claims'>Claims</h2><table><tr><th>id</th><th>claim</th><th>verdict</th><th>evidence</th></tr>")
    for c in rep["claims"]:
        v = verdict_text(c)
        H.append(f"<tr><td>{esc(c['id'])}</td><td>{esc(c['printed'])}<br><i>{esc(c['reading'])}</i></td>"
                 f"<td>{esc(v)}</td><td>{'<br>'.join(esc(x) for x in c['evidence'])}</td></tr>")
    H.append("</table>")
    H += robustness_html(rep)
    H.append("<h2>Transcription doubts</h2><ul>")
    H += [f"<li>({esc(d['id'])}): {esc('; '.join(d['notes']))}</li>" for d in rep["transcription_doubts"]] or ["<li>none</li>"]
    H.append("</ul></body></html>")
    return "\n".join(H)
