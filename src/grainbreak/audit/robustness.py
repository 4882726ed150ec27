"""Robustness of every verdict over what the paper leaves open (config `robustness`): the box, its
space-filling sample, and the evaluation of one point.

A point fixes every unknown of the box -- k^L/k2s, mu^L sigma^L, mu^m (config `choices`), the named
choices theta_b_energy and broken_contact_tension, and the Sec. 3 readings of (44)-(56) (config
`sec3`).  At a point we evaluate, on the fastest route that is exact for each:

* every claim of paper/claims.yaml by grainbreak.audit.claims itself (closed form, derived and
  printed; the claims are statements about the paper's route), at the point's Sec. 3 readings: the
  route through Sec. 3 takes sec3.eps1_sign, so the main verdict is the point's reading of (44)
  (tested; the claims' verdict_other_reading_of_44 is the other one, not used here);
* every validity finding of the closed form at the paper's parameter sets (closedform.validity:
  a cap reached or a contact opening before breakage, the energy-balance rotation against (17));
* the Fig. 5 numbers: derived and printed closed form (Delta_b, F_b, F_after of the energy balance,
  theta_b, criterion), and the exact event path (Delta_b, F_b, F_after of the mechanical route) --
  the closed form is exact for Delta_b, F_b only where nothing caps or opens before breakage
  (`closed_form_exact`).

grainbreak.audit.robustness_summary turns the rows into verdicts over the box.
"""

from __future__ import annotations

import copy
import math
import re

import numpy as np
from scipy.stats import qmc

from ..core.errors import GrainbreakError
from ..model.parameters import figure_sets, resolve, resolve_choices
from ..solve.closedform import breakage
from ..solve.events import solve_events
from .claims import evaluate_claims

__all__ = ["UNKNOWNS", "FINDINGS", "dimensions", "sample", "ours", "config_at", "chunk", "classify",
           "evaluate_point", "oat_points"]

#: the unknowns a box may vary -> the config section they live in
UNKNOWNS = {"kL_over_k2s": "choices", "muL_sigmaL": "choices", "mu_m": "choices", "theta_b_energy": "choices",
            "broken_contact_tension": "choices", "contacts_per_particle": "sec3", "cell_area": "sec3",
            "stiffness_in_56": "sec3", "tangential_from": "sec3", "eps1_sign": "sec3"}
#: the kinds of closedform.validity notes: (pattern, label with {0} = the contact)
FINDINGS = (
    (re.compile(r"^contact (\S+) opens before breakage"), "contact {0} opens before breakage"),
    (re.compile(r"^contact (\S+) slides before breakage"), "contact {0} slides before breakage"),
    (re.compile(r"^lateral spring (\S+) would pull"), "lateral spring {0} would pull (opens) before breakage"),
    (re.compile(r"^lateral cap reached before breakage"), "the lateral cap of (18) is reached before breakage"),
    (re.compile(r"energy-balance rotation violates the cap"), "the energy-balance rotation violates the cap of (17)"),
)
#: findings that concern the path before breakage (where the closed form's Delta_b, F_b are not exact)
PRE_BREAKAGE = ("opens before breakage", "slides before breakage", "would pull", "reached before breakage")
FIG5_KEYS = ("Delta_b", "F_b", "F_after", "theta_b")


def dimensions(box):
    """[(name, spec)] of the box in UNKNOWNS order; spec a list or {log|lin: [a, b]}."""
    return [(k, box[k]) for k in UNKNOWNS if k in box]


def _value(spec, u):
    if isinstance(spec, list):
        return spec[min(int(u * len(spec)), len(spec) - 1)]
    (kind, (a, b)), = spec.items()
    if kind == "log":
        return float(10 ** (math.log10(a) + u * (math.log10(b) - math.log10(a))))
    return float(a + u * (b - a))


def sample(rob):
    """The seeded space-filling sample of the box: a list of points {unknown: value} (the order of the
    points is the design's; chunks take consecutive slices)."""
    dims = dimensions(rob["box"])
    if rob["design"] == "sobol":
        eng = qmc.Sobol(d=len(dims), scramble=True, seed=rob["seed"])
        n = rob["n"]
        m = int(round(math.log2(n)))
        u = eng.random_base2(m) if 2**m == n else eng.random(n)
    else:
        u = qmc.LatinHypercube(d=len(dims), seed=rob["seed"]).random(rob["n"])
    return [{k: _value(spec, float(row[j])) for j, (k, spec) in enumerate(dims)} for row in u]


def chunk(points, i, n):
    """The i-th of n consecutive slices of equal size (the last may be shorter or empty) of `points`."""
    size = math.ceil(len(points) / n)
    return points[i * size:(i + 1) * size]


