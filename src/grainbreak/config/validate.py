"""Reading and validating the configuration: one line naming the file, the key and what is allowed
(ConfigError), before anything runs; the validated configuration with every default filled in.

Types, ranges and defaults are declared once, in grainbreak.config.schema; here are the checks that
relate keys to each other (a figure or a study names an existing parameter set, every parameter set
determines the 14 parameters, a study's varied values are allowed, ...) and the one formatter that
turns a validation error into the one-line message.
"""

from __future__ import annotations

import itertools
import re

from pydantic import BaseModel, ValidationError

from ..core.errors import ConfigError
from ..core.yamlio import read_yaml
from ..model.choices import CHOICES
from ..model.parameters import SHORTCUTS, SPEC, allowed, check_value, resolve
from ..model.sweeps import MAX_POINTS, extent
from .schema import Config

__all__ = ["load_config", "validate_config", "STUDY_NAME"]

STUDY_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


def _dotted(loc) -> str:
    return ".".join(str(x) for x in loc)


def _model_at(loc):
    """The pydantic model class that owns the key at loc (None for a free mapping)."""
    model = Config
    for key in loc:
        if model is None:
            return None
        field = model.model_fields.get(key) if isinstance(key, str) else None
        if field is None:
            # a key of a dict[str, Model] field: the model stays the value type
            continue
        ann = field.annotation
        args = getattr(ann, "__args__", ())
        nxt = next((a for a in (ann, *args) if isinstance(a, type) and issubclass(a, BaseModel)), None)
        if nxt is None and args:
            nxt = next((a for a in getattr(args[-1], "__args__", (args[-1],))
                        if isinstance(a, type) and issubclass(a, BaseModel)), None)
        model = nxt
    return model


def _message(err: dict, where: str) -> str:
    loc, typ = err["loc"], err["type"]
    dotted = _dotted(loc)
    if typ == "grainbreak":
        return f"{where}: {dotted}{err['ctx']['tail']}"
    if typ == "extra_forbidden":
        parent = _model_at(loc[:-1])
        keys = " ".join(parent.model_fields) if parent else ""
        if len(loc) == 1:
            return f"{where}: unknown key {loc[0]!r}; allowed: {keys}"
        return f"{where}: {dotted}: unknown key; allowed: {keys}"
    if typ == "missing":
        owner = _model_at(loc[:-1])
        field = owner.model_fields.get(loc[-1]) if owner else None
        what = allowed(loc[-1]) if loc[-1] in {**SPEC, **SHORTCUTS} else (field.description if field else None)
        return f"{where}: {dotted} missing" + (f" ({what})" if what else "")
    if typ in ("model_type", "dict_type", "model_attributes_type"):
        return f"{where}: {dotted or 'top level'} must be a mapping"
    if typ == "too_short":
        return f"{where}: {dotted} must not be empty"
    return f"{where}: {dotted}: {' '.join(str(err.get('msg', typ)).split())}"


def _refers(name, sets, what, where):
    if name not in sets:
        raise ConfigError(f"{where}: {what} = {name!r}: must name one of parameter_sets ({', '.join(sets)})")


def _check_study(name, st, cfg, where):
    w = f"{where}: studies.{name}"
    if not STUDY_NAME.match(str(name)):
        raise ConfigError(f"{w}: a study name must be letters, digits and _ (starting with a letter)")
    sets = cfg["parameter_sets"]
    if st["base"] not in sets:
        raise ConfigError(f"{w}.base = {st['base']!r}: must name one of parameter_sets ({', '.join(sets)})")
    vary = st["vary"]
    if not 1 <= len(vary) <= 2:
        raise ConfigError(f"{w}.vary: must name one or two parameters to vary")
    total, corners = 1, {}
    for k, spec in vary.items():
        if k not in SPEC and k not in SHORTCUTS and k not in CHOICES:
            raise ConfigError(f"{w}.vary.{k}: not a parameter; allowed: {' '.join(list(SPEC) + list(SHORTCUTS) + list(CHOICES))}")
        n, lo, hi = extent(spec, f"{w}.vary.{k}")
        total *= n
        if total > MAX_POINTS:
            raise ConfigError(f"{w}.vary: more than {MAX_POINTS} points (split the sweep into several studies)")
        # every value of a list, the bounds of a range (within them a range is monotone, so they suffice)
        shown = spec if isinstance(spec, list) else [v for v in (lo, hi) if v is not None]
        for v in shown:
            try:
                if k in CHOICES:
                    if v not in CHOICES[k]:
                        raise ConfigError(f"{k} = {v!r}: must be one of {', '.join(CHOICES[k])}")
                else:
                    check_value(k, v)
            except ConfigError as exc:
                raise ConfigError(f"{w}.vary.{k}: {exc}") from None
        if k not in CHOICES:
            corners[k] = (lo, hi)
    for corner in itertools.product(*corners.values()):
        try:  # the extremes of the sweep resolve (e.g. a huge alpha x beta x k2s would overflow)
            resolve(cfg, st["base"], dict(zip(corners, corner)), where=f"{w}.vary at {dict(zip(corners, corner))}")
        except ConfigError as exc:
            raise ConfigError(str(exc).replace("--set: ", "")) from None
    plot = st.get("plot") or ("lines" if len(vary) == 1 else "map")
    st["plot"] = plot
    if plot == "map" and len(vary) != 2:
        raise ConfigError(f"{w}.plot = map: needs two varied parameters")
    if plot != "map" and len(vary) != 1:
        raise ConfigError(f"{w}.plot = {plot}: needs one varied parameter (map takes two)")
    if plot == "stress_strain" and st["route"] == "events":
        raise ConfigError(f"{w}: plot stress_strain needs route closed or incremental (the Sec. 3 element uses the "
                          "contact forces of every point)")


