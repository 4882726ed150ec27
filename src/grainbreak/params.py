"""Model parameters: names, units, allowed ranges, the alpha/beta rules of Sec. 4, validation.

Every bad value raises ParamError with a one-line message naming the key and what is allowed,
before anything is computed.
"""

from __future__ import annotations

import math

from .symbols import MODEL_PARAMETERS

#: name -> (unit, lower bound, bound kind, meaning); 'gt' = strictly greater, 'ge' = at least.
SPEC = {
    "R": ("m", 0.0, "gt", "disc radius"),
    "k1n": ("N/m", 0.0, "gt", "normal stiffness before breakage"),
    "k1s": ("N/m", 0.0, "gt", "shear stiffness before breakage"),
    "k1m": ("N/m", 0.0, "gt", "rotational coefficient before breakage"),
    "k2n": ("N/m", 0.0, "gt", "normal stiffness after breakage"),
    "k2s": ("N/m", 0.0, "gt", "shear stiffness after breakage"),
    "k2m": ("N/m", 0.0, "gt", "rotational coefficient after breakage"),
    "kL": ("N/m", 0.0, "gt", "lateral spring coefficient"),
    "mu_s": ("1", 0.0, "ge", "sliding friction coefficient"),
    "mu_m": ("1", 0.0, "ge", "moment friction coefficient"),
    "muL_sigmaL": ("N/m", 0.0, "ge", "lateral cap per unit radius"),
    "C_N": ("N", 0.0, "gt", "tensile strength"),
    "C_S": ("N", 0.0, "gt", "brittle shear strength"),
    "M_C": ("N*m", 0.0, "gt", "moment strength"),
}
SHORTCUTS = {
    "alpha": ("1", 0.0, "gt", "k1/k2 ratio of Sec. 4"),
    "beta": ("1", 0.0, "gt", "k2n/k2s ratio of Sec. 4"),
    "kL_over_k2s": ("1", 0.0, "gt", "kL / k2s (our choice; the paper gives no kL)"),
}
CHOICES = {
    "theta_b_energy": ("paper_38", "all_contacts"),
    "broken_contact_tension": ("spring", "none"),
}
assert set(SPEC) == set(MODEL_PARAMETERS)


class ParamError(ValueError):
    """A parameter value outside what the model allows."""


def allowed(name: str) -> str:
    unit, lo, kind, meaning = {**SPEC, **SHORTCUTS}[name]
    rel = ">" if kind == "gt" else ">="
    return f"a finite number {rel} {lo:g} ({unit}; {meaning})"


def check_value(name: str, value, where: str = "") -> float:
    spec = {**SPEC, **SHORTCUTS}
    prefix = f"{where}: " if where else ""
    if name not in spec:
        names = " ".join(list(SPEC) + list(SHORTCUTS))
        raise ParamError(f"{prefix}unknown parameter {name!r}; known: {names}")
    if isinstance(value, bool):
        raise ParamError(f"{prefix}{name} = {value!r}: must be {allowed(name)}")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ParamError(f"{prefix}{name} = {value!r} is not a number: must be {allowed(name)}") from None
    _, lo, kind, _ = spec[name]
    if not math.isfinite(x) or (kind == "gt" and not x > lo) or (kind == "ge" and not x >= lo):
        raise ParamError(f"{prefix}{name} = {value!r}: must be {allowed(name)}")
    return x


def check_choice(name: str, value, where: str = "") -> str:
    prefix = f"{where}: " if where else ""
    if value not in CHOICES[name]:
        raise ParamError(f"{prefix}{name} = {value!r}: must be one of {', '.join(CHOICES[name])}")
    return value


