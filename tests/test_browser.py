"""The pages a reader opens, in a real browser (issue #13, part 6): results/report.html,
results/errata/errata.html and results/notebook/notebook.html of the clean build, in headless Chromium
(Debian's `chromium`, driven by Playwright) with every request that is not file:// aborted and recorded.

Each page: no blocked or failed request, no console error, no page error, every <img> loaded with a
non-zero natural size, no horizontal overflow of the 1280 px window; the errata and the notebook carry
MathML laid out by the browser's MathML engine, and the notebook's text has no raw TeX left.  A full-page
screenshot of each is kept under results/screenshots/ of a copy of the build (the session's clean build
stays read-only for the other tests); grainbreak.outputs.manifest leaves screenshots/ out (NOT_ARTEFACTS), which
the test checks on that copy.  Set GRAINBREAK_SCREENSHOTS=/some/dir to get a copy of the PNGs there.

Without Chromium or Playwright the tests fail -- in CI (.ci/run sets GRAINBREAK_CI=1 and installs
Debian's chromium) and for root -- and skip, with the reason, for a user who is not root.
Locally: `python -m pytest -q tests/test_browser.py`; on a build of your own: `python tests/browser.py results`.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest

import browser  # tests/browser.py
from grainbreak.outputs import manifest


@pytest.fixture(scope="module")
def chromium():
    why = browser.missing()
    if why:
        if os.environ.get("GRAINBREAK_CI") or os.environ.get("CI") or os.geteuid() == 0:
            pytest.fail(f"browser test cannot run: {why}", pytrace=False)
        pytest.skip(f"browser test skipped (not root, not CI): {why}")
    return browser.chromium_path()


@pytest.fixture(scope="module")
def rendered(clean_build, chromium, tmp_path_factory):
    """The three pages of a copy of the clean build's results/, rendered once: (results copy, records)."""
    work, _ = clean_build
    results = tmp_path_factory.mktemp("browser") / "results"
    shutil.copytree(work / "results", results)
    records = browser.check_pages(results)
    print("\n" + browser.summary(records))
    dest = os.environ.get("GRAINBREAK_SCREENSHOTS")
    if dest:
        Path(dest).mkdir(parents=True, exist_ok=True)
        for r in records.values():
            if r.get("screenshot"):
                shutil.copy2(r["screenshot"], dest)
                print("screenshot:", Path(dest) / Path(r["screenshot"]).name)
    return results, records


@pytest.mark.slow
@pytest.mark.parametrize("page", list(browser.PAGES))
def test_page_renders_offline(rendered, page):
    _, records = rendered
    r = records[page]
    assert r["problems"] == [], f"{page}: {r['problems']}"
    assert r["blocked"] == [] and r["failed"] == [] and r["page_errors"] == []
    if browser.PAGES[page]["math"]:
        assert r["math"] > 0 and r["math_native"] == r["math_shown"] == r["math"]
    if page != "errata/errata.html":  # the figures: report (Figs. 5-7, work-precision, studies), notebook (5-7)
        assert r["images"] >= 3, r
    shot = Path(r["screenshot"])
    assert shot.is_file() and shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    from PIL import Image

    with Image.open(shot) as im:
        assert im.size[0] == browser.VIEWPORT["width"] and im.size[1] == r["height"] >= browser.VIEWPORT["height"]


@pytest.mark.slow
def test_screenshots_stay_out_of_the_manifest(rendered, clean_build):
    results, records = rendered
    assert sorted(p.name for p in (results / browser.SCREENSHOTS).iterdir()) == sorted(
        Path(r["screenshot"]).name for r in records.values())
    work, _ = clean_build
    built = json.loads((work / "results/manifest.json").read_text())
    assert manifest.build(str(results)) == built  # the copy with screenshots/ hashes as the build did


# ------------------------------------------------------------------ the check can fail (no build needed)

BAD_PAGE = """<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>bad</title>
<script src="https://cdn.example.org/mathjax.js"></script>
<link rel="stylesheet" href="https://fonts.example.org/x.css"></head><body>
<p>The force $F(\\Delta)$ is raw TeX.</p>
<img src="missing.png" alt="missing"><img src="empty.png" alt="empty">
<script>console.error("boom"); throw new Error("page broke");</script>
<div style="width:3000px">too wide</div>
</body></html>"""

GOOD_PAGE = """<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>good</title></head><body>
<p>The force <math><mi>F</mi><mo>(</mo><mi mathvariant="normal">&#x394;</mi><mo>)</mo></math>.</p>
<img src="{png}" alt="dot"><a href="https://doi.org/10.11779/CJGE201502010">doi</a></body></html>"""

# a 1x1 PNG
PNG = bytes.fromhex("89504e470d0a1a0a0000000d49484452000000010000000108060000001f15c489"
                    "0000000d49444154789c6360f8cfc0f01f0005000201e21bc2b60000000049454e44ae426082")


def test_the_browser_check_catches_a_broken_page(chromium, tmp_path):
    (tmp_path / "empty.png").write_bytes(b"")
    (tmp_path / "dot.png").write_bytes(PNG)
    (tmp_path / "bad.html").write_text(BAD_PAGE)
    (tmp_path / "good.html").write_text(GOOD_PAGE.format(png="dot.png"))
    spec = {"math": True, "raw_tex": "fail"}
    records = browser.check_pages(tmp_path, tmp_path / "shots", pages={"bad.html": spec, "good.html": spec})
    bad, good = records["bad.html"], records["good.html"]
    assert good["problems"] == [], good["problems"]
    problems = "\n".join(bad["problems"])
    for expected in ("blocked request (network): https://cdn.example.org/mathjax.js",
                     "blocked request (network): https://fonts.example.org/x.css",
                     "failed request:", "console error: boom", "page error: page broke",
                     "image not loaded:", "no MathML", "raw TeX in the text", "page wider than the window"):
        assert expected in problems, (expected, bad["problems"])
    assert len([p for p in bad["problems"] if p.startswith("image not loaded")]) == 2
    assert (tmp_path / "shots" / "bad.png").is_file() and (tmp_path / "shots" / "good.png").is_file()


def test_the_browser_check_sees_the_cdn_notebook_of_old(chromium, tmp_path):
    """The notebook as nbconvert's stock lab template writes it (what results/ had before issue #13):
    offline, its MathJax, require.js and mermaid requests are blocked and its math stays raw TeX."""
    import nbformat
    from nbconvert import HTMLExporter

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("Springs $k^L$ and a push $\\Delta$.")]
    nb.cells[0].id = "cell-0"
    body, _ = HTMLExporter(template_name="lab").from_notebook_node(nb)
    (tmp_path / "old.html").write_text(body)
    records = browser.check_pages(tmp_path, pages={"old.html": {"math": True, "raw_tex": "fail"}})
    r = records["old.html"]
    assert any("mathjax" in u for u in r["blocked"]) and any("require" in u for u in r["blocked"]), r["blocked"]
    assert r["math"] == 0 and r["raw_tex"], r
