"""The field types of the configuration's models: a number with its range, a named choice, a name, a
flag, a list of names, a dimension of the robustness box -- each checks its value with a one-line error
(`fail`) and carries its JSON-schema fragment (grainbreak.config.schema declares the models with them).
"""

from __future__ import annotations

import math
import sys
from typing import Annotated, Any

from pydantic import BeforeValidator, WithJsonSchema
from pydantic_core import PydanticCustomError

from ..core.errors import ConfigError
from ..model.choices import CELL_AREA
from ..model.parameters import SHORTCUTS, SPEC, check_value
from ..model.parameters import allowed as allowed_text

__all__ = ["TINY", "fail", "Param", "Num", "Choice", "Name", "Flag", "Names", "CellArea", "BoxDim"]

TINY = sys.float_info.min


def fail(tail: str):
    """A validation error whose message is `<file>: <dotted key><tail>` (see grainbreak.config.validate)."""
    raise PydanticCustomError("grainbreak", "{tail}", {"tail": tail})


def _is_number(x, integer=False):
    if isinstance(x, bool):
        return False
    if integer:
        return isinstance(x, int)
    return isinstance(x, (int, float)) and math.isfinite(x) and not (x != 0 and abs(x) < TINY)


def Param(name):
    """A model parameter (SPEC) or shortcut (SHORTCUTS): its row's unit, bound and meaning."""
    unit, lo, kind, meaning = {**SPEC, **SHORTCUTS}[name]

    def check(x):
        try:
            return check_value(name, x)
        except ConfigError as exc:
            fail(str(exc)[len(name):])

    bound = {"exclusiveMinimum" if kind == "gt" else "minimum": lo}
    return Annotated[float, BeforeValidator(check),
                     WithJsonSchema({"type": "number", **bound, "description": f"{unit}; {meaning}"})]


def Num(description, lo=None, hi=None, lo_open=False, hi_open=False, integer=False):
    """A number (or a whole number) in a range, with a one-line message naming the range."""
    what = "a whole number" if integer else "a number"
    if lo is not None and hi is not None:
        rule = f"{what} in {'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
    elif lo is not None:
        rule = f"{what} {'>' if lo_open else '>='} {lo:g}"
    else:
        rule = what

    def check(x):
        ok = _is_number(x, integer)
        if ok and lo is not None:
            ok = x > lo if lo_open else x >= lo
        if ok and hi is not None:
            ok = x < hi if hi_open else x <= hi
        if not ok:
            fail(f" = {x!r}: must be {rule} ({description})")
        return x

    schema = {"type": "integer" if integer else "number", "description": description}
    if lo is not None:
        schema["exclusiveMinimum" if lo_open else "minimum"] = lo
    if hi is not None:
        schema["exclusiveMaximum" if hi_open else "maximum"] = hi
    return Annotated[int if integer else float, BeforeValidator(check), WithJsonSchema(schema)]


def Choice(values, description):
    """A string among `values` (a named choice or a route): one-line error naming what is allowed."""
    def check(x):
        if not isinstance(x, str) or x not in values:
            fail(f" = {x!r}: must be one of {', '.join(values)} ({description})")
        return x

    return Annotated[str, BeforeValidator(check),
                     WithJsonSchema({"enum": list(values), "description": description})]


def Name(description):
    """A non-empty string (a parameter set, a file, a study's name)."""
    def check(x):
        if not isinstance(x, str) or not x:
            fail(f" = {x!r}: must be a name ({description})")
        return x

    return Annotated[str, BeforeValidator(check), WithJsonSchema({"type": "string", "description": description})]


def Flag(description):
    """true or false (YAML booleans only: a string "true" is refused)."""
    def check(x):
        if not isinstance(x, bool):
            fail(f" = {x!r}: must be true or false ({description})")
        return x

    return Annotated[bool, BeforeValidator(check), WithJsonSchema({"type": "boolean", "description": description})]


def Names(description):
    """A non-empty list of non-empty strings (the free parameters of a fit, a figure's sets)."""
    def check(x):
        if not isinstance(x, list) or not x or not all(isinstance(n, str) and n for n in x):
            fail(f" = {x!r}: must be a non-empty list of names ({description})")
        return x

    return Annotated[list, BeforeValidator(check),
                     WithJsonSchema({"type": "array", "minItems": 1, "items": {"type": "string"},
                                     "description": description})]


def _cell_area(x):
    if x == "hexagonal" or (_is_number(x) and x > 0):
        return x
    fail(f" = {x!r}: must be 'hexagonal' or an area > 0 (m^2)")


CellArea = Annotated[Any, BeforeValidator(_cell_area),
                     WithJsonSchema({"oneOf": [{"enum": list(CELL_AREA)}, {"type": "number", "exclusiveMinimum": 0}],
                                     "description": "V of (56): 'hexagonal' (2 sqrt(3) R^2) or an area in m^2"})]


def BoxDim(name, values=None, description=""):
    """One unknown of the robustness box: a list of its values, or (a number) a range {log: [a, b]} /
    {lin: [a, b]} sampled continuously.  name: a model parameter / shortcut (SPEC, SHORTCUTS), or the
    allowed values of a named choice; "integer" (whole numbers >= 1), "cell" ('hexagonal' or x R^2 > 0)."""
    def one(x):
        if values == "integer":
            return _is_number(x, integer=True) and x >= 1
        if values == "cell":
            return x == "hexagonal" or (_is_number(x) and x > 0)
        if values is not None:
            return isinstance(x, str) and x in values
        try:
            check_value(name, x)
            return True
        except ConfigError:
            return False

    rule = ("whole numbers >= 1" if values == "integer" else "'hexagonal' or multiples of R^2 > 0" if values == "cell"
            else f"values of {', '.join(values)}" if values is not None else f"values of {name} ({allowed_text(name)})")

    def check(x):
        if isinstance(x, list) and x and all(one(v) for v in x) and len(set(map(str, x))) == len(x):
            return x
        if values is None and isinstance(x, dict) and len(x) == 1:
            (kind, ab), = x.items()
            if kind in ("lin", "log") and isinstance(ab, list) and len(ab) == 2 and all(one(v) for v in ab):
                if not ab[0] < ab[1]:
                    fail(f".{kind} = {ab!r}: empty or reversed range (the first bound must be smaller)")
                if kind == "log" and ab[0] <= 0:
                    fail(f".log = {ab!r}: bounds must be > 0")
                return x
        fail(f" = {x!r}: must be a non-empty list of distinct {rule}"
             + (" or a range {log: [a, b]} / {lin: [a, b]}" if values is None else "") + f" ({description})")

    schema = {"description": f"{description}: a list of {rule}" + (" or {log: [a, b]} / {lin: [a, b]}"
                                                                   if values is None else "")}
    return Annotated[Any, BeforeValidator(check), WithJsonSchema(schema)]