def resolve(config: dict, set_name: str | None = None, overrides: dict | None = None,
            where: str = "config") -> dict:
    """The 14 model parameters of a parameter set, in SI units.

    Order of precedence, independent of the order in which values were given: explicit symbols
    (overrides, then the set) > the Sec. 4 rules from alpha, beta and the final k2s > choices.
    """
    base = dict(config.get("parameter_sets", {}).get(set_name, {})) if set_name else {}
    if set_name and set_name not in config.get("parameter_sets", {}):
        raise ParamError(f"{where}: unknown parameter set {set_name!r}; "
                         f"known: {', '.join(config.get('parameter_sets', {}))}")
    given = {}
    for source, values in ((f"{where}: parameter_sets.{set_name}", base), ("--set", overrides or {})):
        for k, val in values.items():
            given[k] = check_value(k, val, source)
    choices = config.get("choices", {})
    consts = config.get("paper_constants", {})
    p = {}
    for k in ("R", "C_N", "C_S", "M_C", "mu_s"):
        p[k] = check_value(k, consts[k], f"{where}: paper_constants")
    p["mu_m"] = check_value("mu_m", choices["mu_m"], f"{where}: choices")
    p["muL_sigmaL"] = check_value("muL_sigmaL", choices["muL_sigmaL"], f"{where}: choices")
    kL_ratio = given.get("kL_over_k2s", check_value("kL_over_k2s", choices["kL_over_k2s"], f"{where}: choices"))
    if "k2s" not in given:
        raise ParamError(f"{where}: parameter set {set_name!r} needs k2s ({allowed('k2s')})")
    k2s = given["k2s"]
    alpha, beta = given.get("alpha"), given.get("beta")
    derived = {"k2s": k2s, "kL": kL_ratio * k2s}
    if beta is not None:
        derived["k2n"] = beta * k2s
    derived["k2m"] = k2s
    if alpha is not None:
        derived["k1s"] = alpha * k2s
        derived["k1m"] = alpha * k2s
    for k, val in derived.items():
        p[k] = given.get(k, val)
    if alpha is not None:
        p["k1n"] = given.get("k1n", alpha * p.get("k2n", given.get("k2n", float("nan"))))
    for k in ("R", "C_N", "C_S", "M_C", "mu_s", "mu_m", "muL_sigmaL"):
        p[k] = given.get(k, p[k])
    missing = [k for k in MODEL_PARAMETERS if k not in p or not math.isfinite(p[k])]
    if missing:
        raise ParamError(f"{where}: parameter set {set_name!r} does not determine {', '.join(missing)} "
                         "(give them, or alpha and beta)")
    for k in MODEL_PARAMETERS:
        check_value(k, p[k], f"{where}: resolved {set_name}")
    return {k: p[k] for k in MODEL_PARAMETERS}


def resolve_choices(config: dict, overrides: dict | None = None, where: str = "config") -> dict:
    for k in overrides or {}:
        if k not in CHOICES:
            raise ParamError(f"--choice: unknown choice {k!r}; known: {', '.join(CHOICES)}")
    out = {}
    for k in CHOICES:
        if overrides and k in overrides:
            out[k] = check_choice(k, overrides[k], "--choice")
        else:
            out[k] = check_choice(k, config.get("choices", {}).get(k), f"{where}: choices")
    return out


def load_config(path) -> dict:
    from .yamlio import read_yaml

    cfg = read_yaml(path, ParamError)
    validate_config(cfg, str(path))
    return cfg


