"""`grainbreak fit CURVE.csv`: the model fitted to a measured force-displacement curve through breakage
(grainbreak.verify.fit), with intervals, the residual and identifiability.

    grainbreak fit CURVE.csv [--free k2s,alpha,beta] [--derive auto|C_S|C_N|M_C|none]
                   [--parameter-set NAME] [--set NAME=VALUE ...] [--params FILE] [--choice NAME=VALUE ...]
                   [--rotations free|locked] [--broken-history reference|breakage]
                   [--release instantaneous|gradual] [--check profile|none]
                   [--out FIT.json] [--figure FIT.png] [--json]

CURVE.csv: columns Delta (m, the push) and F (N); '#' lines are comments.  Bad data: one line, exit 2.
"""

from __future__ import annotations

import json
import os
import sys

from ..core.errors import InputError
from ..core.jsonio import write_json
from ..model.choices import BREAKAGE_RELEASE, BROKEN_HISTORY, FIT_CHECK, FIT_DERIVE, ROTATIONS
from .options import overrides, parse_assignments

__all__ = ["add_fit_parser", "cmd_fit", "text"]


def add_fit_parser(sub, common):
    """The `fit` subcommand on the subparsers `sub`; common(sp) adds the config / parameter options."""
    f = sub.add_parser("fit", help="fit the model to a measured force-displacement curve through breakage")
    f.add_argument("curve", metavar="CURVE.csv", help="columns Delta (m) and F (N)")
    common(f)
    f.add_argument("--parameter-set", default="fig5", help="the set whose values the fixed parameters keep")
    f.add_argument("--choice", action="append", metavar="NAME=VALUE",
                   help="theta_b_energy=..., broken_contact_tension=spring|none")
    f.add_argument("--free", default="k2s,alpha,beta", help="comma-separated free parameters (default k2s,alpha,beta)")
    f.add_argument("--derive", choices=FIT_DERIVE, default="auto",
                   help="strength set from the data's breakage point (auto: the governing criterion's)")
    f.add_argument("--rotations", choices=ROTATIONS, default="free")
    f.add_argument("--broken-history", choices=BROKEN_HISTORY, default="reference",
                   help="broken bonds' springs from the reference configuration or unstretched at breakage (DEM)")
    f.add_argument("--release", choices=BREAKAGE_RELEASE, default=None, help="default: config solver")
    f.add_argument("--check", choices=FIT_CHECK, default="profile", help="profile check of the intervals")
    f.add_argument("--out", metavar="FILE", help="write the full result as JSON")
    f.add_argument("--figure", metavar="FILE", help="draw data, fit and residuals (.png or .pdf; both are written)")
    f.add_argument("--json", action="store_true", help="the result as JSON on stdout")
    f.set_defaults(func=cmd_fit)
    return f


def _dir_ok(path, flag):
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise InputError(f"{flag} {path}: directory {d} does not exist")


def cmd_fit(args):
    """`grainbreak fit` (module docstring): the fit of the curve, written to --out and --figure if given, shown
    as JSON or as text; exit code 0."""
    from ..config.validate import load_config
    from ..model.parameters import resolve_choices
    from ..verify.fit import Problem, fit, read_curve

    for flag, path in (("--out", args.out), ("--figure", args.figure)):
        if path:
            _dir_ok(path, flag)
    cfg = load_config(args.config)
    choices = resolve_choices(cfg, parse_assignments(args.choice, "--choice"))
    D, F = read_curve(args.curve)
    sol = cfg["solver"]
    opts = {"rotations": args.rotations, "broken_tension": choices["broken_contact_tension"],
            "broken_history": args.broken_history, "breakage_release": args.release or sol["breakage_release"],
            "release_substeps": sol["release_substeps"]}
    free = [x.strip() for x in args.free.split(",") if x.strip()]
    prob = Problem(D, F, cfg, args.parameter_set, overrides(args), free, args.derive, opts, where=args.curve)
    out = fit(prob, check=args.check)
    out["curve_file"] = args.curve
    if args.out:
        write_json(args.out, out, default=float)
    if args.figure:
        from ..outputs.fit_plot import plot_fit

        stem = os.path.splitext(args.figure)[0]
        plot_fit(out, stem + ".pdf", stem + ".png")
    if args.json:
        json.dump(out, sys.stdout, indent=1, sort_keys=True, default=float)
        sys.stdout.write("\n")
        return 0
    print(text(out))
    return 0


def text(out):
    """The fit as a table and sentences."""
    L = [f"fit of {out.get('curve_file', 'the curve')}: {out['residual']['n']} points, free {', '.join(out['free'])}"
         f" (parameter set {out['parameter_set']}; {', '.join(f'{k}={v}' for k, v in out['options'].items())})",
         f"{'parameter':<14}{'value':>14}{'95 % interval':>32}"]
    for name, v in out["values"].items():
        lo, hi = v["ci95"]
        ci = "not identifiable" if lo is None else f"[{lo:.6g}, {hi:.6g}]"
        L.append(f"{name:<14}{v['value']:>14.6g}{ci:>32}")
    for name, val in out["derived"].items():
        L.append(f"{name:<14}{val:>14.6g}{'(from the data breakage point)':>32}")
    r = out["residual"]
    L.append(f"residual: rms {r['rms']:.3g} N, max {r['max_abs']:.3g} N, s = {r['s']:.3g} N ({r['dof']} dof)")
    ident = out["identifiability"]
    L.append("scaled Jacobian singular values / largest: " + ", ".join(f"{x:.3g}" for x in ident["relative"]))
    L.append("correlation: " + "; ".join(
        " ".join("  —  " if c is None else f"{c:+.3f}" for c in row) for row in out["correlation"]))
    L += [f"identifiability: {s}" for s in ident["sentences"]] or ["identifiability: every free parameter is determined"]
    if out["profile_check"]:
        L.append("profile check (dRSS / t^2 s^2 at the interval ends; 1 = the Jacobian interval holds): " + "; ".join(
            f"{k} {v['dRSS_over_t2s2'][0]:.3f}, {v['dRSS_over_t2s2'][1]:.3f}{'' if v['confirmed'] else ' NOT confirmed'}"
            for k, v in out["profile_check"].items()))
    b = out["breakage"]
    m = b["model"]
    L.append(f"breakage: data Delta_b {b['data_Delta_b']:.6g} m; model {m['criterion']} at {m['Delta_b']:.6g} m, "
             f"F_b {m['F_b']:.6g} N, F after {m['F_after']:.6g} N")
    L.append(f"least squares: {out['fit']['message']} ({out['fit']['evaluations']} event-path evaluations, "
             f"{out['wall_time_s']:.3f} s)")
    return "\n".join(L)
