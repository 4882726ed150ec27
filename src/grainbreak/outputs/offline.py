"""Pages that load nothing from the network (issue #13, part 2).

* `tex_to_mathml`, `markdown_to_html` and `notebook_html`: the narrative notebook's HTML with its math
  rendered to MathML at build time (latex2mathml), so that a browser shows it natively, offline,
  without MathJax; and nbconvert's lab template without the CDN scripts it loads (require.js, MathJax,
  mermaid, the widget manager).
* `external_loads`: what an HTML page would fetch from outside its own folder -- `src`/`href` of
  scripts, stylesheets, images, iframes, media, objects, SVG images, `srcset`, a meta refresh, and
  `url(...)`/`@import` in CSS (`<style>` and `style=`), and any URL named by an inline script.  Plain
  hyperlinks (`<a href>`, `<area href>`) load nothing and are reported apart by `external_links`.

Self-contained (stdlib, latex2mathml; nbconvert only for `notebook_html`), so that it can move with
the package's restructuring as one file.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser
from typing import NamedTuple

from ..core.errors import GrainbreakError

__all__ = ["MathError", "tex_to_mathml", "latex_output_to_mathml", "markdown_to_html", "notebook_exporter",
           "notebook_html", "Load", "is_external", "external_loads", "external_links"]

# ------------------------------------------------------------------------------------ TeX -> MathML


class MathError(GrainbreakError, ValueError):
    """A formula latex2mathml cannot render (the page would show raw TeX)."""

    kind = "math rendering error"


_UNRENDERED = re.compile(r">\\[A-Za-z]+<")  # latex2mathml keeps an unknown command as <mi>\foo</mi>


def tex_to_mathml(tex: str, display: bool = False) -> str:
    """One formula (without its $ delimiters) as a MathML <math> element; MathError if it cannot be
    rendered faithfully."""
    from latex2mathml.converter import convert

    body = tex.strip()
    if not body:
        raise MathError("empty formula")
    try:
        out = convert(body, display="block" if display else "inline")
    except Exception as exc:  # noqa: BLE001  (latex2mathml raises many types)
        raise MathError(f"latex2mathml cannot render {tex!r}: {exc}") from exc
    bad = _UNRENDERED.search(out)
    if bad:
        raise MathError(f"latex2mathml does not know {bad.group(0)[1:-1]} in {tex!r}")
    # TeX sets capital Greek upright (\Delta); a one-letter <mi> is italic in MathML unless told otherwise
    return _CAPITAL_GREEK.sub(lambda m: f'<mi mathvariant="normal">{m.group(1)}</mi>', out)


_CAPITAL_GREEK = re.compile(r"<mi>(&#x0039[1-9A-Fa-f];|&#x003[Aa][0-9];|[\u0391-\u03a9])</mi>")


_DELIMITED = re.compile(r"^\s*(\$\$|\\\[|\$|\\\()(?P<body>.*?)(\$\$|\\\]|\$|\\\))\s*$", re.S)


def latex_output_to_mathml(text: str) -> str:
    """A text/latex output (e.g. `$$x^2$$`, IPython's Latex/Math) as MathML; several formulas one after
    the other are rendered each."""
    parts = re.findall(r"\$\$.*?\$\$|\\\[.*?\\\]|\$.*?\$|\\\(.*?\\\)", text, re.S)
    if not parts:
        return tex_to_mathml(text, display=True)
    out = []
    for part in parts:
        m = _DELIMITED.match(part)
        out.append(tex_to_mathml(m.group("body"), display=m.group(1) in ("$$", "\\[")))
    return "\n".join(out)


def _renderer_class():
    from nbconvert.filters.markdown_mistune import IPythonRenderer

    class MathMLRenderer(IPythonRenderer):
        """nbconvert's markdown renderer with math as MathML instead of TeX left for MathJax.
        Mistune's parser finds the math, so code spans and code blocks are never touched."""

        def block_math(self, body: str) -> str:
            return tex_to_mathml(body, display=True)

        def inline_math(self, body: str) -> str:
            return tex_to_mathml(body)

        def latex_environment(self, name: str, body: str) -> str:
            return tex_to_mathml(f"\\begin{{{name}}}{body}\\end{{{name}}}", display=True)

    return MathMLRenderer


def markdown_to_html(source: str, **renderer_options) -> str:
    """Markdown (a notebook cell) to HTML as nbconvert renders it, math as MathML."""
    from nbconvert.filters.markdown_mistune import MarkdownWithMath

    renderer = _renderer_class()(escape=False, **renderer_options)
    return MarkdownWithMath(renderer=renderer).render(source)


#: nbconvert's lab template minus everything it would fetch: require.js, MathJax, mermaid, the widget
#: manager (all from a CDN); text/latex outputs as MathML.
OFFLINE_TEMPLATE = """\
{%- extends 'index.html.j2' -%}
{%- block html_head_js -%}{%- endblock html_head_js -%}
{%- block jupyter_widgets -%}{%- endblock jupyter_widgets -%}
{%- block html_head_js_mathjax -%}{%- endblock html_head_js_mathjax -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{%- block extra_css -%}
<style type="text/css">
/* grainbreak: the math is MathML, rendered at build time */
.jp-RenderedMarkdown math[display="block"], .jp-RenderedLatex math[display="block"] {
  margin: 0.6em 0; overflow-x: auto; overflow-y: hidden; }
</style>
{%- endblock extra_css -%}
{% block data_latex scoped %}
<div class="jp-RenderedLatex jp-OutputArea-output {{ extra_class }}" data-mime-type="text/latex">
{{ output.data['text/latex'] | latex_output_to_mathml }}
</div>
{%- endblock data_latex %}
"""
OFFLINE_TEMPLATE_NAME = "grainbreak_offline.html.j2"


def notebook_exporter(**options):
    """An nbconvert HTMLExporter (lab template) whose page is self-contained: math as MathML, no
    CDN script.  `options` go to HTMLExporter (embed_images=True, exclude_input_prompt=True, ...)."""
    import jinja2
    from nbconvert import HTMLExporter

    class OfflineHTMLExporter(HTMLExporter):
        @jinja2.pass_context
        def markdown2html(self, context, source):  # same as HTMLExporter's, with the MathML renderer
            cell = context.get("cell", {})
            path = context.get("resources", {}).get("metadata", {}).get("path", "")
            return markdown_to_html(source, attachments=cell.get("attachments", {}),
                                    embed_images=self.embed_images, path=path,
                                    anchor_link_text=self.anchor_link_text,
                                    exclude_anchor_links=self.exclude_anchor_links, **self.lexer_options)

        def default_filters(self):
            yield from super().default_filters()
            yield ("markdown2html", self.markdown2html)
            yield ("latex_output_to_mathml", latex_output_to_mathml)

    options.setdefault("template_name", "lab")
    return OfflineHTMLExporter(
        extra_loaders=[jinja2.DictLoader({OFFLINE_TEMPLATE_NAME: OFFLINE_TEMPLATE})],
        template_file=OFFLINE_TEMPLATE_NAME, **options)


def notebook_html(nb, name: str = "notebook", **options) -> str:
    """The executed notebook `nb` as one self-contained HTML page; RuntimeError if anything in it would
    still be loaded from the network."""
    exporter = notebook_exporter(**options)
    body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": name}})
    loads = external_loads(body)
    if loads:
        raise RuntimeError("the notebook's HTML would load from the network: "
                           + "; ".join(f"<{x.tag} {x.attr}> {x.url}" for x in loads))
    return body


# ------------------------------------------------------------------------------- the offline scan


class Load(NamedTuple):
    tag: str   # the element (or "style"/"script" for CSS and inline scripts)
    attr: str  # the attribute, "css" or "script"
    url: str


_SCHEME = re.compile(r"^([a-zA-Z][a-zA-Z0-9+.\-]*):")
_NETWORK_SCHEMES = {"http", "https", "ftp", "ws", "wss", "file"}  # file: = outside the build's folder


def is_external(url: str) -> bool:
    """Whether a URL points outside the page's folder tree: a network scheme, an absolute file: URL or a
    protocol-relative //host (backslashes count as slashes, as browsers read them)."""
    u = re.sub(r"[\t\n\r]", "", url).strip().replace("\\", "/")
    if u.startswith("//"):
        return True
    m = _SCHEME.match(u)
    return bool(m) and m.group(1).lower() in _NETWORK_SCHEMES


_CSS_URL = re.compile(r"""url\(\s*(?P<q>['"]?)(?P<url>.*?)(?P=q)\s*\)""", re.I | re.S)
_CSS_IMPORT = re.compile(r"""@import\s+(?P<q>['"])(?P<url>.*?)(?P=q)""", re.I)
_SCRIPT_URL = re.compile(r"""(?:https?|wss?|ftp):(?://|\\\\)[^\s'"`<>)]+|['"`](?://)[^\s'"`<>/]+\.[^\s'"`<>]*""",
                         re.I)
_URL_ATTRS = {"src", "data", "poster", "background", "xlink:href", "manifest", "codebase", "archive",
              "longdesc", "lowsrc", "dynsrc", "icon"}
_LINK_TAGS = {"a", "area"}  # href on these is a hyperlink: nothing is loaded


def _css_urls(css: str):
    for rx in (_CSS_URL, _CSS_IMPORT):
        for m in rx.finditer(css):
            yield m.group("url")


class _Scan(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.loads: list[Load] = []
        self.links: list[str] = []
        self._in = None  # "style" | "script" while inside one

    def _check(self, tag, attr, url):
        if url is not None and is_external(url):
            self.loads.append(Load(tag, attr, url.strip()))

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for name, value in attrs:
            if value is None:
                continue
            if name == "href":
                if tag in _LINK_TAGS:
                    if is_external(value):
                        self.links.append(value.strip())
                else:  # <link>, <base>, SVG <image>/<use>/<script>/<feImage>, ...
                    self._check(tag, name, value)
            elif name in _URL_ATTRS:
                self._check(tag, name, value)
            elif name in ("srcset", "imagesrcset"):
                for cand in value.split(","):
                    if cand.strip():
                        self._check(tag, name, cand.split()[0])
            elif name == "style":
                for url in _css_urls(value):
                    self._check(tag, "style", url)
        if tag == "meta" and (a.get("http-equiv") or "").lower() == "refresh":
            m = re.search(r"url\s*=\s*['\"]?([^'\";]+)", a.get("content") or "", re.I)
            if m:
                self._check(tag, "content", m.group(1))
        if tag in ("style", "script"):
            self._in = tag

    def handle_endtag(self, tag):
        if tag == self._in:
            self._in = None

    def handle_data(self, data):
        if self._in == "style":
            for url in _css_urls(data):
                self._check("style", "css", url)
        elif self._in == "script":  # a static scan cannot tell a fetch from a string: any URL counts
            for m in _SCRIPT_URL.finditer(data):
                self.loads.append(Load("script", "script", m.group(0).strip("'\"`")))


def _scan(html_text: str) -> _Scan:
    s = _Scan()
    s.feed(html_text)
    s.close()
    return s


def external_loads(html_text: str) -> list[Load]:
    """Everything the page would fetch from outside its folder tree (empty: the page works offline)."""
    return _scan(html_text).loads


def external_links(html_text: str) -> list[str]:
    """The page's hyperlinks to other sites (<a href>, <area href>): followed only on a click."""
    return _scan(html_text).links
