"""The values of a swept parameter, as a study of config `studies` gives them: a list, or a linear or
logarithmic range, optionally with extra values (e.g. 0 beside a log range)."""

from __future__ import annotations

import math

import numpy as np

from ..core.errors import ConfigError

__all__ = ["values", "extent", "MAX_POINTS"]

#: the most points a study may have (all its varied parameters together): a 10^7-point sweep is ~1 h of
#: the event path on one core; more would not fit in memory as a list of points
MAX_POINTS = 10**7


def _check_range(spec, where):
    """(kind, a, b, n) of a {lin: [a, b, n]} / {log: [a, b, n]} range, checked (without building it)."""
    (kind, args), = spec.items()
    if not (kind in ("lin", "log") and isinstance(args, list) and len(args) == 3):
        return None
    a, b, n = args
    if not all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in (a, b)):
        raise ConfigError(f"{where}.{kind}: bounds must be finite numbers")
    if isinstance(n, bool) or not isinstance(n, int) or n < 2:
        raise ConfigError(f"{where}.{kind}: the number of points must be a whole number >= 2")
    if n > MAX_POINTS:
        raise ConfigError(f"{where}.{kind}: {n} points: at most {MAX_POINTS} (split the sweep into several studies)")
    if not a < b:
        raise ConfigError(f"{where}.{kind}: empty or reversed range [{a}, {b}]: the first bound must be smaller")
    if kind == "log" and a <= 0:
        raise ConfigError(f"{where}.log: bounds must be > 0")
    return kind, a, b, n


def extent(spec, where):
    """(number of values, smallest, largest) of a sweep spec, checked as values() does, without building it
    (min/max None for a list of non-numbers, e.g. the names of a choice)."""
    if isinstance(spec, list):
        vals = values(spec, where)
        nums = [v for v in vals if isinstance(v, (int, float)) and not isinstance(v, bool)]
        return len(vals), (min(nums) if nums else None), (max(nums) if nums else None)
    if isinstance(spec, dict) and "extra" in spec and len(spec) == 2:
        values({"extra": spec["extra"]} | {"lin": [0, 1, 2]}, where)  # checks the extras
        n, lo, hi = extent({k: v for k, v in spec.items() if k != "extra"}, where)
        ex = [float(x) for x in spec["extra"]]
        return n + len(ex), min([lo, *ex]), max([hi, *ex])
    if isinstance(spec, dict) and len(spec) == 1:
        r = _check_range(spec, where)
        if r:
            return r[3], r[1], r[2]
    return len(values(spec, where)), None, None


def values(spec, where):
    """A list, or {lin: [a, b, n]} / {log: [a, b, n]} (optionally with extra: [values...] added to the
    range, e.g. 0 beside a log range) -> list of values (a range with extras: sorted, each once)."""
    if isinstance(spec, list):
        if not spec:
            raise ConfigError(f"{where}: empty list of values")
        if len(spec) > MAX_POINTS:
            raise ConfigError(f"{where}: {len(spec)} values: at most {MAX_POINTS}")
        return spec
    if isinstance(spec, dict) and "extra" in spec and len(spec) == 2:
        extra = spec["extra"]
        if not isinstance(extra, list) or not extra or not all(
                isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in extra):
            raise ConfigError(f"{where}.extra: must be a non-empty list of finite numbers")
        grid = values({k: v for k, v in spec.items() if k != "extra"}, where)
        return sorted(set(grid) | {float(x) for x in extra})
    if isinstance(spec, dict) and len(spec) == 1:
        r = _check_range(spec, where)
        if r:
            kind, a, b, n = r
            return list(np.geomspace(a, b, n) if kind == "log" else np.linspace(a, b, n))
    raise ConfigError(f"{where}: expected a list of values or {{lin: [a, b, n]}} / {{log: [a, b, n]}} "
                      "(optionally with extra: [values])")
