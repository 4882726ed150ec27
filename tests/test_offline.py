"""No page of the build loads anything from the network (issue #13, part 2).

* The scan (grainbreak.outputs.offline.external_loads): every kind of external load is caught, local and
  inline resources and plain hyperlinks are not.  Plain links (<a href>, <area href>) to other sites
  are allowed: they load nothing unless a reader clicks them; they are listed by `external_links`.
* The notebook's HTML: math as MathML (code spans and blocks untouched), none of nbconvert's CDN
  scripts, the same bytes twice; the stock lab template, for comparison, fails the scan.
* The clean build: every .html under results/ passes the scan, and the scan fails each of them once an
  external script is injected into a copy.
"""

from __future__ import annotations

import re

import nbformat
import pytest

from grainbreak.outputs import manifest, offline

# --------------------------------------------------------------------------------------- the scan

LOADS = [
    ('<script src="https://cdn.example.org/x.js"></script>', "script src"),
    ('<script src="//cdn.example.org/x.js"></script>', "protocol-relative"),
    ('<script type="module">import m from "https://cdn.example.org/m.mjs";</script>', "inline module import"),
    ("<script>fetch('//api.example.org/data.json')</script>", "inline fetch, protocol-relative"),
    ('<link rel="stylesheet" href="https://fonts.example.org/a.css">', "stylesheet"),
    ('<link rel="icon" href="http://example.org/favicon.ico">', "icon"),
    ('<link rel="dns-prefetch" href="//example.org">', "dns-prefetch"),
    ('<img src="http://example.org/a.png">', "image"),
    ('<img src="a.png" srcset="a.png 1x, https://example.org/a@2x.png 2x">', "srcset"),
    ('<picture><source srcset="https://example.org/a.webp"></picture>', "picture source"),
    ('<iframe src="https://example.org/embed"></iframe>', "iframe"),
    ('<video src="local.mp4" poster="https://example.org/p.jpg"></video>', "video poster"),
    ('<audio><source src="https://example.org/a.ogg"></audio>', "audio source"),
    ('<object data="https://example.org/a.svg"></object>', "object"),
    ('<embed src="https://example.org/a.swf">', "embed"),
    ('<svg><image href="https://example.org/a.png"/></svg>', "svg image href"),
    ('<svg><image xlink:href="https://example.org/a.png"/></svg>', "svg image xlink:href"),
    ('<svg><use href="https://example.org/sprite.svg#i"/></svg>', "svg use"),
    ('<base href="https://example.org/">', "base"),
    ('<meta http-equiv="refresh" content="0; url=https://example.org/">', "meta refresh"),
    ("<style>@import url(https://fonts.example.org/css?family=X);</style>", "css @import url()"),
    ("<style>@import 'https://fonts.example.org/a.css';</style>", "css @import string"),
    ("<style>@font-face{font-family:X;src:url('//fonts.example.org/x.woff2')}</style>", "css font"),
    ('<div style="background:url(&quot;https://example.org/bg.png&quot;)"></div>', "inline style"),
    ('<img src=" HTTPS://example.org/a.png ">', "case and blanks"),
    ('<img src="\\\\example.org\\a.png">', "backslashes"),
    ('<img src="file:///etc/passwd">', "absolute file: URL (outside the build)"),
]

NOT_LOADS = [
    '<a href="https://doi.org/10.11779/CJGE201502010">doi</a>',  # a hyperlink: loads nothing
    '<map><area href="https://example.org/" alt="x"></map>',
    '<img src="figures/fig5.png"><a href="figures/fig5.pdf">PDF</a>',
    '<img src="data:image/png;base64,iVBORw0KGgo=">',
    "<style>.x{background:url(data:image/svg+xml;base64,PHN2Zz4=)}</style>",
    '<math xmlns="http://www.w3.org/1998/Math/MathML"><mi>x</mi></math>',  # a namespace, not a load
    '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"><use href="#a"/></svg>',
    '<a href="#sec-1">section 1</a><a href="../report.html">up</a>',
    "<script>// a comment\nvar a = 1;</script>",
    "<p>see https://example.org in the text</p>",
]


@pytest.mark.parametrize("snippet,what", LOADS, ids=[w for _, w in LOADS])
def test_scan_catches_every_kind_of_external_load(snippet, what):
    loads = offline.external_loads(f"<!DOCTYPE html><html><head></head><body>{snippet}</body></html>")
    assert loads, f"not caught: {what}: {snippet}"


@pytest.mark.parametrize("snippet", NOT_LOADS)
def test_scan_leaves_local_inline_and_hyperlinks_alone(snippet):
    assert offline.external_loads(snippet) == []


def test_hyperlinks_are_listed_apart():
    page = NOT_LOADS[0] + NOT_LOADS[1] + NOT_LOADS[2]
    assert offline.external_links(page) == ["https://doi.org/10.11779/CJGE201502010", "https://example.org/"]


# --------------------------------------------------------------------------------- TeX -> MathML


