"""Command-line options shared by the subcommands: NAME=VALUE assignments, the --params file, the
parameter overrides of --params and --set (each value validated, named by its flag)."""

from __future__ import annotations

from ..core.errors import InputError
from ..core.yamlio import read_yaml
from ..model import parameters as P

__all__ = ["parse_assignments", "load_params_file", "overrides"]


def parse_assignments(items, flag):
    """{name: value} (strings, stripped) of NAME=VALUE items; InputError naming `flag` for an item without '='."""
    out = {}
    for item in items or []:
        if "=" not in item:
            raise InputError(f"{flag} {item!r}: expected NAME=VALUE")
        name, value = item.split("=", 1)
        out[name.strip()] = value.strip()
    return out


def load_params_file(path):
    """The mapping of a --params YAML file (values checked by overrides); InputError if it is not a mapping."""
    data = read_yaml(path, InputError, f"--params {path}")
    if not isinstance(data, dict):
        raise InputError(f"--params {path}: must be a mapping of parameter names to numbers")
    return data


def overrides(args):
    """--params FILE, then --set NAME=VALUE (which wins), each value validated and named by its flag."""
    overrides = {}
    if args.params:
        overrides.update(load_params_file(args.params))
    from_set = parse_assignments(args.set, "--set")
    overrides.update(from_set)
    for k, v in list(overrides.items()):
        overrides[k] = P.check_value(k, v, "--set" if k in from_set else "--params", text_ok=k in from_set)
    return overrides
