"""results/report.html: one offline page for the whole build, linking every artefact (relative
links), with the figures shown and a caption each."""

from __future__ import annotations

import html
import json
import os

from .report_html import CSS

__all__ = ["site_html"]


def _caption(text):
    """A caption (the RST of rule captions: plain paragraphs) as HTML paragraphs."""
    return "".join(f"<p>{html.escape(' '.join(p.split()))}</p>" for p in text.split("\n\n") if p.strip())


def site_html(results_dir, figures, studies, notebook=None, errata_json=None, work_precision=None,
              captions=None, study_captions=None, extras=()) -> str:
    """results/report.html: one offline page linking every artefact of the build (relative links),
    with the figures shown and a caption each.  captions: {figure: caption text}, study_captions:
    {study: caption text} (rule captions: in words, with the build's numbers)."""
    captions, study_captions = captions or {}, study_captions or {}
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
    H.append("<h2>Figures</h2>")
    for f in figures:
        key = os.path.splitext(os.path.basename(f))[0]
        H.append(f"<figure><a href='{rel(f)[:-4]}.pdf'><img src='{rel(f)}' alt='{esc(key)}'></a>"
                 f"<figcaption>{_caption(captions.get(key, key))}<p><a href='{rel(f)[:-4]}.pdf'>PDF</a></p>"
                 "</figcaption></figure>")
    if work_precision:
        H.append("<h2>Speed and accuracy</h2><figure><img src='benchmarks/work_precision.png' alt='work-precision'>"
                 "<figcaption>Run time against error, and the fixed-step solver's error against its step "
                 "(results/benchmarks/).</figcaption></figure>")
    H.append("<h2>Parameter studies</h2>")
    for name, (png, summary) in studies.items():
        H.append(f"<figure><img src='{rel(png)}' alt='{esc(name)}'><figcaption>{_caption(study_captions.get(name, name))}"
                 f"<p><a href='{rel(os.path.dirname(png))}/data.csv'>data</a>, "
                 f"<a href='{rel(summary)}'>summary</a></p></figcaption></figure>")
    if extras:
        H.append("<h2>Robustness and calibration</h2>")
    for png, caption, data in extras:  # (figure, caption, the data file it draws)
        H.append(f"<figure><a href='{rel(png)[:-4]}.pdf'><img src='{rel(png)}' alt='{esc(caption)}'></a>"
                 f"<figcaption>{esc(caption)} (<a href='{rel(data)}'>data</a>)</figcaption></figure>")
    H.append("</body></html>")
    return "\n".join(H)