def validate_config(raw, where="config") -> dict:
    """The configuration, validated, with every default filled in (a new dict); ConfigError with one
    line naming `where` (the file), the key and what is allowed."""
    if not isinstance(raw, dict):
        raise ConfigError(f"{where}: top level must be a mapping")
    try:
        model = Config.model_validate(raw)
    except ValidationError as exc:
        raise ConfigError(_message(exc.errors(include_url=False)[0], where)) from None
    cfg = model.model_dump(exclude_none=True)
    sets = cfg["parameter_sets"]
    for name in sets:
        resolve(cfg, name, where=where)
    figs = cfg["figures"]
    _refers(figs["fig5"]["parameter_set"], sets, "figures.fig5.parameter_set", where)
    for f in ("fig6", "fig7"):
        for n in figs[f]["parameter_sets"]:
            _refers(n, sets, f"figures.{f}.parameter_sets", where)
    fig5_set, fig7_first = figs["fig5"]["parameter_set"], figs["fig7"]["parameter_sets"][0]
    cc = cfg["crosscheck"]
    cc.setdefault("parameter_set", fig5_set)
    _refers(cc["parameter_set"], sets, "crosscheck.parameter_set", where)
    if cc["checks"] > cc["loading_steps"]:
        raise ConfigError(f"{where}: crosscheck.checks = {cc['checks']!r}: must not exceed crosscheck.loading_steps "
                          f"({cc['loading_steps']})")
    bench = cfg["benchmarks"]
    bench.setdefault("work_precision_set", fig5_set)
    bench.setdefault("fixed_step_order_set", fig7_first)
    bench.setdefault("stress_test_sets", list(dict.fromkeys([fig5_set, fig7_first])))
    for key in ("work_precision_set", "fixed_step_order_set"):
        _refers(bench[key], sets, f"benchmarks.{key}", where)
    for n in bench["stress_test_sets"]:
        _refers(n, sets, "benchmarks.stress_test_sets", where)
        if not all(k in sets[n] for k in ("alpha", "beta")):
            raise ConfigError(f"{where}: benchmarks.stress_test_sets: {n!r} must be given by alpha, beta and k2s")
    for name, st in cfg["studies"].items():
        _check_study(name, st, cfg, where)
    for name, ft in cfg["fits"].items():
        w = f"{where}: fits.{name}"
        if not STUDY_NAME.match(str(name)):
            raise ConfigError(f"{w}: a fit name must be letters, digits and _ (starting with a letter)")
        _refers(ft["parameter_set"], sets, f"fits.{name}.parameter_set", where)
        bad = [n for n in ft["free"] if n not in SPEC and n not in SHORTCUTS]
        if bad or len(set(ft["free"])) != len(ft["free"]):
            raise ConfigError(f"{w}.free = {ft['free']!r}: each once, from {' '.join(list(SPEC) + list(SHORTCUTS))}")
    rob = cfg["robustness"]
    if not rob["box"]:
        raise ConfigError(f"{where}: robustness.box: must name at least one unknown to vary")
    if rob["chunks"] > rob["n"]:
        raise ConfigError(f"{where}: robustness.chunks = {rob['chunks']!r}: must not exceed robustness.n ({rob['n']})")
    return cfg


def load_config(path) -> dict:
    """config/config.yaml (or another file) read as plain YAML (safe_load, duplicate keys refused) and
    validated: the configuration with every default filled in."""
    raw = read_yaml(path, ConfigError)
    return validate_config(raw, str(path))
