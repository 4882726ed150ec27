"""The corrigendum that opens the errata report: one section per erratum, in the paper's notation.

Order: the errata proper (typo, inconsistent, unit, duplicate, missing), then the ambiguous and the
unverifiable entries, each group in equation order.  Each section shows

* the equation **as printed**, in the paper's own LaTeX (the item's `latex:` in paper/equations/ when
  the paper prints it apart from its equation's display, as K1e and K2e in the text after (35); else the
  equation's display `latex:`), rendered;
* the **transcription** it was checked from, in its own order of terms and factors
  (grainbreak.audit.latex_view), where the entry is one printed item;
* the **corrected** form: the found edits applied to that transcription, nothing re-simplified, the
  changed parts marked (red; a dropped term struck out) -- or, without an edit, the correction the
  entry states in words;
* one sentence on what was wrong and how it was found, and the impact on each figure in numbers
  (results/errata/impact.json).

No sympy here: the LaTeX strings come from the audit (results/errata/checks.json).  HTML (MathML
through `mathml`) and Markdown (TeX between $$) from the same `sections(rep)`.
"""

from __future__ import annotations

import html

__all__ = ["ORDER", "anchor", "sections", "corrigendum_html", "corrigendum_md", "filter_css", "filter_controls"]

#: the order of the corrigendum's groups (the errata first)
ORDER = ("typo", "inconsistent", "unit", "duplicate", "missing", "ambiguous", "unverifiable")
FOUND_BY = {"exact (sympy)": "an exact comparison with the derivation (sympy)",
            "numeric spot check": "a numeric comparison at random points",
            "dimension": "a dimension check", "analysis": "an analysis of the paper's argument"}


def anchor(e) -> str:
    """The id of an entry's corrigendum section."""
    return "e-" + "-".join(str(x) for x in (e["id"], e["item"])).replace(" ", "_")


def _key(e):
    return (ORDER.index(e["status"]), int(e["id"]) if str(e["id"]).isdigit() else 999, e["item"])


def _first_clause(text):
    return text.split("; ")[0] if text else ""


def sentence(e) -> str:
    """What was wrong and how it was found, in one sentence."""
    how = [FOUND_BY.get(m, m) for m in e.get("method") or []]
    found = ", ".join(how) if how else "the audit"
    if e["status"] == "typo" and e.get("correction"):
        return (f"As printed, the item {_first_clause(e['evidence'])}; the smallest change that makes it agree "
                f"is to {e['correction']} (found by {found}, then checked again on the corrected form).")
    if e["status"] == "unit":
        return f"The dimensions do not match: {e.get('dimension') or _first_clause(e['evidence'])} (found by {found})."
    return f"{_first_clause(e['evidence'])[:1].upper()}{_first_clause(e['evidence'])[1:]} (found by {found})."


def sections(rep) -> list:
    """One dict per corrigendum section (module docstring), in ORDER."""
    eq_tex = rep.get("equations_latex") or {}
    out = []
    for e in sorted((e for e in rep["entries"] if e["status"] in ORDER), key=_key):
        out.append({
            "anchor": anchor(e),
            "id": e["id"], "item": e["item"], "status": e["status"],
            "paper_latex": e.get("paper_latex") or eq_tex.get(e["id"], ""),
            "printed_text": e.get("printed") or "",
            "transcription_latex": e.get("printed_latex") or "",
            "corrected_latex": e.get("corrected_latex_marked") or e.get("corrected_latex") or "",
            "corrected_text": e.get("corrected") or "",
            "sentence": sentence(e),
            "evidence": e.get("evidence", ""),
            "impact": e.get("impact_text", ""),
            "figures": e.get("changes_figure") or [],
        })
    return out


def filter_controls(statuses) -> str:
    """Radio buttons that filter the entries table after them (plain CSS, `filter_css`): they open a
    `<div class='filterable'>` that the caller closes after the table (the radios must be its siblings)."""
    opts = [("all", "all")] + [(s, s) for s in statuses]
    return "<div class='filterable'>Show: " + " ".join(
        f"<input type='radio' name='status' id='f-{s}'{' checked' if s == 'all' else ''}>"
        f"<label for='f-{s}'>{html.escape(label)}</label>" for s, label in opts)


def filter_css(statuses) -> str:
    """The rules that hide the table rows of the statuses not chosen (the radios precede the table)."""
    return "".join(f"#f-{s}:checked ~ table.entries tr.row:not(.{s}){{display:none}}" for s in statuses) + \
        ".filterable label{margin-right:.8em}.filterable input{margin-left:.4em}"


