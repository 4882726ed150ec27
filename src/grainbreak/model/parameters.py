"""Model parameters: the one table of their names, units, allowed ranges and meanings; the rules of
Sec. 4 that set the stiffnesses from alpha, beta and k2s; resolution of a parameter set.

Every bad value raises ConfigError with a one-line message naming the key and what is allowed,
before anything is computed.  The configuration schema (grainbreak.config.schema) is built from
these tables; nothing here knows the paper's numbers (they live in config/config.yaml).
"""

from __future__ import annotations

import math
import sys

from ..core.errors import ConfigError
from .choices import CHOICES

__all__ = ["MODEL_PARAMETERS", "STIFFNESSES", "SPEC", "SHORTCUTS", "CONSTANTS", "NUMERIC_CHOICES", "allowed",
           "check_value", "number", "sec4_rules", "resolve", "resolve_choices", "figure_sets", "ratios"]

#: name -> (unit, lower bound, bound kind, meaning); 'gt' = strictly greater, 'ge' = at least.
#: The order is the paper's list of the 14 parameters in Sec. 4.
SPEC = {
    "R": ("m", 0.0, "gt", "disc radius"),
    "k1s": ("N/m", 0.0, "gt", "shear stiffness before breakage"),
    "k1n": ("N/m", 0.0, "gt", "normal stiffness before breakage"),
    "k1m": ("N/m", 0.0, "gt", "rotational coefficient before breakage"),
    "k2s": ("N/m", 0.0, "gt", "shear stiffness after breakage"),
    "k2n": ("N/m", 0.0, "gt", "normal stiffness after breakage"),
    "k2m": ("N/m", 0.0, "gt", "rotational coefficient after breakage"),
    "kL": ("N/m", 0.0, "ge", "lateral spring coefficient (0: no lateral support)"),
    "mu_s": ("1", 0.0, "ge", "sliding friction coefficient"),
    "muL_sigmaL": ("N/m", 0.0, "ge", "lateral cap per unit radius"),
    "mu_m": ("1", 0.0, "ge", "moment friction coefficient"),
    "C_N": ("N", 0.0, "gt", "tensile strength"),
    "C_S": ("N", 0.0, "gt", "brittle shear strength"),
    "M_C": ("N*m", 0.0, "gt", "moment strength"),
}
SHORTCUTS = {
    "alpha": ("1", 0.0, "gt", "k1/k2 ratio of Sec. 4"),
    "beta": ("1", 0.0, "gt", "k2n/k2s ratio of Sec. 4"),
    "kL_over_k2s": ("1", 0.0, "ge", "kL / k2s (our choice; the paper gives no kL)"),
}
#: The 14 model parameters of Sec. 4, in the order the paper lists them.
MODEL_PARAMETERS = tuple(SPEC)
STIFFNESSES = ("k1n", "k1s", "k1m", "k2n", "k2s", "k2m", "kL")
#: the values printed in Sec. 4 that are taken as printed (config `paper_constants`)
CONSTANTS = ("R", "C_N", "C_S", "mu_s", "M_C")
#: the numeric values the paper leaves open or gives twice (config `choices`, beside CHOICES)
NUMERIC_CHOICES = ("mu_m", "kL_over_k2s", "muL_sigmaL")
_ALL = {**SPEC, **SHORTCUTS}
TINY = sys.float_info.min  # smallest normal float: a subnormal input is a typo, not a value


def allowed(name: str) -> str:
    """What a value of the parameter or shortcut `name` must be, in words (for the error messages)."""
    unit, lo, kind, meaning = _ALL[name]
    rel = ">" if kind == "gt" else ">="
    return f"a finite number {rel} {lo:g} ({unit}; {meaning})"


def number(value, what: str, allowed_text: str, text_ok: bool = False) -> float:
    """A real number (int or float; not a bool; text only if text_ok, for the command line) that is
    finite and not subnormal."""
    shown = repr(value)
    if text_ok and isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            raise ConfigError(f"{what} = {shown} is not a number: must be {allowed_text}") from None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        hint = ""
        if isinstance(value, str):
            try:
                float(value)
                hint = " (YAML reads it as text: write it as a number, e.g. 1.5e+5, not 1.5e5 or \"...\")"
            except ValueError:
                pass
            raise ConfigError(f"{what} = {shown} is not a number{hint}: must be {allowed_text}")
        raise ConfigError(f"{what} = {shown}: must be {allowed_text}")
    x = float(value)
    if not math.isfinite(x):
        raise ConfigError(f"{what} = {shown}: must be {allowed_text}")
    if x != 0 and abs(x) < TINY:
        raise ConfigError(f"{what} = {shown} is subnormal (below {TINY:.3g}): must be {allowed_text}")
    return x


def check_value(name: str, value, where: str = "", text_ok: bool = False) -> float:
    """A model parameter or shortcut, checked against its row of SPEC / SHORTCUTS (ConfigError naming
    `where`, the name and what is allowed).  text_ok: the value may be text (the command line)."""
    prefix = f"{where}: " if where else ""
    if name not in _ALL:
        raise ConfigError(f"{prefix}unknown parameter {name!r}; known: {' '.join(_ALL)}")
    x = number(value, f"{prefix}{name}", allowed(name), text_ok)
    _, lo, kind, _ = _ALL[name]
    if (kind == "gt" and not x > lo) or (kind == "ge" and not x >= lo):
        raise ConfigError(f"{prefix}{name} = {value!r}: must be {allowed(name)}")
    return x


