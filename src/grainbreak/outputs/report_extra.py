"""Two sections of the errata report, as data and as Markdown / HTML: the robustness table (every
verdict over the box of what the paper leaves open, results/robustness/robustness.json) and the
effect of the release choice at breakage (entry solver/breakage_release)."""

from __future__ import annotations

import html

__all__ = ["robustness_view", "release_view", "robustness_md", "robustness_html", "release_md",
           "release_html"]

KIND_LABEL = {"claim": "claim", "finding": "validity finding", "fig5_category": "Fig. 5", "fig5_number": "Fig. 5 number"}


def _label(key):
    parts = key.split("|")
    if parts[0] == "claim":
        return f"{parts[1]} ({', '.join(parts[2:])})"
    if parts[0] == "finding":
        return f"{parts[1]}: {parts[2]}"
    return " ".join(parts[1:])


def robustness_view(rob):
    """The robustness table of the report: one row per verdict, the claims first."""
    if not rob:
        return None
    order = {"claim": 0, "finding": 1, "fig5_category": 2, "fig5_number": 3}
    rows = []
    for key, e in sorted(rob["items"].items(), key=lambda kv: (order[kv[1]["kind"]], kv[0])):
        if e["kind"] == "fig5_number":
            over = (f"{e['min']:.4g} .. {e['max']:.4g}" if e["min"] is not None else "undefined")
        else:
            over = e["box_verdict"] + " (" + ", ".join(f"{v} {100 * x:.1f} %" for v, x in
                                                      sorted(e["shares"].items(), key=lambda t: -t[1])) + ")"
        dec = [f"{d['unknown']} (S = {d['first_order']:.2f}{'*' if d['changes_alone'] else ''})"
               for d in e["deciding"] if d["first_order"] >= 0.05 or d["changes_alone"]][:3]
        ours = e["ours"]
        rows.append({"item": key, "kind": KIND_LABEL[e["kind"]], "label": _label(key),
                     "ours": f"{ours:.4g}" if isinstance(ours, float) else str(ours), "over_box": over,
                     "deciding": ", ".join(dec) or "none", "sentence": e["sentence"]})
    return {"n": rob["n"], "n_evaluable": rob["n_evaluable"], "not_evaluable": rob["not_evaluable"],
            "design": rob["design"], "seed": rob["seed"], "box": rob["box"], "command": rob["command"], "rows": rows}


def release_view(entries):
    """F after breakage under each release choice at every paper set (from the entry's impact)."""
    for e in entries:
        if (e["id"], e["item"]) == ("solver", "breakage_release") and e.get("impact"):
            rel = e["impact"]["release"]
            return [{"set": s, **{f"{how}|{q}": v[q] for how, v in row.items() for q in ("F_after", "F_end")},
                     **{f"{how}|pct": (v.get("percent") or {}).get("F_after") for how, v in row.items()},
                     "capped": sorted({c for v in row.values() for c in v["sliding_after"] + v["rolling_after"]})}
                    for s, row in rel.items()]
    return None


INTRO = ("Every verdict of this report evaluated over the box of what the paper leaves open ({box}): {n} points "
         "of a seeded {design} sample (seed {seed}), {ok} evaluable{bad}, plus a one-at-a-time scan around our "
         "choices. Over the box: the verdict if it is the same everywhere (holds / partial / fails; a validity "
         "finding holds where it is present), else depends, with the shares. Deciding unknowns: first-order "
         "index S (share of the verdict's variance explained by that unknown alone; * = changing it alone, from "
         "our choices, changes the verdict). Measured by `{cmd}`.")


def _intro(r):
    bad = "".join(f"; not evaluable: {n} ({why})" for why, n in r["not_evaluable"].items())
    box = "; ".join(f"{k} {v}" for k, v in r["box"].items())
    return INTRO.format(box=box, n=r["n"], design=r["design"], seed=r["seed"], ok=r["n_evaluable"], bad=bad,
                        cmd=r["command"])