def corrigendum_html(rep, mathml, impact_text) -> list:
    """The corrigendum as lines of HTML: its table of contents, then one section per erratum (sections(rep));
    mathml, impact_text: the report's helpers (grainbreak.outputs.report_html, report)."""
    esc = html.escape
    secs = sections(rep)
    errata = [s for s in secs if s["status"] not in ("ambiguous", "unverifiable")]
    n_amb = sum(s["status"] == "ambiguous" for s in secs)
    H = ["<h2 id='corrigendum'>Corrigendum</h2>",
         f"<p>{len(errata)} errors of the printed equations and of the paper's argument (typo, inconsistent, unit, "
         f"duplicate, missing), then {n_amb} ambiguous items (the report counts these among its errata too) and "
         f"{len(secs) - len(errata) - n_amb} unverifiable ones. Each: the equation as printed (the paper's "
         "LaTeX), the transcription it was checked from, and the corrected form made by applying the found edit to "
         "that transcription — same notation, same order of terms, nothing re-simplified; "
         "<span class='mark'>the changed parts in red</span>, a dropped term struck out.</p>",
         "<nav><ul class='toc'>" + "".join(
             f"<li><a href='#{s['anchor']}'>({esc(s['id'])}) {esc(s['item'])}</a> <span class='{s['status']}'>"
             f"{s['status']}</span></li>" for s in secs) + "</ul></nav>"]
    entries = {(e["id"], e["item"]): e for e in rep["entries"]}
    for s in secs:
        e = entries[(s["id"], s["item"])]
        H.append(f"<section class='erratum {s['status']}' id='{s['anchor']}'><h3>({esc(s['id'])}) "
                 f"{esc(s['item'])} — {s['status']}</h3><dl>")
        if s["paper_latex"]:
            H.append(f"<dt>As printed</dt><dd>{mathml(s['paper_latex'], 'block')}</dd>")
        elif s["printed_text"]:
            H.append(f"<dt>As printed</dt><dd>{esc(s['printed_text'])}</dd>")
        if s["transcription_latex"]:
            H.append(f"<dt>Transcription checked</dt><dd>{mathml(s['transcription_latex'], 'block')}</dd>")
        if s["corrected_latex"]:
            H.append(f"<dt>Corrected</dt><dd>{mathml(s['corrected_latex'], 'block')}</dd>")
        elif s["corrected_text"]:  # in words, or a formula in TeX (a label of the text)
            shown = mathml(s["corrected_text"], "block") if "\\" in s["corrected_text"] else esc(s["corrected_text"])
            H.append(f"<dt>Corrected</dt><dd>{shown}</dd>")
        H.append(f"<dt>What was wrong</dt><dd>{esc(s['sentence'])}</dd>")
        imp = impact_text(e)
        figs = ", ".join(s["figures"])
        H.append(f"<dt>Impact</dt><dd>{esc(imp) if imp else 'none on the figures'}"
                 f"{f' (changes {esc(figs)})' if figs else ''}</dd>")
        H.append(f"<dt>Evidence</dt><dd class='evidence'>{esc(s['evidence'])}</dd></dl></section>")
    return H


def corrigendum_md(rep, impact_text, md_escape) -> list:
    """The corrigendum as lines of Markdown (TeX between $$), one section per erratum (sections(rep));
    impact_text, md_escape: the report's helpers (grainbreak.outputs.report)."""
    L = ["", "## Corrigendum", "",
         "Each erratum: the equation as printed (the paper's LaTeX), the transcription checked, the corrected form "
         "(the found edit applied to the transcription, nothing re-simplified; changed parts in red, a dropped term "
         "struck out), what was wrong, and the impact on the figures.", ""]
    entries = {(e["id"], e["item"]): e for e in rep["entries"]}
    for s in sections(rep):
        e = entries[(s["id"], s["item"])]
        L += [f"### ({s['id']}) {s['item']} — {s['status']}", ""]
        if s["paper_latex"]:
            L += ["As printed:", "", "$$", s["paper_latex"].strip(), "$$", ""]
        elif s["printed_text"]:
            L += [f"As printed: {md_escape(s['printed_text'])}", ""]
        if s["transcription_latex"]:
            L += ["Transcription checked:", "", "$$", s["transcription_latex"], "$$", ""]
        if s["corrected_latex"]:
            L += ["Corrected:", "", "$$", s["corrected_latex"], "$$", ""]
        elif s["corrected_text"]:
            L += [f"Corrected: {md_escape(s['corrected_text'])}", ""]
        imp = impact_text(e)
        L += [f"What was wrong: {md_escape(s['sentence'])}", "",
              f"Impact: {md_escape(imp) if imp else 'none on the figures'}"
              + (f" (changes {', '.join(s['figures'])})" if s["figures"] else ""), ""]
    return L
