"""The grammar of the strings of paper/ and of the derivation artefact, without sympy.

One walk over Python's `ast` tree (which executes nothing) decides what is accepted: numbers,
known names, + - * / ** and unary minus, one comparison (at the top), a fixed list of functions, and
in index notation the indexed fields and index functions of paper/README.md with their indices.
Anything else -- attribute access, subscripts, lambdas, keyword arguments, unknown names, huge
exponents, a scalar where an index belongs -- raises ParseError with the offending fragment.

`walk(text, names, builder)` hands each accepted node to a builder: grainbreak.symbolic.parsing's
builds sympy expressions; `check()` uses a builder that builds nothing, so that the workflow can
validate every transcription file when it is parsed without importing sympy (the full parse runs in
the jobs).  Both go through the same walk: they accept and refuse the same strings.
"""

from __future__ import annotations

import ast
import math

from ..core.errors import ParseError

__all__ = ["walk", "check", "ParseError", "FUNCTIONS", "INDEX_FUNCTIONS", "INDEXED_FIELDS", "INDICES",
           "SCALAR_FIELDS", "ALLOWED", "MAX_LENGTH", "MAX_NODES", "MAX_EXPONENT"]

MAX_LENGTH = 20000
MAX_NODES = 20000
MAX_EXPONENT = 64

FUNCTIONS = ("sqrt", "sin", "cos", "tan", "asin", "acos", "atan", "Abs")
INDEX_FUNCTIONS = ("delta", "e3", "D", "Diff", "Int")
INDEXED_FIELDS = (
    "n", "t", "u", "u_a", "u_b", "du", "eps", "eps_p", "eps_pn", "eps_pt", "kappa", "kappa_p",
    "sigma", "mu", "d_eps_p", "d_kappa_p",
)
INDICES = ("i", "j", "k", "l")
SCALAR_FIELDS = ("omega", "psi", "Phi", "Dis")
#: index functions: (number of arguments, positions that take an index); indexed fields take indices only
_INDEX_ARGS = {"delta": (2, (0, 1)), "e3": (2, (0, 1)), "D": (2, (1,)), "Diff": (2, ()), "Int": (1, ())}

ALLOWED = ("allowed: numbers, the declared symbols, + - * / **, one comparison, " + " ".join(FUNCTIONS)
           + "; see paper/README.md")

_MATH = {"sqrt": math.sqrt, "sin": math.sin, "cos": math.cos, "tan": math.tan, "asin": math.asin,
         "acos": math.acos, "atan": math.atan, "Abs": abs}
_COMPARE = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">="}


def _const(op, *xs):
    """The float value of a constant subexpression (None if not constant or not a finite real):
    what the exponent limit is judged on, the same for every builder."""
    if any(x is None for x in xs):
        return None
    try:
        v = op(*xs)
    except (ArithmeticError, ValueError, TypeError):
        return None
    return v if isinstance(v, (int, float)) and math.isfinite(v) else None


