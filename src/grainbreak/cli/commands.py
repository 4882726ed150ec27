"""The `grainbreak` command line.

    grainbreak breakage [--config FILE] [--params FILE] [--set NAME=VALUE ...]
                        [--equations derived|printed] [--choice NAME=VALUE ...] [--json]
                        [--solver closed|incremental] [--rotations free|locked] [--steps N]
    grainbreak curve    [--solver closed|incremental] [--rotations free|locked] [--steps N]
                        [--dmax D] [--json|--csv]  (and the parameter options above)
    grainbreak crosscheck [--quick] [--setting NAME=VALUE ...] [--out FILE] [--json]
                        (and --config --parameter-set --params --set): LAMMPS against the solver
    grainbreak audit    [N ...] [--item NAME ...] [--file FILE ...] [--json] [--no-cache]
                        printed equations checked against the derivation (grainbreak.cli.audit)
    grainbreak fit CURVE.csv [--free k2s,alpha,beta] [--out FIT.json] [--figure FIT.png] ...
                        the model fitted to a measured curve (grainbreak.cli.fit)

Defaults: the Fig. 5 parameter set of config/config.yaml.  Bad input: one line on stderr naming
the key and what is allowed, exit code 2, before anything is computed.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys

from ..core.errors import GrainbreakError, InputError, NumericalError, report_line
from ..core.paths import CONFIG_FILE
from ..core.jsonio import dumps, write_json
from ..core.yamlio import read_yaml
from ..model import parameters as P
from .audit import add_parser as add_audit_parser
from .fit import add_fit_parser
from .options import load_params_file, overrides as _overrides, parse_assignments

__all__ = ["main", "build_parser", "QUICK", "EXIT_BAD_INPUT", "parse_assignments", "load_params_file"]

EXIT_BAD_INPUT = 2


def default_config_path():
    env = os.environ.get("GRAINBREAK_CONFIG")
    if env:
        return env
    if os.path.exists(os.path.join("config", "config.yaml")):
        return os.path.join("config", "config.yaml")
    return CONFIG_FILE


def _fmt(x, unit=""):
    if x is None:
        return "—"
    if isinstance(x, float):
        return f"{x:.6g} {unit}".strip()
    return f"{x} {unit}".strip()


def _inputs(args):
    """Configuration, the resolved parameter set and the choices, all validated."""
    from ..config.validate import load_config  # pydantic: only for the commands that read the config

    cfg = load_config(args.config)
    overrides = _overrides(args)
    choices = P.resolve_choices(cfg, parse_assignments(args.choice, "--choice"))
    return cfg, P.resolve(cfg, args.parameter_set, overrides), choices


def _check_solver_args(args):
    if args.steps < 1:
        raise InputError(f"--steps {args.steps}: must be a whole number >= 1")
    if args.dmax is not None and not (math.isfinite(args.dmax) and args.dmax > 0):
        raise InputError(f"--dmax {args.dmax}: must be a finite length > 0 (m)")


def _incremental(p, choices, args, cfg):
    from ..generated.cache import derived_module
    from ..solve.closedform import breakage
    from ..solve.incremental import solve

    _check_solver_args(args)
    dmax = args.dmax
    if dmax is None:  # past the closed-form breakage point, so that the drop is on the curve
        ref = breakage(derived_module(), p, choices)
        dmax = 1.5 * (ref.Delta_b or 1e-5)
    if args.release_substeps is not None and args.release_substeps < 1:
        raise InputError(f"--release-substeps {args.release_substeps}: must be a whole number >= 1")
    sol = cfg["solver"]
    return solve(p, dmax=dmax, steps=args.steps, rotations=args.rotations,
                 broken_tension=choices["broken_contact_tension"],
                 breakage_release=args.release or sol["breakage_release"],
                 release_substeps=args.release_substeps or sol["release_substeps"])


def cmd_breakage(args):
    from ..generated.cache import derived_module, printed_module
    from ..solve.closedform import breakage

    cfg, p, choices = _inputs(args)
    if args.solver == "incremental":
        if args.equations != "derived":
            raise InputError("--equations printed goes with --solver closed (the printed closed forms)")
        return _print_incremental_breakage(_incremental(p, choices, args, cfg), p, choices, args)
    mod = derived_module() if args.equations == "derived" else printed_module()
    res = breakage(mod, p, choices, args.equations)
    out = {
        "equations": res.equations, "parameter_set": args.parameter_set, "parameters": p, "choices": choices,
        "K1e": res.K1e, "K2e": res.K2e, "k_pre": res.k_pre, "criterion": res.criterion,
        "Delta_b": res.Delta_b, "F_b": res.F_b, "F_after": res.F_after, "theta_b": res.theta_b,
        "status": res.status, "theta_status": res.theta_status, "criteria": res.criteria,
        "contacts": res.contacts, "validity": res.validity,
        "units": {"Delta_b": "m", "F_b": "N", "F_after": "N", "theta_b": "rad", "k_pre": "N/m"},
        "sign_convention": "Delta_b, F_b, F_after are magnitudes of the downward push and compressive force",
    }
    for k, v in out.items():
        if isinstance(v, float) and not math.isfinite(v):
            raise NumericalError(f"{k} is not finite")
    if args.json:
        sys.stdout.write(dumps(out))
        return 0
    rows = [("equations", res.equations, ""), ("K1e", res.K1e, "-"), ("K2e", res.K2e, "-"),
            ("F/Delta before breakage", res.k_pre, "N/m"), ("governing criterion", res.criterion, ""),
            ("Delta_b", res.Delta_b, "m"), ("F_b", res.F_b, "N"), ("theta_b", res.theta_b, "rad"),
            ("F_after", res.F_after, "N")]
    width = max(len(r[0]) for r in rows)
    for name, val, unit in rows:
        print(f"{name:<{width}}  {_fmt(val, unit if unit != '-' else '')}")
    print("criteria:")
    for name, c in res.criteria.items():
        state = f"Delta = {c['Delta_b']:.6g} m" if c["reachable"] else "unreachable"
        extra = f" ({c['reason']})" if c["reason"] else ""
        print(f"  {name:<8} {state}{extra}")
    if res.theta_status != "ok":
        print(f"theta_b: {res.theta_status}")
    for note in res.validity:
        print(f"note: {note}")
    return 0


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage error is one line on stderr (and exit code 2)."""

    def error(self, message):
        self.exit(EXIT_BAD_INPUT, f"grainbreak: error: {message} (see grainbreak {self.prog.split()[-1]} --help)\n")