def ours(cfg):
    """Our choice of every unknown of the box (cell_area as in the box: 'hexagonal' or V / R^2)."""
    out = {}
    for k, sec in UNKNOWNS.items():
        v = cfg[sec][k]
        if k == "cell_area" and v != "hexagonal":
            v = v / cfg["paper_constants"]["R"] ** 2
        out[k] = v
    return {k: out[k] for k, _ in dimensions(cfg["robustness"]["box"])}


def config_at(cfg, point):
    """The configuration with the point's unknowns in place of our choices."""
    c = copy.deepcopy(cfg)
    for k, v in point.items():
        if k == "cell_area" and v != "hexagonal":
            v = float(v) * cfg["paper_constants"]["R"] ** 2
        c[UNKNOWNS[k]][k] = v
    return c


def oat_points(cfg):
    """One-at-a-time scan: every unknown of the box over its values (lists) or `oat_values` points of its
    range, the others at our choices.  [(unknown, point)]."""
    rob = cfg["robustness"]
    base = ours(cfg)
    out = []
    for k, spec in dimensions(rob["box"]):
        if isinstance(spec, list):
            vals = list(spec)
        else:
            n = rob["oat_values"]
            vals = [_value(spec, j / (n - 1)) for j in range(n)]
        out += [(k, {**base, k: v}) for v in vals]
    return out


def classify(note):
    """A validity note -> its finding label (the note itself, numbers and all, if of no known kind)."""
    for pat, label in FINDINGS:
        m = pat.search(note)
        if m:
            return label.format(*m.groups())
    return note


def _claims(point_cfg, claims, derived, printed):
    out = {}
    for ent in evaluate_claims(claims, derived, printed, point_cfg, readings=False):
        for route, verdict in ent["verdict"].items():  # at the point's readings, eps1_sign included
            out[f"{ent['id']}|{route}"] = verdict
        for route, verdict in (ent.get("force_verdict") or {}).items():
            out[f"{ent['id']}|{route}|force"] = verdict
    return out


def _fig5(c, derived, printed, choices):
    p = resolve(c, c["figures"]["fig5"]["parameter_set"])
    out = {}
    for label, mod in (("derived", derived), ("printed", printed)):
        r = breakage(mod, p, choices, label)
        for k in FIG5_KEYS:
            out[f"{k}|{label}"] = getattr(r, k)
        out[f"criterion|{label}"] = r.criterion
        out[f"drop|{label}"] = None if r.F_after is None or not r.F_b else (r.F_b - r.F_after) / r.F_b
        if label == "derived":
            out["closed_form_exact"] = not any(s in n for n in r.validity for s in PRE_BREAKAGE)
            db = r.Delta_b
    for k in ("Delta_b", "F_b", "F_after"):
        d_, p_ = out[f"{k}|derived"], out[f"{k}|printed"]
        out[f"printed_vs_derived_pct|{k}"] = None if d_ in (None, 0) or p_ is None else 100 * (p_ / d_ - 1)
    sol = c["solver"]
    ev = solve_events(p, dmax=sol["dmax_over_delta_b"] * db, rotations=sol["rotations"], broken_tension=choices["broken_contact_tension"],
                      breakage_release=sol["breakage_release"], release_substeps=sol["release_substeps"])
    b = ev.breakage or {}
    for k in ("Delta_b", "F_b", "F_after"):
        out[f"{k}|events"] = b.get(k)
    out["criterion|events"] = b.get("criterion")
    return out


def evaluate_point(cfg, point, claims, derived, printed):
    """One row: the point's unknowns, every claim's verdict, every validity finding at every paper set
    (True where present), the Fig. 5 numbers.  A point where an evaluation fails gets status = the error."""
    c = config_at(cfg, point)
    row = {**point, "status": "ok"}
    try:
        choices = resolve_choices(c)
        row.update({f"claim|{k}": v for k, v in _claims(c, claims, derived, printed).items()})
        for name in figure_sets(c):
            r = breakage(derived, resolve(c, name), choices)
            for note in r.validity:
                row[f"finding|{name}|{classify(note)}"] = True
        row.update({f"fig5|{k}": v for k, v in _fig5(c, derived, printed, choices).items()})
    except (GrainbreakError, ArithmeticError, ValueError) as exc:
        # e.g. Sec. 3's angles (51), (53) are undefined where the small-displacement closed form moves disc 3
        # by more than R before breakage (math domain error): the point is reported as not evaluable
        row["status"] = f"{type(exc).__name__}: {exc}"
    for k, v in list(row.items()):
        if isinstance(v, (float, np.floating)) and not math.isfinite(v):
            row[k] = None
    return row