def test_markdown_math_becomes_mathml_and_code_stays_code():
    src = ("Radius $R$ and $u = K_1^e\\Delta$; in code `$x$` stays, and \\$5 is money.\n\n"
           "$$F = k_1^n \\Delta$$\n\n"
           "```python\nprint('$y$', r'$$z$$')\n```\n\n"
           "\\begin{equation}a = \\frac{1}{2}\\end{equation}\n")
    out = offline.markdown_to_html(src)
    assert out.count("<math") == 4
    assert out.count('display="block"') == 2 and out.count('display="inline"') == 2
    assert "<code>$x$</code>" in out
    assert "$y$" in out and "$$z$$" in out  # the fenced code block, untouched
    assert "$5" in out
    assert '<mi mathvariant="normal">&#x00394;</mi>' in out  # capital Greek upright, as TeX sets it
    # no TeX left outside code
    text = re.sub(r"<code>.*?</code>|<pre>.*?</pre>|<math.*?</math>", "", out, flags=re.S)
    assert "\\Delta" not in text and "$R$" not in text and "\\frac" not in text


def test_a_formula_that_cannot_be_rendered_fails_loudly():
    with pytest.raises(offline.MathError, match="notacommand"):
        offline.markdown_to_html("bad $\\notacommand x$ here")


def _small_notebook():
    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_markdown_cell("# Title\n\nThe force $F(\\Delta)$ and\n\n$$\\Delta_b = \\frac{C_S}{k}$$"),
        nbformat.v4.new_code_cell("display(Math(...))", outputs=[
            nbformat.v4.new_output("display_data", data={"text/latex": "$$\\theta_b^2$$", "text/plain": "<Math>"}),
            nbformat.v4.new_output("display_data", data={"text/markdown": "| a | $\\alpha$ |\n|---|---|\n| 1 | 2 |",
                                                         "text/plain": "<Markdown>"}),
        ]),
    ]
    for i, c in enumerate(nb.cells):
        c.id = f"cell-{i}"
    return nb


def test_notebook_html_is_self_contained_with_mathml():
    body = offline.notebook_html(_small_notebook(), name="t", embed_images=True, exclude_input_prompt=True,
                                 exclude_output_prompt=True)
    assert offline.external_loads(body) == []
    assert not re.search(r"<script\b", body)  # no script at all is left
    assert "mathjax" not in body.lower() and "require.min.js" not in body and "mermaid" not in body.lower()
    assert body.count("<math") == 4  # F(Δ), Δ_b, θ_b² (a text/latex output), α (a markdown output)
    assert "$" not in re.sub(r"<pre.*?</pre>|<style.*?</style>", "", body, flags=re.S)
    again = offline.notebook_html(_small_notebook(), name="t", embed_images=True, exclude_input_prompt=True,
                                  exclude_output_prompt=True)
    assert again == body  # byte-reproducible


def test_stock_lab_template_fails_the_scan():
    """What the notebook's HTML was before issue #13: the scan catches nbconvert's CDN scripts."""
    from nbconvert import HTMLExporter

    body, _ = HTMLExporter(template_name="lab").from_notebook_node(_small_notebook())
    urls = [x.url for x in offline.external_loads(body)]
    assert any("mathjax" in u for u in urls) and any("require" in u for u in urls), urls


# ----------------------------------------------------------------------------------- the manifest


def test_screenshots_are_not_artefacts(tmp_path):
    (tmp_path / "figures").mkdir()
    (tmp_path / "figures" / "fig5.png").write_bytes(b"png")
    before = manifest.build(str(tmp_path))
    (tmp_path / "screenshots").mkdir()
    (tmp_path / "screenshots" / "report.png").write_bytes(b"shot")
    (tmp_path / "figures" / "screenshots").mkdir()  # only the top-level folder is left out
    (tmp_path / "figures" / "screenshots" / "x").write_bytes(b"x")
    after = manifest.build(str(tmp_path))
    assert set(after["artefacts"]) - set(before["artefacts"]) == {"figures/screenshots/x"}


# ---------------------------------------------------------------------------------- the clean build


def _pages(results):
    pages = sorted(p for p in results.rglob("*.html") if manifest.NOT_ARTEFACTS[0] not in p.relative_to(results).parts)
    assert {p.relative_to(results).as_posix() for p in pages} >= {
        "report.html", "errata/errata.html", "notebook/notebook.html"}
    return pages


@pytest.mark.slow
def test_no_page_of_the_build_loads_from_the_network(clean_build):
    work, _ = clean_build
    results = work / "results"
    found, links = {}, {}
    for page in _pages(results):
        text = page.read_text(encoding="utf-8")
        rel = page.relative_to(results).as_posix()
        found[rel] = offline.external_loads(text)
        links[rel] = offline.external_links(text)
    assert not any(found.values()), {k: v for k, v in found.items() if v}
    nb = (results / "notebook/notebook.html").read_text(encoding="utf-8")
    assert nb.count("<math") >= 10 and "<script" not in nb
    print(f"\noffline: {len(found)} HTML pages under results/, no external load; "
          f"hyperlinks to other sites (allowed): { {k: v for k, v in links.items() if v} or 'none'}")


@pytest.mark.slow
def test_the_scan_fails_each_page_of_the_build_with_an_injected_script(clean_build, tmp_path):
    work, _ = clean_build
    results = work / "results"
    for page in _pages(results):
        text = page.read_text(encoding="utf-8")
        assert "</head>" in text, page
        bad = text.replace("</head>", '<script src="https://cdn.example.org/x.js"></script></head>', 1)
        copy = tmp_path / page.name
        copy.write_text(bad, encoding="utf-8")
        assert [x.url for x in offline.external_loads(copy.read_text())] == ["https://cdn.example.org/x.js"], page