def _print_incremental_breakage(curve, p, choices, args):
    b = curve.breakage
    i1 = 1  # first loaded point: the elastic ratios
    D1 = curve.Delta_push[i1]
    out = {
        "solver": "incremental", "rotations": curve.rotations, "parameter_set": args.parameter_set,
        "parameters": p, "choices": choices,
        "K1e": float(curve.column("ux2")[i1] / -D1), "K2e": float(curve.column("uy2")[i1] / -D1),
        "k_pre": float(curve.F[i1] / D1),
        "criterion": b["criterion"] if b else None, "Delta_b": b["Delta_b"] if b else None,
        "F_b": b["F_b"] if b else None, "F_after": b["F_after"] if b else None,
        "theta_b": None,
        "theta_status": "the mechanical route re-equilibrates the assembly; no energy-balance rotation",
        "status": "ok" if b else "no breakage up to --dmax",
        "after_breakage": {k: b[k] for k in ("sliding_after", "rolling_after", "open_after") if k in b} if b else {},
        "breakage_release": b["release"] if b else None,
        "max_residual": float(curve.residual.max()), "max_energy_imbalance": float(abs(curve.imbalance).max()),
        "units": {"Delta_b": "m", "F_b": "N", "F_after": "N", "k_pre": "N/m"},
        "sign_convention": "Delta_b, F_b, F_after are magnitudes of the downward push and compressive force",
    }
    if args.json:
        sys.stdout.write(dumps(out))
        return 0
    for k in ("solver", "rotations", "breakage_release", "K1e", "K2e", "k_pre", "criterion", "Delta_b", "F_b",
              "F_after", "max_residual"):
        unit = out["units"].get(k, "")
        print(f"{k:<16} {_fmt(out[k], unit)}")
    for k, v in out["after_breakage"].items():
        print(f"{k:<16} {', '.join(v) if v else 'none'}")
    return 0


