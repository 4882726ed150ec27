"""The captions of the build's figures and pages, in words, with the numbers of the build: for
Snakemake's report (`snakemake --report`, rule captions: the RST templates of workflow/report/
rendered with the contexts below) and for results/report.html (the same rendered text).

A context is made from the files the figure is drawn from -- never typed: the parameter values,
breakage points and differences of Fig. 5 (results/data/fig5.json and its DEM run), of Figs. 6, 7
(results/data/fig{6,7}.json), the counts of the errata report, and a parameter study's config
entry and summary (what was varied over which values, the route, which criterion governs where).
"""

from __future__ import annotations

import jinja2

from .figdata import QUANTITIES, fig5_dem_differences

__all__ = ["ROUTE_WORDS", "render", "vary_words", "governs_words", "fig5_context", "sec3_context",
           "study_context", "errata_context", "per_study"]

#: a study's route in words (grainbreak.model.choices.ROUTES)
ROUTE_WORDS = {"closed": "closed form", "events": "exact event-driven path", "incremental": "incremental solver"}


def render(template: str, context: dict) -> str:
    """A caption template (Jinja2; an unknown name is an error, not an empty string) with its context."""
    env = jinja2.Environment(undefined=jinja2.StrictUndefined, keep_trailing_newline=True, autoescape=False)
    return env.from_string(template).render(**context)


def _g(x, digits=4):
    return f"{x:.{digits}g}"


def _values(spec):
    """One varied parameter's values in words: a list, or a lin / log range (with extra values)."""
    if isinstance(spec, list):
        return " and ".join(", ".join(str(v) for v in spec).rsplit(", ", 1)), len(spec)
    extra = spec.get("extra") or []
    (kind, (a, b, n)), = ((k, v) for k, v in spec.items() if k != "extra")
    words = f"from {_g(a)} to {_g(b)} ({n} values{', log' if kind == 'log' else ''})"
    if extra:
        words += " and " + ", ".join(_g(v) for v in extra)
    return words, n + len(extra)


def vary_words(vary: dict) -> str:
    """e.g. 'alpha from 1 to 10 (37 values) × beta from 0.2 to 5 (37 values, log)'."""
    return " × ".join(f"{name} = {_values(spec)[0]}" if isinstance(spec, list) else f"{name} {_values(spec)[0]}"
                      for name, spec in vary.items())


def governs_words(criteria: dict, points: int) -> str:
    """Which criterion governs where: 'shear governs everywhere', or the counts."""
    named = {("no breakage" if k == "None" else k): v for k, v in criteria.items()}
    if len(named) == 1:
        (k, v), = named.items()
        return "no breakage anywhere" if k == "no breakage" else f"{k} governs everywhere"
    parts = [f"{k} at {v}" if k == "no breakage" else f"{k} governs at {v}" for k, v in
             sorted(named.items(), key=lambda kv: -kv[1])]
    return ", ".join(parts) + f" of {points} points"


def study_context(summary: dict) -> dict:
    """A study's caption, from its summary (which carries its config entry: vary, base, route)."""
    moves = []
    for q, (sym, unit, f) in (*QUANTITIES.items(), ("rel_drop", ("relative drop", "", 1.0))):
        m = summary.get(q)
        if m:
            lo, hi = (_g(0.0 if abs(v) < 1e-12 else v * f) for v in (m["min"], m["max"]))
            u = f" {unit}" if unit else ""
            moves.append(f"{sym} {lo}{u} everywhere" if lo == hi else f"{sym} from {lo} to {hi}{u}")
    st = summary["statuses"]
    status = ("" if set(st) == {"ok"} else
              "; status " + ", ".join(f"{k} at {v}" for k, v in sorted(st.items(), key=lambda kv: -kv[1])))
    return {"name": summary["study"], "vary": vary_words(summary["vary"]), "base": summary["base"],
            "route": ROUTE_WORDS.get(summary["route"], summary["route"]), "points": summary["points"],
            "governs": governs_words(summary["criteria"], summary["points"]), "moves": "; ".join(moves),
            "status": status}


def _bk(b, contact=False):
    """A breakage in words: 'shear at Δ_b = 3.103 µm, F_b = 4.2 N → 1.4 N'."""
    if not b or b.get("Delta_b") is None:
        return "no breakage"
    where = f" (at {b['contact']})" if contact and b.get("contact") else ""
    return (f"{b['criterion']}{where} at Δ_b = {b['Delta_b'] * 1e6:.4g} µm, F_b = {b['F_b']:.4g} N → "
            f"{b['F_after']:.4g} N")


