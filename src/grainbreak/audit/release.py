"""The named choice `solver.breakage_release` in the errata report: what releasing the bonds' force
in one implicit step (instantaneous) or in substeps (gradual) does to the mechanical route at every
parameter set of the paper, with each end state checked against every contact law and cap
(grainbreak.solve.release)."""

from __future__ import annotations

from ..model.choices import BREAKAGE_RELEASE
from ..model.parameters import figure_sets, resolve, resolve_choices
from ..solve.closedform import breakage
from ..solve.incremental import solve_releases
from .entry import make_entry

__all__ = ["release_effect", "release_entry"]


def _pct(a, b):
    return None if a is None or b in (None, 0) else round(100.0 * (a - b) / b, 4)


def release_effect(derived_mod, config) -> dict:
    """Per paper set: F after breakage and at the end of the push under each release, the per-cent
    change of every other release against ours, the contacts at a cap after breakage, the law check."""
    sol = config["solver"]
    choices = resolve_choices(config)
    ours = sol["breakage_release"]
    out = {}
    for name in figure_sets(config):
        p = resolve(config, name)
        Db = breakage(derived_mod, p, choices).Delta_b
        row = {}
        # every release from the one path up to breakage (each curve that of its own solve call)
        curves = solve_releases(p, dmax=sol["dmax_over_delta_b"] * Db, steps=sol["steps"],
                                rotations=sol["rotations"], broken_tension=choices["broken_contact_tension"],
                                releases=BREAKAGE_RELEASE, release_substeps=sol["release_substeps"])
        for how in BREAKAGE_RELEASE:
            c = curves[how]
            b = c.breakage
            ia = b["index_after"]
            # at a cap with a cap > 0 (a contact in tension has a zero cap: its "rolling" is M = 0 anyway)
            compressed = {n for n, Fn in zip(c.contacts, c.forces[ia][:, 0]) if Fn < 0}
            row[how] = {"F_after": b["F_after"], "F_end": float(c.F[-1]),
                        "sliding_after": [n for n in b["sliding_after"] if n in compressed],
                        "rolling_after": [n for n in b["rolling_after"] if n in compressed],
                        "law_check": b["law_check"]}
        for how in BREAKAGE_RELEASE:
            if how != ours:
                row[how]["percent"] = {q: _pct(row[how][q], row[ours][q]) for q in ("F_after", "F_end")}
        out[name] = row
    return out


def release_entry(derived_mod, config):
    """The errata entry of the choice, its impact the per-cent changes at every paper set."""
    sol = config["solver"]
    ours = sol["breakage_release"]
    eff = release_effect(derived_mod, config)
    pct = {f"breakage_release={how}": {s: row[how]["percent"] for s, row in eff.items()}
           for how in BREAKAGE_RELEASE if how != ours}
    largest = max((v for a in pct.values() for s in a.values() for v in s.values() if v is not None), key=abs,
                  default=0.0)
    capped = {s: sorted(set(row[ours]["sliding_after"]) | set(row[ours]["rolling_after"])) for s, row in eff.items()}
    checks = {f"{s}/{how}": row[how]["law_check"] for s, row in eff.items() for how in BREAKAGE_RELEASE
              if row[how]["law_check"]}
    e = make_entry(
        "solver", "breakage_release", "ambiguous",
        "the laws (14), (15), (17) are rate-independent with caps: where a cap is active when the bonds break, "
        "the re-equilibrated state depends on how their force is released, which the paper does not say (it "
        "takes the energy balance (38)-(43))",
        f"our choice breakage_release = {ours!r} (config solver; gradual: {sol['release_substeps']} substeps). "
        "Compressed contacts at a friction or rolling cap after breakage (" + ours + "): " +
        "; ".join(f"{s}: {', '.join(c) if c else 'none'}" for s, c in capped.items()) +
        ". Every end state checked against every contact law and cap (instantaneous: also the flow rule of "
        "its one step): " + ("all satisfied" if not checks else "; ".join(f"{k}: {v}" for k, v in checks.items())),
        corrected=f"breakage_release = {ours!r} (our choice)")
    e.impact = {"scope": "mechanical route (incremental solver): F after breakage and at the end of the push, "
                         "every paper set; zero where no cap is active during the release",
                "percent": pct, "largest_percent": largest, "changes_figure": ["fig6", "fig7"],
                "release": eff}
    e.changes_figure = ["fig6", "fig7"]
    return e