#: the section's text when the study is not part of the build
NOT_BUILT = ("Not part of this build (config robustness.in_report: false): the study evaluates every verdict at "
             "each point of its sample (config robustness.n), which costs more than the rest of the build (its CPU "
             "time: README, Robustness). `snakemake -j2 robustness` builds results/robustness/ alone; with "
             "robustness.in_report: true the default build makes it and this report carries its table.")
HEADING = "Robustness of every verdict over what the paper leaves open"


def robustness_md(rep):
    """The robustness section as lines of Markdown (a note if the study was not built)."""
    r = rep.get("robustness")
    if not r:
        return ["", f"## {HEADING}", "", NOT_BUILT]
    esc = lambda s: str(s).replace("|", "\\|")  # noqa: E731
    L = ["", f"## {HEADING}", "", _intro(r), "",
         "| kind | verdict | ours | over the box | deciding unknowns | in words |", "|---|---|---|---|---|---|"]
    L += [f"| {x['kind']} | {esc(x['label'])} | {esc(x['ours'])} | {esc(x['over_box'])} | {esc(x['deciding'])} | "
          f"{esc(x['sentence'])} |" for x in r["rows"]]
    return L


def robustness_html(rep):
    """The robustness section as lines of HTML (a note if the study was not built)."""
    r = rep.get("robustness")
    esc = html.escape
    if not r:
        return [f"<h2>{HEADING}</h2>", f"<p>{esc(NOT_BUILT)}</p>"]
    H = [f"<h2>{HEADING}</h2>", f"<p>{esc(_intro(r))}</p>",
         "<table><tr><th>kind</th><th>verdict</th><th>ours</th><th>over the box</th><th>deciding unknowns</th>"
         "<th>in words</th></tr>"]
    H += [f"<tr><td>{esc(x['kind'])}</td><td>{esc(x['label'])}</td><td>{esc(x['ours'])}</td><td>{esc(x['over_box'])}"
          f"</td><td>{esc(x['deciding'])}</td><td>{esc(x['sentence'])}</td></tr>" for x in r["rows"]]
    H.append("</table>")
    return H


RELEASE_INTRO = ("F after breakage on the mechanical route (incremental solver) when the bonds' force is released "
                 "in one implicit step (instantaneous) or in substeps (gradual), config solver.breakage_release; "
                 "every end state checked against every contact law and cap (entry solver/breakage_release).")


def _release_rows(rows):
    hows = sorted({k.split("|")[0] for r in rows for k in r if "|" in k})
    return hows, [[r["set"], *[f"{r[f'{h}|F_after']:.5g}" for h in hows],
                   *[("—" if r[f"{h}|pct"] is None else f"{r[f'{h}|pct']:+.3f} %") for h in hows],
                   ", ".join(r["capped"]) or "none"] for r in rows]


def _release_head(hows):
    return ["set", *[f"F after, {h} (N)" for h in hows], *[f"{h} vs ours" for h in hows],
            "at a cap after breakage (compressed)"]


def release_md(rep):
    """The release section (F after breakage under each release choice) as lines of Markdown; none without it."""
    rows = rep.get("release")
    if not rows:
        return []
    hows, table = _release_rows(rows)
    head = _release_head(hows)
    L = ["", "## Release of the bonds' force at breakage", "", RELEASE_INTRO, "",
         "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    L += ["| " + " | ".join(t) + " |" for t in table]
    return L


def release_html(rep):
    """The release section (F after breakage under each release choice) as lines of HTML; none without it."""
    rows = rep.get("release")
    if not rows:
        return []
    hows, table = _release_rows(rows)
    head = _release_head(hows)
    H = ["<h2>Release of the bonds' force at breakage</h2>", f"<p>{html.escape(RELEASE_INTRO)}</p><table><tr>"
         + "".join(f"<th>{html.escape(h)}</th>" for h in head) + "</tr>"]
    H += ["<tr>" + "".join(f"<td>{html.escape(x)}</td>" for x in t) + "</tr>" for t in table]
    H.append("</table>")
    return H
