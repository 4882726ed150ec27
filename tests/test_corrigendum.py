"""The corrigendum of the errata report: corrected equations in the paper's notation and term order.

For every typo the audit finds (run here on the whole transcription, against the derivation of this
session): the corrected LaTeX the report shows parses back (sympy's LaTeX parser, independent of our
printer) to an expression that, put back into the transcription as a reader's proposal
(`grainbreak audit --file`), is judged consistent with the derivation; it differs from the rendering
of the printed transcription only by the edit (character similarity >= MIN_SIMILARITY, the marks
removed it is the unmarked corrected form, and the characters a diff changes are no more than the
marked ones); and the report built from a clean build opens with one section per erratum.
"""

from __future__ import annotations

import difflib
import re
from pathlib import Path

import pytest
import sympy as sp
import yaml

from grainbreak.audit.incremental import audit
from grainbreak.audit.latex_view import MARK_COLOR
from grainbreak.outputs.corrigendum import ORDER
from grainbreak.paper.files import load_symbols

REPO = Path(__file__).resolve().parent.parent
PAPER = REPO / "paper"
#: the least character similarity (difflib ratio) of a corrected to the printed rendering
MIN_SIMILARITY = 0.9
#: characters the diff may change beyond the marked ones
SLACK = 16

pytest.importorskip("antlr4", reason="sympy's LaTeX parser needs antlr4-python3-runtime (environment.lock)")
from sympy.parsing.latex import parse_latex  # noqa: E402


@pytest.fixture(scope="module")
def typos(derivation_json):
    entries = audit(str(PAPER), derivation_json, None, conventions=False).entries
    found = [e for e in entries if e["status"] == "typo" and e.get("corrected_latex")]
    assert len(found) >= 5, [(e["id"], e["item"]) for e in found]  # (35) K1e, K2e, (41), (47), (57) at least
    return found


def _group_end(s, i):
    """Index just past the brace group that opens at s[i] == '{'."""
    depth = 0
    for j in range(i, len(s)):
        depth += {"{": 1, "}": -1}.get(s[j], 0)
        if depth == 0:
            return j + 1
    raise ValueError(f"unbalanced braces in {s!r}")


def unmark(marked: str) -> tuple[str, list]:
    """The marked LaTeX without its marks (a struck-out term dropped with its sign), and the marked parts."""
    out, parts, i = "", [], 0
    opener = "{\\color{" + MARK_COLOR + "}"
    while True:
        k = marked.find(opener, i)
        if k < 0:
            return out + marked[i:], parts
        end = _group_end(marked, k)
        inner = marked[k + len(opener):end - 1]
        if inner.startswith("\\cancel{"):  # struck out: dropped, with the sign in front of it
            head = out + marked[i:k]
            out = re.sub(r"\s*[-+]\s*$", "", head)
            parts.append(("struck", inner))
        else:
            assert inner.startswith("{") and inner.endswith("}"), inner
            out += marked[i:k] + inner[1:-1]
            parts.append(("marked", inner[1:-1]))
        i = end


def parse_back(tex: str, names: dict):
    """sympy's LaTeX parser on our LaTeX, each symbol's printed LaTeX replaced by a placeholder first."""
    place, text = {}, tex
    for n, (sym, latex) in enumerate(sorted(names.items(), key=lambda kv: -len(kv[1]))):
        pat = r"(?<![\\A-Za-z])" + re.escape(latex) + r"(?![A-Za-z])"
        if re.search(pat, text):
            ph = f"q_{{{n}}}"
            text = re.sub(pat, lambda _m, ph=ph: ph, text)
            place[sp.Symbol(ph)] = sym
    # a placeholder before a parenthesis is a product, not a function call
    text = re.sub(r"(q_\{\d+\})\s*\\left\(", r"\1 \\cdot \\left(", text)
    return parse_latex(text).xreplace(place)


def test_corrected_latex_parses_back_and_passes_the_audit(typos, derivation_json, tmp_path):
    symbols = load_symbols(str(PAPER))
    names = {sp.Symbol(k): str(v.get("latex", k)) for k, v in symbols.items()}
    checked = []
    for e in typos:
        raw = yaml.safe_load((PAPER / "equations" / f"eq{int(e['id']):02d}.yaml").read_text())
        item = next(it for it in raw["items"] if it["item"] == e["item"])
        if "(i" in e["corrected_latex"] or "(j" in e["corrected_latex"]:
            continue  # index notation (57): sympy's parser reads kappa(i) as a product; the similarity test covers it
        rhs_tex = e["corrected_latex"].split(" = ", 1)[1] if item.get("lhs") is not None else e["corrected_latex"]
        # the symbols of this item only (two symbols may print alike: theta and theta_c are both \theta)
        mine_names = {k: v for k, v in names.items() if re.search(r"\b" + re.escape(str(k)) + r"\b", e["corrected"])}
        expr = parse_back(rhs_tex, mine_names)
        assert expr.free_symbols <= set(mine_names), (e["id"], e["item"], expr.free_symbols - set(mine_names))
        item["rhs" if "rhs" in item else "expr"] = sp.sstr(expr)
        item.pop("latex", None)
        proposal = tmp_path / f"eq{int(e['id']):02d}.yaml"
        proposal.write_text(yaml.safe_dump(raw, sort_keys=False, allow_unicode=True))
        again = audit(str(PAPER), derivation_json, None, ids=[e["id"]], items=[e["item"]], extra=[str(proposal)],
                      conventions=False).entries
        mine = [x for x in again if (x["id"], x["item"]) == (e["id"], e["item"])]
        assert [x["status"] for x in mine] == ["consistent"], (e["id"], e["item"], sp.sstr(expr), mine[0]["evidence"])
        checked.append(f"({e['id']}) {e['item']}")
    assert len(checked) >= 4, checked
    print(f"\nparsed back and consistent with the derivation: {', '.join(checked)}")


