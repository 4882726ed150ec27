"""The `grainbreak` command line.

    grainbreak breakage [--config FILE] [--params FILE] [--set NAME=VALUE ...]
                        [--equations derived|printed] [--choice NAME=VALUE ...] [--json]

Defaults: the Fig. 5 parameter set of config/config.yaml.  Bad input: one line on stderr naming
the key and what is allowed, exit code 2, before anything is computed.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys

from . import params as P

EXIT_BAD_INPUT = 2


class InputError(ValueError):
    pass


def default_config_path():
    env = os.environ.get("GRAINBREAK_CONFIG")
    if env:
        return env
    if os.path.exists(os.path.join("config", "config.yaml")):
        return os.path.join("config", "config.yaml")
    from .artefacts import REPO

    return os.path.join(REPO, "config", "config.yaml")


def parse_assignments(items, flag):
    out = {}
    for item in items or []:
        if "=" not in item:
            raise InputError(f"{flag} {item!r}: expected NAME=VALUE")
        name, value = item.split("=", 1)
        out[name.strip()] = value.strip()
    return out


def load_params_file(path):
    from .yamlio import read_yaml

    data = read_yaml(path, InputError, f"--params {path}")
    if not isinstance(data, dict):
        raise InputError(f"--params {path}: must be a mapping of parameter names to numbers")
    return data


def _fmt(x, unit=""):
    if x is None:
        return "—"
    if isinstance(x, float):
        return f"{x:.6g} {unit}".strip()
    return f"{x} {unit}".strip()


def cmd_breakage(args):
    from .artefacts import derived_module, printed_module
    from .closedform import breakage

    cfg = P.load_config(args.config)
    overrides = {}
    if args.params:
        overrides.update(load_params_file(args.params))
    overrides.update(parse_assignments(args.set, "--set"))
    for k, v in list(overrides.items()):
        overrides[k] = P.check_value(k, v, "--params" if k not in parse_assignments(args.set, "--set") else "--set")
    choices = P.resolve_choices(cfg, parse_assignments(args.choice, "--choice"))
    p = P.resolve(cfg, args.parameter_set, overrides)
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
            raise FloatingPointError(f"{k} is not finite")
    if args.json:
        json.dump(out, sys.stdout, indent=1, sort_keys=True)
        sys.stdout.write("\n")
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


def build_parser():
    ap = OneLineParser(prog="grainbreak", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    b = sub.add_parser("breakage", help="breakage point of the closed form (elastic stage + energy balance)")
    b.add_argument("--config", default=None, help="configuration file (default: config/config.yaml)")
    b.add_argument("--parameter-set", default="fig5", help="parameter set of the config (default: fig5)")
    b.add_argument("--params", metavar="FILE", help="YAML mapping NAME: VALUE applied over the set")
    b.add_argument("--set", action="append", metavar="NAME=VALUE",
                   help="a model symbol (k1n k1s k1m k2n k2s k2m kL mu_s mu_m muL_sigmaL C_N C_S M_C R) "
                        "or alpha, beta, kL_over_k2s; repeatable")
    b.add_argument("--choice", action="append", metavar="NAME=VALUE",
                   help="theta_b_energy=paper_38|all_contacts, broken_contact_tension=spring|none")
    b.add_argument("--equations", choices=("derived", "printed"), default="derived",
                   help="derived (our derivation) or printed (the paper's closed forms)")
    b.add_argument("--json", action="store_true", help="machine-readable output (SI units)")
    b.set_defaults(func=cmd_breakage)
    return ap


def main(argv=None):
    ap = build_parser()
    args = ap.parse_args(argv)
    if getattr(args, "config", "x") is None:
        args.config = default_config_path()
    try:
        return args.func(args)
    except (InputError, P.ParamError) as exc:
        print(f"grainbreak: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except FloatingPointError as exc:
        print(f"grainbreak: numerical trouble: {exc}", file=sys.stderr)
        return 3


if __name__ == "__main__":
    sys.exit(main())