def walk(text, names, builder, *, index_notation: bool = False, where: str = ""):
    """Parse `text` with the grammar and build the result with `builder` (an object with the methods
    number, pi, symbol, index, scalar_field, neg, add, sub, mul, div, pow, compare, function,
    index_function)."""
    prefix = f"{where}: " if where else ""
    if not isinstance(text, str):
        raise ParseError(f"{prefix}expected a string, got {type(text).__name__}")
    if len(text) > MAX_LENGTH:
        raise ParseError(f"{prefix}expression longer than {MAX_LENGTH} characters")
    source = text.strip()
    try:
        tree = ast.parse(source, mode="eval")
    except SyntaxError as exc:
        raise ParseError(f"{prefix}not a valid expression ({exc.msg}): {text!r} ({ALLOWED})") from None
    if sum(1 for _ in ast.walk(tree)) > MAX_NODES:
        raise ParseError(f"{prefix}expression too large")
    allowed = set(names)

    def fail(node, why):
        frag = ast.get_source_segment(source, node) or type(node).__name__
        raise ParseError(f"{prefix}{why}: {frag!r} ({ALLOWED})")

    def index_arg(node, fname):
        """An argument that must be an index (i j k l) or a component number (1, 2)."""
        if isinstance(node, ast.Name) and node.id in INDICES:
            return builder.index(node.id)
        if isinstance(node, ast.Constant) and type(node.value) is int and node.value in (1, 2):
            return builder.number(node.value)
        fail(node, f"{fname}(...) takes an index ({' '.join(INDICES)}) or 1, 2 here")

    def expr(node, top=False):
        """(built value, constant float value or None)."""
        if isinstance(node, ast.Expression):
            return expr(node.body, top)
        if isinstance(node, ast.Constant):
            v = node.value
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                fail(node, "only numbers are allowed as constants")
            if isinstance(v, float) and not abs(v) < 1e300:
                fail(node, "number out of range")
            return builder.number(v), _const(float, v)
        if isinstance(node, ast.Name):
            name = node.id
            if name == "pi":
                return builder.pi(), math.pi
            if index_notation and name in INDICES:
                return builder.index(name), None
            if index_notation and name in SCALAR_FIELDS:
                return builder.scalar_field(name), None
            if name in allowed:
                return builder.symbol(name), None
            fail(node, "unknown symbol")
        if isinstance(node, ast.UnaryOp):
            if isinstance(node.op, (ast.USub, ast.UAdd)):
                a, va = expr(node.operand)
                if isinstance(node.op, ast.UAdd):
                    return a, va
                return builder.neg(a), _const(lambda x: -x, va)
            fail(node, "operator not allowed")
        if isinstance(node, ast.BinOp):
            (a, va), (b, vb) = expr(node.left), expr(node.right)
            op = type(node.op)
            if op is ast.Add:
                return builder.add(a, b), _const(lambda x, y: x + y, va, vb)
            if op is ast.Sub:
                return builder.sub(a, b), _const(lambda x, y: x - y, va, vb)
            if op is ast.Mult:
                return builder.mul(a, b), _const(lambda x, y: x * y, va, vb)
            if op is ast.Div:
                return builder.div(a, b), _const(lambda x, y: x / y, va, vb)
            if op is ast.Pow:
                if vb is not None and abs(vb) > MAX_EXPONENT:
                    fail(node, f"exponent larger than {MAX_EXPONENT}")
                return builder.pow(a, b), _const(lambda x, y: x**y if abs(y) <= MAX_EXPONENT else None, va, vb)
            fail(node, "operator not allowed")
        if isinstance(node, ast.Compare):
            if not top:
                fail(node, "a comparison is allowed only as the whole expression")
            if len(node.ops) != 1:
                fail(node, "only a single comparison is allowed")
            if type(node.ops[0]) not in _COMPARE:
                fail(node, "comparison not allowed")
            (a, _), (b, _) = expr(node.left), expr(node.comparators[0])
            return builder.compare(_COMPARE[type(node.ops[0])], a, b), None
        if isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name) or node.keywords:
                fail(node, "only plain calls of the listed functions are allowed")
            fname = node.func.id
            if fname in FUNCTIONS:
                if len(node.args) != 1:
                    fail(node, f"{fname} takes one argument")
                a, va = expr(node.args[0])
                return builder.function(fname, a), _const(_MATH[fname], va)
            if index_notation and fname in INDEXED_FIELDS:
                if not node.args:
                    fail(node, f"{fname}(...) needs its indices")
                return builder.index_function(fname, [index_arg(a, fname) for a in node.args]), None
            if index_notation and fname in INDEX_FUNCTIONS:
                nargs, index_positions = _INDEX_ARGS[fname]
                if len(node.args) != nargs:
                    fail(node, f"{fname} takes {nargs} argument{'s' if nargs > 1 else ''}")
                args = [index_arg(a, fname) if k in index_positions else expr(a)[0]
                        for k, a in enumerate(node.args)]
                return builder.index_function(fname, args), None
            fail(node, "function not allowed")
        fail(node, "syntax not allowed")

    return expr(tree, top=True)[0]


class _Nothing:
    """A builder that builds nothing: the grammar alone."""

    def __getattr__(self, name):
        return lambda *args: None


def check(text, names, *, index_notation: bool = False, where: str = "") -> None:
    """Accept `text` or raise ParseError, exactly as grainbreak.symbolic.parsing.parse would, without
    sympy (nothing is built)."""
    walk(text, names, _Nothing(), index_notation=index_notation, where=where)