def cmd_curve(args):
    from ..generated.cache import derived_module
    from ..outputs.figdata import curve_points
    from ..solve.closedform import breakage

    cfg, p, choices = _inputs(args)
    if args.solver == "closed":
        res = breakage(derived_module(), p, choices)
        pts = curve_points(res)
        rows = [{"Delta": d, "F": f} for d, f in pts]
        meta = {"solver": "closed", "note": "piecewise linear: event points (origin, breakage, drop)"}
    else:
        curve = _incremental(p, choices, args, cfg)
        rows = []
        for i in range(len(curve.F)):
            row = {"Delta": float(curve.Delta_push[i]) + 0.0, "F": float(curve.F[i]) + 0.0}
            row.update({n: float(curve.q[i, j]) for j, n in enumerate(curve.q_names)})
            for flag in ("broken", "sliding", "rolling", "open"):
                row[flag] = " ".join(curve.state_names(i, flag))
            rows.append(row)
        meta = {"solver": "incremental", "rotations": curve.rotations, "breakage": curve.breakage}
    if args.csv:
        import csv

        w = csv.DictWriter(sys.stdout, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.17g}" if isinstance(v, float) else v) for k, v in r.items()})
        return 0
    if args.json:
        sys.stdout.write(dumps({**meta, "parameters": p, "choices": choices, "points": rows}, default=float))
        return 0
    print(f"{'Delta (m)':>14} {'F (N)':>12}")
    for r in rows:
        print(f"{r['Delta']:14.6e} {r['F']:12.6g}" + (f"  {r['broken']}" if r.get("broken") else ""))
    return 0


QUICK = {"loading_steps": 40000, "checks": 100, "relax_steps": 5000, "rate_check": False,
         "scaling_factor": 0.0, "solver_steps": 100}


def _setting_value(text):
    low = text.lower()
    if low in ("true", "yes", "on"):
        return True
    if low in ("false", "no", "off"):
        return False
    for conv in (int, float):
        try:
            return conv(text)
        except ValueError:
            pass
    return text


def cmd_crosscheck(args):
    from ..verify.lammps import runs as X

    from ..config.validate import load_config, validate_config

    raw = read_yaml(args.config, P.ConfigError)
    cfg = load_config(args.config)
    sec = dict(raw.get("crosscheck") or {}) if isinstance(raw, dict) else {}
    if args.quick:
        sec.update(QUICK)
    sec.update({k: _setting_value(v) for k, v in parse_assignments(args.setting, "--setting").items()})
    if args.parameter_set is not None:
        sec["parameter_set"] = args.parameter_set
    settings = validate_config(dict(raw, crosscheck=sec), f"{args.config} with the command line")["crosscheck"]
    p = P.resolve(cfg, settings["parameter_set"], _overrides(args))
    if args.out:
        d = os.path.dirname(os.path.abspath(args.out))
        if not os.path.isdir(d):
            raise InputError(f"--out {args.out}: directory {d} does not exist")
    rec = X.crosscheck(p, settings, cfg["sec3"])
    if args.out:
        write_json(args.out, rec)
    if args.json:
        print(json.dumps({k: rec[k] for k in ("comparison", "lammps", "solver", "wall_time_s", "speed_ratio",
                                              "rate_sensitivity", "scaling", "lammps_version")},
                         sort_keys=True, default=str))
        return 0
    c, lb, sb = rec["comparison"], rec["lammps"]["breakage"], rec["solver"]["breakage"]
    print(f"LAMMPS {rec['lammps_version']} against grainbreak.solver ({', '.join(f'{k}={v}' for k, v in rec['solver_options'].items())})")
    print(f"{'':26}{'LAMMPS':>14}{'solver':>14}{'rel. diff':>12}")
    print(f"{'K as Delta -> 0 (N/m)':26}{c['K_lammps_small_delta']:14.6g}{c['K_solver']:14.6g}{c['K_rel']:12.2e}")
    if lb and sb:
        for k, unit, f in (("Delta_b", "um", 1e6), ("F_b", "N", 1), ("F_after", "N", 1)):
            print(f"{k + ' (' + unit + ')':26}{lb[k] * f:14.6g}{sb[k] * f:14.6g}{c[k + '_rel']:12.2e}")
        print(f"{'criterion':26}{lb['criterion'] + ' ' + lb['contact']:>14}{sb['criterion'] + ' ' + sb['contact']:>14}")
        if "post_rel_rms" in c:
            print(f"{'after breakage, rms':26}{'':28}{c['post_rel_rms']:12.2e}")
        for name, q in rec["cell_stress"]["points"].items():
            print(f"{'cell sigma_d, ' + name.replace('_breakage', '') + ' (N/m)':26}{q['dem']:14.6g}"
                  f"{q['average']:14.6g}{q['dem_vs_average']:12.2e}   (56): {q['eq56']:.6g} ({q['dem_vs_eq56']:+.2e})")
    else:
        print(f"breakage: LAMMPS {'yes' if lb else 'no'}, solver {'yes' if sb else 'no'}")
    print(f"geometric estimate 0.1 Delta_b/R = {c['geometric_estimate_at_breakage']:.2e}")
    w = rec["wall_time_s"]
    print(f"wall time: LAMMPS {w['lammps']:.3f} s, solver {w['solver_fixed_step']:.4f} s "
          f"({rec['speed_ratio']['lammps_over_solver']:.1f} x), event path {w['solver_event_path'] * 1e3:.2f} ms "
          f"({rec['speed_ratio']['lammps_over_event_path']:.0f} x)")
    return 0


