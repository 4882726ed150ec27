"""The values of a swept parameter, as a study of config `studies` gives them: a list, or a linear or
logarithmic range, optionally with extra values (e.g. 0 beside a log range)."""

from __future__ import annotations

import math

import numpy as np

from ..core.errors import ConfigError

__all__ = ["values"]


def values(spec, where):
    """A list, or {lin: [a, b, n]} / {log: [a, b, n]} (optionally with extra: [values...] added to the
    range, e.g. 0 beside a log range) -> list of values (a range with extras: sorted, each once)."""
    if isinstance(spec, list):
        if not spec:
            raise ConfigError(f"{where}: empty list of values")
        return spec
    if isinstance(spec, dict) and "extra" in spec and len(spec) == 2:
        extra = spec["extra"]
        if not isinstance(extra, list) or not extra or not all(
                isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in extra):
            raise ConfigError(f"{where}.extra: must be a non-empty list of finite numbers")
        grid = values({k: v for k, v in spec.items() if k != "extra"}, where)
        return sorted(set(grid) | {float(x) for x in extra})
    if isinstance(spec, dict) and len(spec) == 1:
        (kind, args), = spec.items()
        if kind in ("lin", "log") and isinstance(args, list) and len(args) == 3:
            a, b, n = args
            if not all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in (a, b)):
                raise ConfigError(f"{where}.{kind}: bounds must be finite numbers")
            if isinstance(n, bool) or not isinstance(n, int) or n < 2:
                raise ConfigError(f"{where}.{kind}: the number of points must be a whole number >= 2")
            if not a < b:
                raise ConfigError(f"{where}.{kind}: empty or reversed range [{a}, {b}]: the first bound must be smaller")
            if kind == "log":
                if a <= 0:
                    raise ConfigError(f"{where}.log: bounds must be > 0")
                return list(np.geomspace(a, b, n))
            return list(np.linspace(a, b, n))
    raise ConfigError(f"{where}: expected a list of values or {{lin: [a, b, n]}} / {{log: [a, b, n]}} "
                      "(optionally with extra: [values])")
