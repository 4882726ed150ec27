"""Structure metrics of the grainbreak package, read from the source (AST; nothing is imported).

    python tools/package_metrics.py [--json] [SRC]      (SRC defaults to src/grainbreak)

Counts: modules, the largest module (lines), import cycles among grainbreak modules (strongly
connected components of the import graph, function-level imports included), private names
(`_x`) of one module used in another, and function-level imports (an `import` inside a def or a
class body, of any package).
"""

from __future__ import annotations

import argparse
import ast
import json
import sys
from pathlib import Path


def modules(src: Path) -> dict[str, Path]:
    pkg = src.name
    out = {}
    for path in sorted(src.rglob("*.py")):
        rel = path.relative_to(src.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    assert pkg in out, f"{src}: no __init__.py"
    return out


def _resolve(mod: str, is_pkg: bool, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    base = mod.split(".") if is_pkg else mod.split(".")[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def imports(mods: dict[str, Path]):
    """(edges {module: {imported grainbreak modules}}, private uses, function-level imports as
    (where, internal?))."""
    edges, private, local = {}, [], []
    src_pkg = min(mods, key=len)
    for mod, path in mods.items():
        tree = ast.parse(path.read_text(), str(path))
        is_pkg = path.name == "__init__.py"
        targets = set()
        aliases = {}

        def visit(node, depth):
            for child in ast.iter_child_nodes(node):
                d = depth + isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef, ast.Lambda))
                if isinstance(child, (ast.Import, ast.ImportFrom)):
                    if depth:
                        internal = isinstance(child, ast.ImportFrom) and (child.level or (child.module or "").startswith(
                            src_pkg)) or isinstance(child, ast.Import) and any(a.name.startswith(src_pkg) for a in child.names)
                        local.append((f"{mod}:{child.lineno}", internal))
                    if isinstance(child, ast.Import):
                        for a in child.names:
                            if a.name in mods:
                                targets.add(a.name)
                                aliases[a.asname or a.name] = a.name
                    else:
                        base = _resolve(mod, is_pkg, child)
                        for a in child.names:
                            full = f"{base}.{a.name}"
                            if full in mods:
                                targets.add(full)
                                aliases[a.asname or a.name] = full
                            elif base in mods:
                                targets.add(base)
                                if a.name.startswith("_") and not a.name.startswith("__"):
                                    private.append(f"{mod}:{child.lineno}: from {base} import {a.name}")
                visit(child, d)

        visit(tree, 0)
        for node in ast.walk(tree):  # module._private attribute access
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                    and node.value.id in aliases and node.attr.startswith("_") and not node.attr.startswith("__")):
                private.append(f"{mod}:{node.lineno}: {aliases[node.value.id]}.{node.attr}")
        targets.discard(mod)
        edges[mod] = targets
    return edges, private, local


def cycles(edges) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def strong(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(edges):
        if v not in index:
            strong(v)
    return out


def metrics(src: Path) -> dict:
    mods = modules(src)
    edges, private, local = imports(mods)
    sizes = {m: len(p.read_text().splitlines()) for m, p in mods.items()}
    big = max(sizes, key=sizes.get)
    cyc = cycles(edges)
    return {"modules": len(mods), "largest_module": big, "largest_module_lines": sizes[big],
            "modules_over_400_lines": sorted(m for m, n in sizes.items() if n > 400),
            "import_cycles": len(cyc), "cycles": cyc, "private_cross_imports": len(private),
            "private_uses": private, "function_level_imports": len(local),
            "function_level_imports_internal": sum(1 for _, internal in local if internal),
            "function_level_internal": [w for w, internal in local if internal]}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("src", nargs="?", default=str(Path(__file__).resolve().parents[1] / "src" / "grainbreak"))
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    m = metrics(Path(a.src))
    if a.json:
        print(json.dumps(m, indent=1))
        return 0
    for k in ("modules", "largest_module", "largest_module_lines", "modules_over_400_lines", "import_cycles",
              "private_cross_imports", "function_level_imports", "function_level_imports_internal"):
        print(f"{k}: {m[k]}")
    for c in m["cycles"]:
        print("cycle:", " -> ".join(c))
    for p in m["private_uses"]:
        print("private:", p)
    for w in m["function_level_internal"]:
        print("function-level import of grainbreak:", w)
    return 0


if __name__ == "__main__":
    sys.exit(main())