def _params_options(sp):
    sp.add_argument("--config", default=None, help="configuration file (default: config/config.yaml)")
    sp.add_argument("--params", metavar="FILE", help="YAML mapping NAME: VALUE applied over the set")
    sp.add_argument("--set", action="append", metavar="NAME=VALUE",
                    help="a model symbol or alpha, beta, kL_over_k2s; repeatable")


def _common(sp):
    sp.add_argument("--config", default=None, help="configuration file (default: config/config.yaml)")
    sp.add_argument("--parameter-set", default="fig5", help="parameter set of the config (default: fig5)")
    sp.add_argument("--params", metavar="FILE", help="YAML mapping NAME: VALUE applied over the set")
    sp.add_argument("--set", action="append", metavar="NAME=VALUE",
                    help="a model symbol (k1n k1s k1m k2n k2s k2m kL mu_s mu_m muL_sigmaL C_N C_S M_C R) "
                         "or alpha, beta, kL_over_k2s; repeatable")
    sp.add_argument("--choice", action="append", metavar="NAME=VALUE",
                    help="theta_b_energy=paper_38|all_contacts, broken_contact_tension=spring|none")
    sp.add_argument("--solver", choices=("closed", "incremental"), default="closed",
                    help="closed form (default) or the incremental solver")
    sp.add_argument("--rotations", choices=("free", "locked"), default="free",
                    help="incremental solver: discs free to rotate (Sec. 2.1) or locked (the paper's kinematics)")
    sp.add_argument("--steps", type=int, default=200, help="incremental solver: load steps")
    sp.add_argument("--dmax", type=float, default=None, help="incremental solver: final push (m)")
    sp.add_argument("--release", choices=("instantaneous", "gradual"), default=None,
                    help="incremental solver: how the bonds' force is released at breakage (default: config solver)")
    sp.add_argument("--release-substeps", type=int, default=None, help="incremental solver: steps of --release gradual")
    sp.add_argument("--json", action="store_true", help="machine-readable output (SI units)")


def build_parser():
    """The parser of every subcommand (module docstring), a usage error in one line."""
    ap = OneLineParser(prog="grainbreak", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    b = sub.add_parser("breakage", help="breakage point (closed form or incremental solver)")
    _common(b)
    b.add_argument("--equations", choices=("derived", "printed"), default="derived",
                   help="derived (our derivation) or printed (the paper's closed forms)")
    b.set_defaults(func=cmd_breakage)
    c = sub.add_parser("curve", help="force-displacement curve")
    _common(c)
    c.add_argument("--csv", action="store_true", help="CSV on stdout")
    c.set_defaults(func=cmd_curve)
    x = sub.add_parser("crosscheck", help="the assembly in LAMMPS against the solver (needs the lammps wheel)")
    _params_options(x)
    x.add_argument("--parameter-set", default=None, help="parameter set (default: crosscheck.parameter_set)")
    x.add_argument("--setting", action="append", metavar="NAME=VALUE",
                   help="a key of the config's crosscheck section, e.g. loading_steps=100000; repeatable")
    x.add_argument("--quick", action="store_true",
                   help="few increments, no rate and scaling repeats (" + ", ".join(f"{k}={v}" for k, v in QUICK.items()) + ")")
    x.add_argument("--out", metavar="FILE", help="write the full record (as results/crosscheck/lammps.json)")
    x.add_argument("--json", action="store_true", help="machine-readable summary on stdout")
    x.set_defaults(func=cmd_crosscheck)
    add_audit_parser(sub)
    add_fit_parser(sub, _params_options)
    return ap


def main(argv=None):
    """The command line: parse argv (None: sys.argv) and run the subcommand; returns its exit code (a
    GrainbreakError: one line on stderr and its exit code)."""
    ap = build_parser()
    args = ap.parse_args(argv)
    if getattr(args, "config", "x") is None:
        args.config = default_config_path()
    try:
        return args.func(args)
    except BrokenPipeError:  # output piped into head & co.: stop quietly
        sys.stderr = open(os.devnull, "w")
        return 0
    except GrainbreakError as exc:
        print(report_line(exc), file=sys.stderr)
        return exc.exit_code


if __name__ == "__main__":
    sys.exit(main())
