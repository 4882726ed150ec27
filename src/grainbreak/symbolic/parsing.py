"""A restricted parser for the strings of paper/ and of the derivation artefact.

Nothing is ever passed to eval, exec or sympify: the string is parsed by Python's `ast` module
(which executes nothing) and walked node by node by grainbreak.symbolic.grammar, which accepts only
numbers, known names, + - * / ** and unary minus, one comparison, and a fixed list of functions
(paper/README.md); this module builds the sympy expression of what it accepts.  Anything else --
attribute access, subscripts, lambdas, keyword arguments, unknown names, huge exponents -- raises
ParseError with the offending fragment.
"""

from __future__ import annotations

import sympy as sp

from ..core.errors import ParseError
from .grammar import (ALLOWED, FUNCTIONS, INDEX_FUNCTIONS, INDEXED_FIELDS, INDICES, SCALAR_FIELDS, MAX_EXPONENT,
                      MAX_LENGTH, MAX_NODES, walk)
from .symbols import S

__all__ = ["parse", "ParseError", "FUNCTIONS", "INDEX_FUNCTIONS", "INDEXED_FIELDS", "INDICES", "SCALAR_FIELDS",
           "ALLOWED", "MAX_LENGTH", "MAX_NODES", "MAX_EXPONENT"]

_RELATIONS = {"<": sp.StrictLessThan, "<=": sp.LessThan, ">": sp.StrictGreaterThan, ">=": sp.GreaterThan}


class _Sympy:
    """The grammar's nodes as sympy objects (evaluated, or keeping the printed structure)."""

    def __init__(self, evaluate):
        self.evaluate = evaluate

    def number(self, v):
        return sp.Rational(repr(v)) if isinstance(v, float) else sp.Integer(v)

    def pi(self):
        return sp.pi

    def symbol(self, name):
        return S(name)

    def index(self, name):
        return sp.Symbol(name, integer=True)

    def scalar_field(self, name):
        return sp.Symbol(name, real=True)

    def _flat(self, cls, a, b):
        args = [*(a.args if isinstance(a, cls) else (a,)), *(b.args if isinstance(b, cls) else (b,))]
        return cls(*args, evaluate=False)

    def neg(self, a):
        if self.evaluate:
            return -a
        return sp.Mul(sp.Integer(-1), a, evaluate=False) if not a.is_Number else -a

    def add(self, a, b):
        return a + b if self.evaluate else self._flat(sp.Add, a, b)

    def sub(self, a, b):
        return self.add(a, self.neg(b))

    def mul(self, a, b):
        return a * b if self.evaluate else self._flat(sp.Mul, a, b)

    def div(self, a, b):
        if self.evaluate:
            return a / b
        if a == 1:
            return sp.Pow(b, sp.Integer(-1), evaluate=False)
        return self.mul(a, sp.Pow(b, sp.Integer(-1), evaluate=False))

    def pow(self, a, b):
        return a**b if self.evaluate else sp.Pow(a, b, evaluate=False)

    def compare(self, op, a, b):
        return _RELATIONS[op](a, b, evaluate=False)

    def function(self, fname, a):
        if fname == "sqrt":
            return self.pow(a, sp.Rational(1, 2))
        return getattr(sp, fname)(a, evaluate=self.evaluate)

    def index_function(self, fname, args):
        return sp.Function(fname)(*args, evaluate=False)


def parse(text: str, names, *, index_notation: bool = False, where: str = "", evaluate: bool = True):
    """Parse `text` into a sympy expression (or relational) over the symbols `names`.

    names: the allowed symbol names (e.g. the keys of paper/symbols.yaml).
    index_notation: also accept the index-notation vocabulary of paper/README.md.
    where: a label (file, equation id) put in front of error messages.
    evaluate: False keeps the printed structure (no reordering, no merging of equal factors),
    with sums and products flattened -- the tree the correction search of the audit edits
    (grainbreak.audit.edits).
    """
    try:
        return walk(text, names, _Sympy(evaluate), index_notation=index_notation, where=where)
    except ParseError:
        raise
    except (TypeError, ValueError, ArithmeticError, RecursionError) as exc:  # sympy refuses a combination
        prefix = f"{where}: " if where else ""
        raise ParseError(f"{prefix}not a valid expression ({type(exc).__name__}: {' '.join(str(exc).split())}): "
                         f"{text!r} ({ALLOWED})") from None