def validate_config(cfg, where="config"):
    """Everything the pipeline needs, checked with one-line messages (the JSON schema runs too)."""
    if not isinstance(cfg, dict):
        raise ParamError(f"{where}: top level must be a mapping")
    known = {"paper_constants", "choices", "parameter_sets", "figures", "solver", "sec3", "benchmarks", "studies",
             "crosscheck"}
    for k in cfg:
        if k not in known:
            raise ParamError(f"{where}: unknown key {k!r}; allowed: {', '.join(sorted(known))}")
    for k in ("paper_constants", "choices", "parameter_sets"):
        if not isinstance(cfg.get(k), dict):
            raise ParamError(f"{where}: {k} must be a mapping")
    consts = cfg["paper_constants"]
    for k in consts:
        if k not in ("R", "C_N", "C_S", "M_C", "mu_s"):
            raise ParamError(f"{where}: paper_constants.{k}: unknown key; allowed: R C_N C_S M_C mu_s")
    for k in ("R", "C_N", "C_S", "M_C", "mu_s"):
        if k not in consts:
            raise ParamError(f"{where}: paper_constants.{k} missing ({allowed(k)})")
        check_value(k, consts[k], f"{where}: paper_constants")
    ch = cfg["choices"]
    numeric = ("mu_m", "kL_over_k2s", "muL_sigmaL")
    for k in ch:
        if k not in numeric and k not in CHOICES:
            raise ParamError(f"{where}: choices.{k}: unknown key; allowed: {' '.join(numeric + tuple(CHOICES))}")
    for k in numeric:
        if k not in ch:
            raise ParamError(f"{where}: choices.{k} missing ({allowed(k)})")
        check_value(k, ch[k], f"{where}: choices")
    for k in CHOICES:
        if k not in ch:
            raise ParamError(f"{where}: choices.{k} missing (one of {', '.join(CHOICES[k])})")
        check_choice(k, ch[k], f"{where}: choices")
    for name, pset in cfg["parameter_sets"].items():
        if not isinstance(pset, dict):
            raise ParamError(f"{where}: parameter_sets.{name} must be a mapping")
        resolve(cfg, name, where=where)
    sets = ", ".join(cfg["parameter_sets"])
    for fig, spec in (cfg.get("figures") or {}).items():
        if not isinstance(spec, dict):
            raise ParamError(f"{where}: figures.{fig} must be a mapping")
        names = spec.get("parameter_sets", [spec.get("parameter_set")])
        if not isinstance(names, list) or not names or any(n not in cfg["parameter_sets"] for n in names):
            raise ParamError(f"{where}: figures.{fig}: parameter_set(s) must name parameter_sets ({sets})")
        x = spec.get("delta_max_over_delta_b", 1.25)
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not (1.0 < x <= 10.0):
            raise ParamError(f"{where}: figures.{fig}.delta_max_over_delta_b = {x!r}: must be a number in (1, 10]")
    sol = cfg.get("solver") or {}
    for k in sol:
        if k not in ("rotations", "steps", "dmax_over_delta_b"):
            raise ParamError(f"{where}: solver.{k}: unknown key; allowed: rotations steps dmax_over_delta_b")
    if sol.get("rotations", "free") not in ("free", "locked"):
        raise ParamError(f"{where}: solver.rotations = {sol['rotations']!r}: must be one of free, locked")
    st = sol.get("steps", 200)
    if isinstance(st, bool) or not isinstance(st, int) or not 1 <= st <= 100000:
        raise ParamError(f"{where}: solver.steps = {st!r}: must be a whole number in [1, 100000]")
    x = sol.get("dmax_over_delta_b", 1.6)
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not (1.0 < x <= 10.0):
        raise ParamError(f"{where}: solver.dmax_over_delta_b = {x!r}: must be a number in (1, 10]")
    bench = cfg.get("benchmarks") or {}
    for k, v in bench.items():
        lo = {"stress_test_n": 1, "seed": 0, "throughput_n": 1}.get(k)
        if lo is None:
            raise ParamError(f"{where}: benchmarks.{k}: unknown key; allowed: stress_test_n seed throughput_n")
        if isinstance(v, bool) or not isinstance(v, int) or v < lo:
            raise ParamError(f"{where}: benchmarks.{k} = {v!r}: must be a whole number >= {lo}")
    from .crosscheck import check_settings
    from .homogenization import check_sec3
    from .studies import check_studies

    try:
        check_sec3(cfg.get("sec3") or {}, f"{where}: sec3")
        check_studies(cfg, where)
        check_settings(cfg, where)
    except ValueError as exc:
        raise ParamError(str(exc)) from None
    return cfg
