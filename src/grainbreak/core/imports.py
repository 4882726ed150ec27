"""The grainbreak modules a script or module imports, directly or not, read from the source.

Python's `ast` parses each import statement (`import_statements`); nothing is imported or run.
Every `import` statement counts, at module level or inside a function; `from pkg import name`
counts the module that provides `name` (a submodule, or the module a subpackage's lazy `exports`
table names); importing a module counts the `__init__.py` of each package above it, which Python
executes.

`closure(paths)` gives the sorted source files; the workflow lists them as a rule's code inputs
(`workflow/rules/common.smk`, as the one file `stamp` makes for them), and `grainbreak.generated`
hashes them into the key of the generated code, so that an edit of any of them reaches everything
built from it, and nothing else.
"""

from __future__ import annotations

import ast
import json
import os
import re
from functools import lru_cache

from .jsonio import temporary_path

__all__ = ["SRC", "module_file", "import_statements", "imports_of", "closure", "module_name", "stamp"]

SRC = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # .../src
PACKAGE = "grainbreak"


def module_file(name: str, src: str = SRC):
    """Source file of module `name` (a package gives its __init__.py), or None if not ours."""
    if name != PACKAGE and not name.startswith(PACKAGE + "."):
        return None
    base = os.path.join(src, *name.split("."))
    if os.path.isdir(base) and os.path.exists(os.path.join(base, "__init__.py")):
        return os.path.join(base, "__init__.py")
    if os.path.exists(base + ".py"):
        return base + ".py"
    return None


def module_name(path: str, src: str = SRC) -> str:
    """The dotted name of the module of a source file under src (an __init__.py gives its package)."""
    rel = os.path.relpath(os.path.abspath(path), src)
    parts = rel[:-3].split(os.sep)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


@lru_cache(maxsize=None)
def _lazy_table(init_path: str) -> dict:
    """name -> submodule of a package's `exports(__name__, {...})` call (empty if none)."""
    tree = ast.parse(open(init_path).read(), init_path)
    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and getattr(node.func, "id", getattr(node.func, "attr", None)) == "exports"
                and len(node.args) == 2 and isinstance(node.args[1], ast.Dict)):
            table = ast.literal_eval(node.args[1])
            return {n: mod for mod, names in table.items() for n in names}
    return {}


#: where an import statement can start: at a line's first word, or after a `;` or a block header's
#: `:` on the same line (`if x: import y`)
_START = re.compile(r"(?:^|[;:])[ \t]*(?:import|from)[ \t\\(]", re.M)


def _code(line: str) -> str:
    """A line of an import statement without its comment (an import statement holds no string)."""
    return line.split("#", 1)[0]


def import_statements(text: str) -> list:
    """The import statements (ast.Import, ast.ImportFrom) of a module's source, at any depth (module
    level, function and class bodies, if/try/with/for/while/match blocks), found without parsing the
    whole module: each place where one can start is parsed on its own, to the end of its logical line
    (a parenthesized list, backslash continuations).  Parsing every module whole was most of the time
    of a cold workflow parse.  A line of a triple-quoted string that reads as an import also counts (a
    dependency too many, never one missing); tests/test_architecture.py checks that for every source
    file of src/ and workflow/scripts/ the result is exactly the import statements of its syntax tree."""
    out = []
    for m in _START.finditer(text):
        start = m.start() + (text[m.start()] in ";:")
        end = text.find("\n", start)
        end = len(text) if end < 0 else end
        code = _code(text[start:end])
        if "(" in code and ")" not in code:  # a parenthesized list: to the line that closes it
            while end < len(text) and ")" not in code:
                nxt = text.find("\n", end + 1)
                nxt = len(text) if nxt < 0 else nxt
                code, end = _code(text[end + 1:nxt]), nxt
        while text[start:end].rstrip().endswith("\\") and end < len(text):
            nxt = text.find("\n", end + 1)
            end = len(text) if nxt < 0 else nxt
        try:
            tree = ast.parse(text[start:end].strip())
        except SyntaxError:  # not a statement (a `from` or `import` inside a string or an expression)
            continue
        out += [n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))]
    return out


