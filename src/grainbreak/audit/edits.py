"""Edits of a printed expression tree: what a correction of the audit is made of, as data.

The tree.  The printed right-hand side of an item (`rhs`, or `expr` for an item without one) parsed
with `grainbreak.symbolic.parsing.parse(text, names, index_notation=..., evaluate=False)`: the
printed structure, sums and products flattened, `a - b` as `Add(a, Mul(-1, b))`, `a / b` as
`Mul(a, Pow(b, -1))`.  For the balance equations whose reference is the whole equation X = 0 ((3),
(4)) it is `Add(lhs, Mul(-1, rhs))` of the two sides parsed that way.  A path is the list of argument
positions from the root (`expr.args[i]`, then its `.args[j]`, ...); [] is the root.

An edit (as stored on the entry, `Entry.edits`, a list of these):

    {"op": "multiply_term", "path": [0, 1], "factor": "sqrt(3)"}

with the op, the path of the node it acts on and its arguments as sympy `sstr` strings (parse them
with the restricted parser, or use `from_dicts`).  The ops:

    drop_term      path -> a term of a sum: removed from it (one term left: the term replaces the sum)
    negate_term    path -> a term of a sum: replaced by Mul(-1, term)
    multiply_term  path -> a term of a sum; factor: replaced by Mul(factor, term)
    drop_factor    path -> a factor of a product: removed (one factor left: it replaces the product)
    set_exponent   path -> a power; exponent: Pow(base, exponent) (exponent 1: the base alone)
    square         path -> any node: Pow(node, 2)
    replace_symbol path -> a symbol; by: that node replaced by the symbol `by` (this occurrence only)
    replace_index  path -> an index (i j k l); by: replaced by the index `by` (this occurrence only)
    rename_index   path []; from, to: every occurrence of the index `from` replaced by `to`
    multiply       path []; factor: the whole tree T becomes sympy.Mul(factor, T) (evaluated at the
                   top level, so the factor merges with the leading numeric factor and equal powers)
    add_term       path []; term: Add(T, term)
    complete_root  path -> a square root Pow(A, 1/2); term: A, read as N / D with D the product of
                   its factors with exponent -1 (D = 1 if none), becomes Mul(Add(N, term), Pow(D, -1))

Products, sums and powers are rebuilt with evaluate=False, other functions (sin, ...) evaluated.
`apply_edits(tree, edits)` applies a list in one pass over the original tree: every path refers
to the tree as printed, the order of the list does not matter, and no two edits of a list act on
the same node.  The corrected expression of an entry is `apply_edits(printed tree, edits)`, without
any simplification; its `corrected` string is `sstr(tree, order="none")` (the printed order of terms
and factors), with `lhs = ` in front.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..symbolic.parsing import parse
from .indices import INDEX_NAMES

__all__ = ["OPS", "GLOBAL_OPS", "Edit", "Candidate", "apply_edits", "to_dicts", "from_dicts", "node_at",
           "tree_paths", "replace_at", "rebuild", "compatible"]

#: op -> the names of its arguments
OPS = {"drop_term": (), "negate_term": (), "multiply_term": ("factor",), "drop_factor": (),
       "set_exponent": ("exponent",), "square": (), "replace_symbol": ("by",), "replace_index": ("by",),
       "rename_index": ("from", "to"), "multiply": ("factor",), "add_term": ("term",),
       "complete_root": ("term",)}
#: ops on the whole tree (path []), applied after the others, in list order
GLOBAL_OPS = ("rename_index", "multiply", "add_term")
#: ops that remove the node at `path` from its parent
_REMOVE = {"drop_term": sp.Add, "drop_factor": sp.Mul}


@dataclass(frozen=True)
class Edit:
    op: str
    path: tuple = ()
    args: tuple = ()  # ((name, sympy object), ...) in the order of OPS[op]

    def arg(self, name):
        return dict(self.args)[name]

    def to_dict(self):
        return {"op": self.op, "path": list(self.path), **{k: sp.sstr(v) for k, v in self.args}}


@dataclass
class Candidate:
    """A correction: its cost (smaller first), its description, its edits, and the corrected tree."""
    cost: float
    desc: str
    edits: tuple
    tree: object = field(default=None, compare=False)


def tree_paths(expr, path=()):
    """(path, node) of every node, root first; the exponent of a power is not entered."""
    yield path, expr
    for i, a in enumerate(expr.args):
        if isinstance(expr, sp.Pow) and i == 1:
            continue
        yield from tree_paths(a, path + (i,))


def node_at(expr, path):
    """The node of expr at `path` (argument positions from the root; [] is expr itself)."""
    for i in path:
        expr = expr.args[i]
    return expr


def rebuild(node, args):
    """node with new args, as printed: sums, products and powers unevaluated (a sum or product of one
    argument is that argument), other functions evaluated."""
    if isinstance(node, (sp.Add, sp.Mul)):
        return args[0] if len(args) == 1 else node.func(*args, evaluate=False)
    if isinstance(node, sp.Pow):
        return sp.Pow(*args, evaluate=False)
    return node.func(*args)


def _rename(node, old, new):
    """node with every occurrence of the symbol old replaced by new, sums and products kept as printed
    (xreplace would re-evaluate them into sympy's order)."""
    if node == old:
        return new
    if not node.args or old not in node.free_symbols:
        return node
    return rebuild(node, [_rename(a, old, new) for a in node.args])


def replace_at(expr, path, new):
    """expr with the node at path replaced by new (the rest as printed)."""
    if not path:
        return new
    args = list(expr.args)
    args[path[0]] = replace_at(args[path[0]], path[1:], new)
    return rebuild(expr, args)


def _local(edit, node):
    op = edit.op
    if op == "negate_term":
        return sp.Mul(-1, node, evaluate=False)
    if op == "multiply_term":  # into the term's product, after its sign: -a b -> -f a b
        if isinstance(node, sp.Mul):
            args = list(node.args)
            at = 1 if args[0] == -1 else 0
            return sp.Mul(*args[:at], edit.arg("factor"), *args[at:], evaluate=False)
        return sp.Mul(edit.arg("factor"), node, evaluate=False)
    if op == "set_exponent":
        e = edit.arg("exponent")
        return node.args[0] if e == 1 else sp.Pow(node.args[0], e, evaluate=False)
    if op == "square":
        return sp.Pow(node, 2, evaluate=False)
    if op in ("replace_symbol", "replace_index"):
        return edit.arg("by")
    if op == "complete_root":
        arg = node.args[0]
        dens = [a.args[0] for a in (arg.args if isinstance(arg, sp.Mul) else ())
                if isinstance(a, sp.Pow) and a.args[1] == -1]
        den = sp.Mul(*dens) if dens else sp.Integer(1)
        num = sp.Mul(*[a for a in arg.args if not (isinstance(a, sp.Pow) and a.args[1] == -1)],
                     evaluate=False) if dens else arg
        terms = list(num.args) if isinstance(num, sp.Add) else [num]  # the term joins the sum under the root
        new_arg = sp.Mul(sp.Add(*terms, edit.arg("term"), evaluate=False), sp.Pow(den, -1, evaluate=False),
                         evaluate=False)
        return sp.Pow(new_arg, sp.Rational(1, 2), evaluate=False)
    raise ValueError(f"unknown edit op {op!r}")


def compatible(edits) -> bool:
    """No two edits act on the same node (the global ops excepted)."""
    paths = [e.path for e in edits if e.op not in GLOBAL_OPS]
    return len(paths) == len(set(paths))


def apply_edits(tree, edits):
    """The tree with the edits applied (module docstring): one pass, paths into the tree as given."""
    local = {}
    for e in edits:
        if e.op in GLOBAL_OPS:
            continue
        if e.path in local:
            raise ValueError(f"two edits act on the node at {list(e.path)}")
        local[e.path] = e
    prefixes = {p[:k] for p in local for k in range(len(p) + 1)}

    def walk(node, path):
        if path not in prefixes:
            return node
        args, changed = [], False
        for i, a in enumerate(node.args):
            child = path + (i,)
            e = local.get(child)
            if e is not None and e.op in _REMOVE:
                if not isinstance(node, _REMOVE[e.op]):
                    raise ValueError(f"{e.op} at {list(child)}: the parent is not a {_REMOVE[e.op].__name__}")
                changed = True
                continue
            new = walk(a, child)
            changed |= new is not a
            args.append(new)
        out = rebuild(node, args) if changed else node
        e = local.get(path)
        if e is not None and e.op not in _REMOVE:
            out = _local(e, out)
        return out

    out = walk(tree, ())
    for e in edits:
        if e.op == "rename_index":
            out = _rename(out, sp.Symbol(e.arg("from"), integer=True), sp.Symbol(e.arg("to"), integer=True))
        elif e.op == "multiply":
            out = sp.Mul(e.arg("factor"), out)
        elif e.op == "add_term":
            out = sp.Add(out, e.arg("term"), evaluate=False)
    return out


def to_dicts(edits) -> list:
    """The edits in their stored form (the dicts of Entry.edits; from_dicts reads them back)."""
    return [e.to_dict() for e in edits]


def from_dicts(items, names) -> tuple:
    """Edits from their stored form (names: the symbol names of paper/symbols.yaml)."""
    out = []
    for d in items:
        op = d["op"]
        if op not in OPS:
            raise ValueError(f"unknown edit op {op!r}")
        args = []
        for k in OPS[op]:
            text = d[k]
            if op in ("rename_index",):
                args.append((k, text))
            elif op == "replace_index" or text in INDEX_NAMES and op == "replace_symbol" and text not in names:
                args.append((k, sp.Symbol(text, integer=True)))
            else:
                args.append((k, parse(text, names, index_notation=True)))
        out.append(Edit(op, tuple(d["path"]), tuple(args)))
    return tuple(out)