def test_corrected_latex_differs_from_the_printed_only_in_the_edit(typos):
    lines = []
    for e in typos:
        printed, corrected, marked = e["printed_latex"], e["corrected_latex"], e["corrected_latex_marked"]
        plain, parts = unmark(marked)
        assert plain == corrected, (e["id"], e["item"])  # the marks add nothing but marks
        assert parts, (e["id"], e["item"], "no change marked")
        ratio = difflib.SequenceMatcher(None, printed, corrected, autojunk=False).ratio()
        assert ratio >= MIN_SIMILARITY, (e["id"], e["item"], ratio)
        # the difference is no larger than the edit: the characters the diff changes (on either side)
        # are at most the marked ones (a struck-out part counts with its sign), plus SLACK for the
        # brackets an inserted factor or a changed power brings along
        changed = sum(max(i2 - i1, j2 - j1) for tag, i1, i2, j1, j2 in
                      difflib.SequenceMatcher(None, printed, corrected, autojunk=False).get_opcodes() if tag != "equal")
        marked_chars = sum(len(v) + (3 if k == "struck" else 0) for k, v in parts)
        assert changed <= marked_chars + SLACK, (e["id"], e["item"], changed, marked_chars)
        lines.append(f"({e['id']}) {e['item']}: similarity {ratio:.3f}, {changed} characters changed, "
                     f"{marked_chars} marked in {len(parts)} part(s): "
                     + "; ".join(f"{k} {v}" for k, v in parts))
    print("\n" + "\n".join(lines))


def test_the_report_opens_with_one_section_per_erratum(clean_build):
    import json

    work, _ = clean_build
    page = (work / "results/errata/errata.html").read_text()
    rep = json.loads((work / "results/errata/errata.json").read_text())
    body = page.split("<body>", 1)[1]
    first_h2 = re.search(r"<h2[^>]*>(.*?)</h2>", body).group(1)
    assert first_h2 == "Corrigendum"
    sections = re.findall(r"<section class='erratum (\w+)' id='([^']+)'>", page)
    expected = [e for e in rep["entries"] if e["status"] in ORDER]
    assert len(sections) == len(expected)
    statuses = [s for s, _ in sections]
    assert statuses == sorted(statuses, key=ORDER.index)  # the errata first, ambiguous and unverifiable after
    for e in expected:
        if e["status"] == "typo" and e.get("corrected_latex_marked"):
            sec = page.split(f"id='e-{e['id']}-{e['item']}'", 1)[1].split("</section>", 1)[0]
            corrected = sec.split("<dt>Corrected</dt>", 1)[1].split("</dd>", 1)[0]
            assert f'mathcolor="{MARK_COLOR}"' in corrected, (e["id"], e["item"])  # the change is marked
            assert "<dt>As printed</dt>" in sec and "<dt>Impact</dt>" in sec
    # the full table follows, filterable without a script
    assert "<script" not in page
    assert "type='radio' name='status' id='f-typo'" in page and "#f-typo:checked ~ table.entries" in page
    assert page.index("id='corrigendum'") < page.index("id='entries'")


def test_the_pages_mathml_from_the_memo_is_the_converted_one(clean_build, tmp_path, monkeypatch):
    """The errata page's MathML kept between builds (grainbreak.outputs.report_html.MathMemo): the clean
    build's memo holds every formula of its page, and the page from it is the page converted afresh;
    another latex2mathml is another key, under which everything is converted again, and the memo then
    holds that page's formulas only."""
    import json
    import shutil

    from grainbreak.core.memo import Memo
    from grainbreak.outputs import report_html

    work, _ = clean_build
    rep = json.loads((work / "results/errata/errata.json").read_text())
    kind = report_html.MathMemo.KIND
    shutil.copytree(work / ".snakemake/grainbreak" / kind, tmp_path / kind)
    memo = Memo(str(tmp_path))
    converted, real = [], report_html.mathml
    monkeypatch.setattr(report_html, "mathml", lambda tex, display="inline": converted.append(tex) or real(tex, display))
    warm = report_html.to_html(rep, memo)
    assert converted == []  # nothing converted: the build's memo has them all
    fresh = report_html.to_html(rep)  # no memo: every formula converted
    assert warm == fresh and len(converted) > 150, len(converted)
    n, converted[:] = len(converted), []
    monkeypatch.setattr(report_html, "_converter_digest", lambda: "another latex2mathml")
    assert report_html.to_html(rep, memo) == fresh and len(converted) == n
    (key,) = memo.keys(kind)
    assert key == report_html.MathMemo(memo).key and len(memo.get(kind, key)) == n