def _parents(name: str) -> list[str]:
    parts = name.split(".")
    return [".".join(parts[:i]) for i in range(1, len(parts))]


@lru_cache(maxsize=None)
def _direct(path: str, src: str) -> tuple:
    """Modules (names) imported by the file at `path` (its own package __init__s not included)."""
    in_pkg = os.path.commonpath([os.path.abspath(path), src]) == src
    me = module_name(path, src) if in_pkg else None
    is_pkg = os.path.basename(path) == "__init__.py"
    out = set()

    def add(mod):
        if module_file(mod, src):
            out.add(mod)
            out.update(p for p in _parents(mod) if module_file(p, src))

    for node in import_statements(open(path).read()):
        if isinstance(node, ast.Import):
            for a in node.names:
                add(a.name)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                if me is None:
                    continue
                base = me.split(".") if is_pkg else me.split(".")[:-1]
                base = base[: len(base) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            if not module_file(mod, src):
                continue
            add(mod)
            lazy = _lazy_table(module_file(mod, src)) if module_file(mod, src).endswith("__init__.py") else {}
            for a in node.names:
                if module_file(f"{mod}.{a.name}", src):
                    add(f"{mod}.{a.name}")
                elif a.name in lazy:
                    add(f"{mod}.{lazy[a.name]}")
    if me:
        out.update(p for p in _parents(me) if module_file(p, src))
    out.discard(me)
    return tuple(sorted(out))


def imports_of(path: str, src: str = SRC) -> list[str]:
    """Every grainbreak module the file at `path` imports, directly or not (sorted names)."""
    seen, todo = set(), list(_direct(os.path.abspath(path), src))
    while todo:
        mod = todo.pop()
        if mod in seen:
            continue
        seen.add(mod)
        todo.extend(_direct(module_file(mod, src), src))
    if os.path.commonpath([os.path.abspath(path), src]) == src:
        seen.discard(module_name(path, src))
    return sorted(seen)


def closure(paths, src: str = SRC, include_self: bool = True) -> list[str]:
    """Source files of the modules the given files import, directly or not (and the files in src
    themselves if include_self), sorted and relative to the current directory when below it."""
    files = set()
    for path in paths:
        if include_self and os.path.commonpath([os.path.abspath(path), src]) == src:
            files.add(os.path.abspath(path))
        files.update(module_file(m, src) for m in imports_of(path, src))
    cwd = os.getcwd()
    return sorted(os.path.relpath(f, cwd) if f.startswith(cwd + os.sep) else f for f in files)


def stamp(path: str, files: dict, about: str = "") -> bool:
    """Make `path` one file standing for `files` ({path: sha256 of its content}) as a rule's input: it
    names them with their digests (JSON), and its mtime is that of the newest of them.  Snakemake
    re-runs a rule when an input is newer than its outputs and its content differs from the one the
    rule last ran with (it records the checksums of small inputs), so this one file re-runs it exactly
    when the files themselves would: an edit of one of them changes the digests and the newest mtime.
    The content is rewritten only when it changes.  False (nothing made) when the file cannot be
    written or one of the files is missing: the caller then lists the files themselves."""
    try:
        newest = max((os.stat(f).st_mtime_ns for f in files), default=0)
        text = json.dumps({"about": about, "files": dict(sorted(files.items()))}, indent=1) + "\n"
        try:
            with open(path, encoding="utf-8") as fh:
                same = fh.read() == text
        except OSError:
            same = False
        if not same:
            os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
            tmp = temporary_path(path)
            with open(tmp, "w", encoding="utf-8") as fh:
                fh.write(text)
            os.replace(tmp, path)
        if os.stat(path).st_mtime_ns != newest:
            os.utime(path, ns=(newest, newest))
        return True
    except OSError:
        return False