def sec4_rules(k2s, alpha=None, beta=None, kL_over_k2s=None, given=None) -> dict:
    """The stiffnesses Sec. 4 sets from the final k2s: k2n = beta k2s, k2m = k2s, k1s = alpha k2s,
    k1m = alpha k2s, k1n = alpha k2n, and our kL = kL_over_k2s k2s.  A symbol in `given` wins over
    its rule (and enters the rules after it: k1n = alpha k2n with the given k2n).  Works on numbers
    and on numpy arrays alike."""
    given = given or {}
    rules = {"k2s": k2s}
    if kL_over_k2s is not None:
        rules["kL"] = kL_over_k2s * k2s
    if beta is not None:
        rules["k2n"] = beta * k2s
    rules["k2m"] = k2s
    if alpha is not None:
        rules["k1s"] = alpha * k2s
        rules["k1m"] = alpha * k2s
    out = {k: given.get(k, v) for k, v in rules.items()}
    if alpha is not None:
        out["k1n"] = given.get("k1n", alpha * out.get("k2n", given.get("k2n", float("nan"))))
    return out


def resolve(config: dict, set_name: str | None = None, overrides: dict | None = None,
            where: str = "config") -> dict:
    """The 14 model parameters of a parameter set, in SI units.

    Order of precedence, independent of the order in which values were given: explicit symbols
    (overrides, then the set) > the Sec. 4 rules from alpha, beta and the final k2s > choices.
    """
    sets = config.get("parameter_sets") or {}
    if set_name and set_name not in sets:
        raise ConfigError(f"{where}: unknown parameter set {set_name!r}; known: {', '.join(sets)}")
    base = dict(sets[set_name]) if set_name else {}
    given = {}
    for source, values in ((f"{where}: parameter_sets.{set_name}", base), ("--set", overrides or {})):
        for k, val in values.items():
            given[k] = check_value(k, val, source)
    choices = config.get("choices", {})
    consts = config.get("paper_constants", {})
    p = {k: check_value(k, consts[k], f"{where}: paper_constants") for k in CONSTANTS}
    for k in ("mu_m", "muL_sigmaL"):
        p[k] = check_value(k, choices[k], f"{where}: choices")
    kL_ratio = given.get("kL_over_k2s", check_value("kL_over_k2s", choices["kL_over_k2s"], f"{where}: choices"))
    if "k2s" not in given:
        raise ConfigError(f"{where}: parameter set {set_name!r} needs k2s ({allowed('k2s')})")
    p.update(sec4_rules(given["k2s"], given.get("alpha"), given.get("beta"), kL_ratio, given))
    p.update({k: given[k] for k in MODEL_PARAMETERS if k in given})  # an explicit symbol wins
    over = [k for k in MODEL_PARAMETERS if k in p and math.isinf(p[k])]
    if over:
        raise ConfigError(f"{where}: parameter set {set_name!r}: {', '.join(over)} overflow(s) to inf by the rules of "
                          "Sec. 4 (alpha, beta, k2s too large together)")
    missing = [k for k in MODEL_PARAMETERS if k not in p or not math.isfinite(p[k])]
    if missing:
        raise ConfigError(f"{where}: parameter set {set_name!r} does not determine {', '.join(missing)} "
                          "(give them, or alpha and beta)")
    for k in MODEL_PARAMETERS:
        check_value(k, p[k], f"{where}: resolved {set_name}")
    return {k: p[k] for k in MODEL_PARAMETERS}


def resolve_choices(config: dict, overrides: dict | None = None, where: str = "config") -> dict:
    """The named choices {name: value}: config `choices`, each replaced by its --choice override if given;
    ConfigError for an unknown choice or a value not allowed."""
    for k in overrides or {}:
        if k not in CHOICES:
            raise ConfigError(f"--choice: unknown choice {k!r}; known: {', '.join(CHOICES)}")
    out = {}
    for k, allowed_values in CHOICES.items():
        source, value = ("--choice", overrides[k]) if overrides and k in overrides else \
            (f"{where}: choices", config.get("choices", {}).get(k))
        if value not in allowed_values:
            raise ConfigError(f"{source}: {k} = {value!r}: must be one of {', '.join(allowed_values)}")
        out[k] = value
    return out


def figure_sets(config: dict) -> list:
    """The parameter sets the paper's figures use (config `figures`), in figure order, each once: the
    "paper's sets" at which the audit reports."""
    figs = config["figures"]
    names = [figs["fig5"]["parameter_set"], *figs["fig6"]["parameter_sets"], *figs["fig7"]["parameter_sets"]]
    return list(dict.fromkeys(names))


def ratios(p: dict) -> dict:
    """alpha = k1s/k2s, beta = k2n/k2s, kL/k2s of a resolved set (for labels and captions)."""
    return {"alpha": p["k1s"] / p["k2s"], "beta": p["k2n"] / p["k2s"], "kL_over_k2s": p["kL"] / p["k2s"]}