def _diff(d):
    return ", ".join(f"{sym} {d[q][0]:+.3g} {unit} ({100 * d[q][1]:+.2f} %)" if d[q] else f"{sym} n/a"
                     for q, (sym, unit, _) in QUANTITIES.items())


def fig5_context(data: dict, dem: dict) -> dict:
    """Fig. 5: the set, both closed forms, the solver, our DEM and its differences."""
    p = data["parameters"]
    d = fig5_dem_differences(data, dem)
    sv = data["solver"]
    return {"alpha": _g(p["k1s"] / p["k2s"]), "beta": _g(p["k2n"] / p["k2s"]), "k2s": _g(p["k2s"]),
            "kL": _g(p["kL"]), "derived": _bk(data["sets"]["derived"]["result"]),
            "printed": _bk(data["sets"]["printed"]["result"]),
            "solver": _bk(sv["breakage"], True), "rotations": sv["rotations"], "broken_tension": sv["broken_tension"],
            "lammps_version": dem["lammps_version"], "dem": _bk(dem["lammps"]["breakage"], True),
            "dem_solver": _bk(dem["solver"]["breakage"], True),
            "minus_derived": _diff(d["derived"]), "minus_solver": _diff(d["solver"])}


def sec3_context(data: dict) -> dict:
    """Figs. 6, 7: per set, where each route breaks in the element's strain and stress."""
    vary = "alpha" if data["figure"] == "fig6" else "beta"
    sets = []
    for name, s in data["sets"].items():
        routes = {}
        for key in ("closed_derived", "closed_printed", "solver"):
            r = s[key]
            if not r["break_index"]:
                routes[key] = "no breakage"
                continue
            i, j = r["break_index"]
            a, b = r["points"][i], r["points"][j]
            words = (f"{r['breakage']['criterion']} at −ε₂ = {-a['eps2'] * 1e3:.3g} ‰, −σ_d = {-a['sigma_d']:.4g} → "
                     f"{-b['sigma_d']:.4g} N/m")
            if key == "solver":
                words += (f" (−ε₂ then {-b['eps2'] * 1e3:.3g} ‰; average stress {-a['sigma_d_avg']:.4g} → "
                          f"{-b['sigma_d_avg']:.4g} N/m)")
            routes[key] = words
        sets.append({"name": name, "value": _g(s[vary]), "routes": routes})
    first = next(iter(data["sets"].values()))["parameters"]
    other = "beta" if vary == "alpha" else "alpha"
    return {"figure": data["figure"][3:], "symbol": "α" if vary == "alpha" else "β",
            "values": " and ".join(s["value"] for s in sets), "other": "β" if other == "beta" else "α",
            "other_value": _g(first["k2n"] / first["k2s"] if other == "beta" else first["k1s"] / first["k2s"]),
            "k2s": _g(first["k2s"]), "sets": sets, "rotations": data["solver"]["rotations"]}


def errata_context(report: dict) -> dict:
    """The errata report's counts, and the verdicts on the paper's statements, in words."""
    summary = report["summary"]
    counts = summary["counts"]
    verdicts = {}
    for v in summary["claims"].values():
        if "derived" in v:
            verdicts[v["derived"]] = verdicts.get(v["derived"], 0) + 1
    return {"entries": sum(counts.values()), "errata": summary["errata"],
            "counts": ", ".join(f"{v} {k}" for k, v in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))),
            "claims": ", ".join(f"{v} {k}" for k, v in sorted(verdicts.items(), key=lambda kv: (-kv[1], kv[0])))
            + f" (of {sum(verdicts.values())})"}


def per_study(captions: dict) -> str:
    """One caption file for every study: Snakemake's report opens one caption file for all the outputs
    of a rule and renders it (Jinja2) with the job's wildcards, so the file picks its study's text by
    snakemake.wildcards.study.  captions: {study: rendered caption} (names: letters, digits, _)."""
    out = []
    for k, (name, text) in enumerate(captions.items()):
        if "{" in text or "}" in text:
            raise ValueError(f"study {name}: a caption must not contain braces (Jinja2)")
        out.append(f"{'{% if' if k == 0 else '{% elif'} snakemake.wildcards.study == \"{name}\" %}}\n{text.strip()}\n")
    return "".join(out) + ("{% endif %}\n" if out else "")
