"""The three pages a reader opens, rendered in headless Chromium with the network blocked (issue #13).

Used by tests/test_browser.py on a clean build, and runnable on any build:

    python tests/browser.py [results]     # checks results/{report,errata/errata,notebook/notebook}.html,
                                          # writes results/screenshots/*.png, exit code 1 on a problem

Chromium is Debian's `chromium` (or $GRAINBREAK_CHROMIUM), driven by Playwright (PyPI, pinned in
environment.lock) through `executable_path`, headless (Playwright adds --headless and a fresh temporary
--user-data-dir); Playwright's own browser download is never used.  Every
request that is not file:// (or data:/blob:) is aborted and recorded.  results/screenshots/ is not an
artefact of the build: grainbreak.outputs.manifest leaves it out.
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

#: results/-relative page -> math: the page has math, so it must carry MathML laid out natively; raw_tex:
#: TeX left in the text a reader sees (outside code and math) fails the page, or is only noted.  The errata
#: page's free text (evidence, transcription doubts) quotes the transcription notes, TeX included: noted,
#: not failed, until the corrigendum of issue #13 (part 1) rewrites that page.
PAGES = {
    "report.html": {"math": False, "raw_tex": "fail"},
    "errata/errata.html": {"math": True, "raw_tex": "note"},
    "notebook/notebook.html": {"math": True, "raw_tex": "fail"},
}
SCREENSHOTS = "screenshots"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-default-apps", "--disable-extensions", "--no-default-browser-check",
                 "--disable-features=Translate,OptimizationHints,MediaRouter"]
VIEWPORT = {"width": 1280, "height": 900}


def chromium_path() -> str | None:
    env = os.environ.get("GRAINBREAK_CHROMIUM")
    if env:
        return env if os.access(env, os.X_OK) else None
    for name in ("chromium", "chromium-browser"):
        found = shutil.which(name)
        if found:
            return found
    return "/usr/bin/chromium" if os.access("/usr/bin/chromium", os.X_OK) else None


def missing() -> str | None:
    """Why the browser check cannot run here (None: it can)."""
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError as exc:
        return f"Playwright is not importable ({exc}); pip install -r environment.lock"
    if chromium_path() is None:
        env = os.environ.get("GRAINBREAK_CHROMIUM")
        if env:
            return f"$GRAINBREAK_CHROMIUM={env} is not an executable"
        return ("Chromium not found (no `chromium` on PATH, no /usr/bin/chromium, $GRAINBREAK_CHROMIUM unset); "
                "Debian: apt-get install chromium")
    return None


# One evaluate per page: the images, the MathML, the raw TeX left in rendered markdown, the layout.
_PROBE = r"""() => {
  const imgs = Array.from(document.images).map(i => ({
      src: i.currentSrc.startsWith('data:') ? i.currentSrc.slice(0, 40) + '...' : i.currentSrc,
      complete: i.complete, w: i.naturalWidth, h: i.naturalHeight}));
  const maths = Array.from(document.getElementsByTagName('math'));
  const shown = maths.filter(m => { const r = m.getBoundingClientRect(); return r.width > 0 && r.height > 0; });
  // laid out by the browser's MathML engine: a MathML element whose tokens get display: (block) math
  const mathml = maths.filter(m => { const t = m.querySelector('mi, mn, mo, mtext, mrow');
      return m instanceof MathMLElement && (!t || getComputedStyle(t).display.includes('math')); });
  // TeX a reader sees as text: text nodes outside code, pre and math (the notebook: its markdown only)
  const prose = Array.from(document.querySelectorAll('.jp-RenderedMarkdown, .jp-RenderedLatex'));
  const tex = [];
  for (const root of (prose.length ? prose : [document.body])) {
    const walk = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
    for (let n = walk.nextNode(); n; n = walk.nextNode()) {
      if (n.parentElement.closest('code, pre, math')) continue;
      const t = n.textContent;
      const rx = /\$[^$\n]+\$|\\(?:frac|sqrt|alpha|beta|Delta|theta|omega|kappa|mu|psi|pi|partial|left|right|begin|text)\b|[a-zA-Z]_\{|\^\{/g;
      for (const m of t.matchAll(rx))
        tex.push(t.slice(Math.max(0, m.index - 30), m.index + 40).replace(/\s+/g, ' '));
    }
  }
  return {images: imgs, math: maths.length, math_shown: shown.length, math_native: mathml.length,
          raw_tex: tex, width: document.documentElement.scrollWidth,
          height: document.documentElement.scrollHeight, title: document.title};
}"""


def check_pages(results: Path, screenshots: Path | None = None, pages=None) -> dict:
    """Render each page, return {page: record}; a record's `problems` lists what is wrong (empty: fine)."""
    from playwright.sync_api import sync_playwright

    results = Path(results).resolve()
    screenshots = Path(screenshots) if screenshots else results / SCREENSHOTS
    screenshots.mkdir(parents=True, exist_ok=True)
    out = {}
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium_path(), args=CHROMIUM_ARGS, headless=True)
        try:
            for rel, spec in (pages or PAGES).items():
                out[rel] = _check_page(browser, results, rel, spec, screenshots)
        finally:
            browser.close()
    return out


def _check_page(browser, results: Path, rel: str, spec: dict, screenshots: Path) -> dict:
    # a fresh context per page: its own (empty) cache and storage, service workers blocked
    context = browser.new_context(viewport=VIEWPORT, service_workers="block", java_script_enabled=True)
    blocked, failed, console, errors = [], [], [], []

    def route(r):
        url = r.request.url
        if url.startswith(("file://", "data:", "blob:")):
            r.continue_()
        else:
            blocked.append(url)
            r.abort("blockedbyclient")

    context.route("**/*", route)
    page = context.new_page()
    page.on("requestfailed", lambda req: failed.append(f"{req.url[:120]} ({req.failure})"))
    page.on("console", lambda m: console.append(f"{m.type}: {m.text}") if m.type in ("error", "warning") else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    path = results / rel
    record = {"page": rel, "path": str(path)}
    try:
        if not path.is_file():
            record["problems"] = [f"{rel}: no such page in {results}"]
            return record
        resp = page.goto(path.as_uri(), wait_until="load")
        page.wait_for_load_state("networkidle")
        probe = page.evaluate(_PROBE)
        shot = screenshots / (rel.replace("/", "_")[:-5] + ".png")
        page.screenshot(path=str(shot), full_page=True)
    finally:
        context.close()
    problems = []
    if resp is None or not resp.ok:
        problems.append(f"not loaded: {resp and resp.status}")
    problems += [f"blocked request (network): {u}" for u in blocked]
    problems += [f"failed request: {u}" for u in failed]
    problems += [f"console {c}" for c in console if c.startswith("error")]
    problems += [f"page error: {e}" for e in errors]
    bad = [i for i in probe["images"] if not (i["complete"] and i["w"] > 0 and i["h"] > 0)]
    problems += [f"image not loaded: {i['src']} ({i['w']}x{i['h']})" for i in bad]
    notes = []
    if probe["raw_tex"]:
        (problems if spec["raw_tex"] == "fail" else notes).append(
            f"raw TeX in the text ({len(probe['raw_tex'])}): {probe['raw_tex'][:8]}")
    if spec["math"]:
        if probe["math"] == 0:
            problems.append("no MathML (<math>) on a page with math")
        if probe["math_shown"] != probe["math"]:
            problems.append(f"{probe['math'] - probe['math_shown']} of {probe['math']} <math> elements have no size")
        if probe["math_native"] != probe["math"]:
            problems.append(f"{probe['math'] - probe['math_native']} of {probe['math']} <math> not laid out as MathML")
    if probe["width"] > VIEWPORT["width"] + 1:
        problems.append(f"page wider than the window: {probe['width']} px > {VIEWPORT['width']} px")
    record.update(probe, screenshot=str(shot), blocked=blocked, failed=failed, console=console,
                  page_errors=errors, problems=problems, notes=notes)
    record["images"] = len(probe["images"])
    return record


def summary(records: dict) -> str:
    lines = []
    for rel, r in records.items():
        lines.append(f"{rel}: {r.get('images', 0)} images, {r.get('math', 0)} <math>, "
                     f"{r.get('width')}x{r.get('height')} px, screenshot {r.get('screenshot')}; "
                     f"problems: {r['problems'] or 'none'}; notes: {r.get('notes') or 'none'}; console warnings: "
                     f"{[c for c in r.get('console', []) if c.startswith('warning')] or 'none'}")
    return "\n".join(lines)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    results = Path(argv[0] if argv else "results")
    why = missing()
    if why:
        print(f"browser check: cannot run: {why}", file=sys.stderr)
        return 2
    records = check_pages(results)
    print(summary(records))
    return 1 if any(r["problems"] for r in records.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
