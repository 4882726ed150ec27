"""A restricted parser for the strings of paper/ and of the derivation artefact.

Nothing is ever passed to eval, exec or sympify: the string is parsed by Python's `ast` module
(which executes nothing) and the tree is walked node by node, accepting only numbers, known names,
+ - * / ** and unary minus, single comparisons, and a fixed list of functions (paper/README.md).
Anything else -- attribute access, subscripts, lambdas, keyword arguments, unknown names, huge
exponents -- raises ParseError with the offending fragment.
"""

from __future__ import annotations

import ast

import sympy as sp

from ..core.errors import ParseError
from .symbols import S

__all__ = ["parse", "ParseError", "FUNCTIONS", "INDEX_FUNCTIONS", "INDEXED_FIELDS", "INDICES", "SCALAR_FIELDS",
           "ALLOWED"]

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


ALLOWED = ("allowed: numbers, the declared symbols, + - * / **, one comparison, " + " ".join(FUNCTIONS)
           + "; see paper/README.md")


def parse(text: str, names, *, index_notation: bool = False, where: str = "", evaluate: bool = True):
    """Parse `text` into a sympy expression (or relational) over the symbols `names`.

    names: the allowed symbol names (e.g. the keys of paper/symbols.yaml).
    index_notation: also accept the index-notation vocabulary of paper/README.md.
    where: a label (file, equation id) put in front of error messages.
    evaluate: False keeps the printed structure (no reordering, no merging of equal factors),
    with sums and products flattened -- what the correction search of eqcheck edits.
    """
    if evaluate:
        add, mul, pw = (lambda a, b: a + b), (lambda a, b: a * b), (lambda a, b: a**b)
        neg = lambda a: -a  # noqa: E731
    else:
        def flat(cls, a, b):
            args = [*(a.args if isinstance(a, cls) else (a,)), *(b.args if isinstance(b, cls) else (b,))]
            return cls(*args, evaluate=False)

        add = lambda a, b: flat(sp.Add, a, b)  # noqa: E731
        mul = lambda a, b: flat(sp.Mul, a, b)  # noqa: E731
        pw = lambda a, b: sp.Pow(a, b, evaluate=False)  # noqa: E731
        neg = lambda a: sp.Mul(sp.Integer(-1), a, evaluate=False) if not a.is_Number else -a  # noqa: E731

    prefix = f"{where}: " if where else ""
    if not isinstance(text, str):
        raise ParseError(f"{prefix}expected a string, got {type(text).__name__}")
    if len(text) > MAX_LENGTH:
        raise ParseError(f"{prefix}expression longer than {MAX_LENGTH} characters")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        raise ParseError(f"{prefix}not a valid expression ({exc.msg}): {text!r} ({ALLOWED})") from None
    if sum(1 for _ in ast.walk(tree)) > MAX_NODES:
        raise ParseError(f"{prefix}expression too large")
    allowed = set(names)

    def fail(node, why):
        frag = ast.get_source_segment(text.strip(), node) or type(node).__name__
        raise ParseError(f"{prefix}{why}: {frag!r} ({ALLOWED})")

    def walk(node):
        if isinstance(node, ast.Expression):
            return walk(node.body)
        if isinstance(node, ast.Constant):
            if isinstance(node.value, bool) or not isinstance(node.value, (int, float)):
                fail(node, "only numbers are allowed as constants")
            if isinstance(node.value, float):
                return sp.Rational(repr(node.value)) if abs(node.value) < 1e300 else fail(node, "number out of range")
            return sp.Integer(node.value)
        if isinstance(node, ast.Name):
            name = node.id
            if name == "pi":
                return sp.pi
            if index_notation and name in INDICES:
                return sp.Symbol(name, integer=True)
            if index_notation and name in SCALAR_FIELDS:
                return sp.Symbol(name, real=True)
            if name in allowed:
                return S(name)
            fail(node, "unknown symbol")
        if isinstance(node, ast.UnaryOp):
            if isinstance(node.op, ast.USub):
                return neg(walk(node.operand))
            if isinstance(node.op, ast.UAdd):
                return walk(node.operand)
            fail(node, "operator not allowed")
        if isinstance(node, ast.BinOp):
            left, right = walk(node.left), walk(node.right)
            op = type(node.op)
            if op is ast.Add:
                return add(left, right)
            if op is ast.Sub:
                return add(left, neg(right))
            if op is ast.Mult:
                return mul(left, right)
            if op is ast.Div:
                if evaluate:
                    return left / right
                if left == 1:
                    return pw(right, sp.Integer(-1))
                return mul(left, pw(right, sp.Integer(-1)))
            if op is ast.Pow:
                if right.is_number and abs(right) > MAX_EXPONENT:
                    fail(node, f"exponent larger than {MAX_EXPONENT}")
                return pw(left, right)
            fail(node, "operator not allowed")
        if isinstance(node, ast.Compare):
            if len(node.ops) != 1:
                fail(node, "only a single comparison is allowed")
            left, right = walk(node.left), walk(node.comparators[0])
            ops = {ast.Lt: sp.StrictLessThan, ast.LtE: sp.LessThan, ast.Gt: sp.StrictGreaterThan,
                   ast.GtE: sp.GreaterThan}
            rel = ops.get(type(node.ops[0]))
            if rel is None:
                fail(node, "comparison not allowed")
            return rel(left, right, evaluate=False)
        if isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name) or node.keywords:
                fail(node, "only plain calls of the listed functions are allowed")
            fname = node.func.id
            args = [walk(a) for a in node.args]
            if fname in FUNCTIONS:
                if len(args) != 1:
                    fail(node, f"{fname} takes one argument")
                if fname == "sqrt":
                    return pw(args[0], sp.Rational(1, 2))
                return getattr(sp, fname)(args[0], evaluate=evaluate)
            if index_notation and fname in INDEX_FUNCTIONS + INDEXED_FIELDS:
                return sp.Function(fname)(*args, evaluate=False)
            fail(node, "function not allowed")
        fail(node, "syntax not allowed")

    return walk(tree)
