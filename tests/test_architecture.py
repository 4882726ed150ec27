"""The package's structure (issue #12): layers as an import-linter contract that can go red, no import
cycles, no private name used outside its module, no module over 400 lines, one exception base, one
module map, the config declared once, code inputs and config params derived, not typed."""

from __future__ import annotations

import ast
import importlib
import inspect
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parent.parent
SRC = REPO / "src" / "grainbreak"
sys.path.insert(0, str(REPO / "tools"))
import package_metrics  # noqa: E402


def lint_imports(cwd: Path, src: Path):
    env = {**os.environ, "PYTHONPATH": str(src)}
    exe = Path(sys.executable).with_name("lint-imports")
    return subprocess.run([str(exe), "--no-cache"], cwd=cwd, env=env, capture_output=True, text=True, timeout=300)


def test_import_contracts_are_kept():
    r = lint_imports(REPO, REPO / "src")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "0 broken" in r.stdout and "KEPT" in r.stdout


@pytest.mark.parametrize("module, line", [
    ("model/geometry.py", "from ..solve import closedform  # an upward import"),
    ("solve/criteria.py", "import sympy  # the numbers' layer must not need sympy"),
    ("paper/units.py", "from ..solve import criteria  # paper and solve are independent"),
])
def test_the_contract_goes_red_on_a_forbidden_import(tmp_path, module, line):
    """The contract is not a formality: a copy of the package with one forbidden import fails it."""
    shutil.copytree(REPO / "src", tmp_path / "src")
    shutil.copy(REPO / "pyproject.toml", tmp_path / "pyproject.toml")
    path = tmp_path / "src" / "grainbreak" / module
    text = path.read_text()
    anchor = "from __future__ import annotations\n"
    assert anchor in text
    path.write_text(text.replace(anchor, anchor + "\n" + line + "\n", 1))
    r = lint_imports(tmp_path, tmp_path / "src")
    assert r.returncode != 0 and "BROKEN" in r.stdout, r.stdout


def test_no_cycles_no_private_cross_imports_no_module_over_400_lines():
    m = package_metrics.metrics(SRC)
    assert m["import_cycles"] == 0, m["cycles"]
    assert m["private_cross_imports"] == 0, m["private_uses"]
    assert m["modules_over_400_lines"] == [], m["modules_over_400_lines"]


def test_the_metrics_see_a_cycle_and_a_private_use(tmp_path):
    """The counter itself can fail: plant a cycle and a private cross-import in a copy."""
    shutil.copytree(SRC, tmp_path / "grainbreak")
    geo = tmp_path / "grainbreak" / "model" / "geometry.py"
    geo.write_text(geo.read_text() + "\n\ndef _late():\n    from .parameters import _ALL  # noqa\n")
    par = tmp_path / "grainbreak" / "model" / "parameters.py"
    par.write_text(par.read_text() + "\nfrom . import geometry  # noqa\n")
    cho = tmp_path / "grainbreak" / "model" / "choices.py"
    cho.write_text(cho.read_text() + "\nfrom .geometry import CONTACTS  # noqa\n")
    geo.write_text(geo.read_text() + "\nfrom .choices import CHOICES  # noqa\n")
    m = package_metrics.metrics(tmp_path / "grainbreak")
    assert m["import_cycles"] >= 1 and m["private_cross_imports"] >= 1


# --- every fact once -------------------------------------------------------------------------------

PAPER_NUMBERS = [r"5\.25e\+?0?4", r"52500\b", r"5\.25e\+?0?5", r"525000\b", r"0\.7756", r"\b3\.58\b",
                 r"1\.14e-0?3", r"0\.00114\b", r"0\.00585", r"5\.85e-0?3"]
SET_NAMES = ["fig6_alpha1.5", "fig6_alpha3", "fig7_beta0.6", "fig7_beta2"]


def _sources():
    return sorted(p for p in SRC.rglob("*.py"))


def test_the_papers_numbers_and_sets_are_not_typed_in_src():
    """They live in config/config.yaml (and paper/parameters.yaml) only; src/ holds no generated code."""
    hits = []
    for path in _sources():
        text = path.read_text()
        for pat in PAPER_NUMBERS:
            hits += [f"{path.relative_to(REPO)}: {m.group(0)}" for m in re.finditer(pat, text)]
        hits += [f"{path.relative_to(REPO)}: {n}" for n in SET_NAMES if n in text]
    assert hits == []


def test_the_grep_would_find_a_typed_number(tmp_path):
    planted = "C_S = 0.7756\n"
    assert any(re.search(p, planted) for p in PAPER_NUMBERS)


def test_config_schema_file_is_generated_from_the_typed_models():
    from grainbreak.config.schema import json_schema
    from grainbreak.core.paths import SCHEMA_FILE

    on_disk = yaml.safe_load(open(SCHEMA_FILE))
    assert on_disk == yaml.safe_load(yaml.safe_dump(json_schema(), sort_keys=False)), \
        "workflow/schemas/config.schema.yaml is stale: python -m grainbreak.config.schema --write"


def test_the_config_passes_its_json_schema_too():
    """The generated JSON schema and the typed models agree on the real config."""
    import jsonschema

    from grainbreak.core.paths import CONFIG_FILE, SCHEMA_FILE

    jsonschema.validate(yaml.safe_load(open(CONFIG_FILE)), yaml.safe_load(open(SCHEMA_FILE)))


def test_one_exception_base():
    from grainbreak.core.errors import GrainbreakError

    found = []
    for path in _sources():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ClassDef) and any(
                    getattr(b, "id", getattr(b, "attr", "")).endswith(("Error", "Exception", "Unavailable"))
                    for b in node.bases):
                mod = ".".join(path.relative_to(REPO / "src").with_suffix("").parts)
                found.append(getattr(importlib.import_module(mod), node.name))
    assert found and all(issubclass(c, GrainbreakError) for c in found), [c for c in found
                                                                          if not issubclass(c, GrainbreakError)]


def test_one_module_map():
    """src/grainbreak/__init__.py names every subpackage and module; README and the glossary point to it."""
    import grainbreak

    doc = grainbreak.__doc__
    for pkg in sorted(p for p in SRC.iterdir() if (p / "__init__.py").exists()):
        assert re.search(rf"^\s+{pkg.name}\s", doc, re.M), pkg.name
        for mod in pkg.rglob("*.py"):
            if mod.name in ("__init__.py", "__main__.py"):
                continue
            assert re.search(rf"\b{mod.stem}\b", doc), f"{pkg.name}.{mod.stem} missing from the map"
    for doc_file in ("README.md", "docs/glossary.md"):
        assert "src/grainbreak/__init__.py" in (REPO / doc_file).read_text(), doc_file


def test_every_public_api_resolves():
    """Each subpackage's __all__ (lazy re-exports) names objects that exist; every module has __all__."""
    for init in sorted(SRC.rglob("__init__.py")):
        name = ".".join(init.parent.relative_to(REPO / "src").parts)
        pkg = importlib.import_module(name)
        for attr in getattr(pkg, "__all__", []):
            assert getattr(pkg, attr) is not None, (name, attr)
    for path in _sources():
        if path.name in ("__init__.py", "__main__.py"):
            continue
        tree = ast.parse(path.read_text())
        assert any(isinstance(n, ast.Assign) and any(getattr(t, "id", "") == "__all__" for t in n.targets)
                   for n in tree.body), path


# --- dependencies derived ---------------------------------------------------------------------------

def _declared_distributions():
    import tomllib

    from packaging.requirements import Requirement

    project = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
    reqs = project["dependencies"] + [r for extra in project.get("optional-dependencies", {}).values() for r in extra]
    return {Requirement(r).name.lower().replace("_", "-") for r in reqs}


def _imported_top_level(root):
    """The top-level names of every import statement in the package's sources (any block, any depth)."""
    names = set()
    for path in root.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names.add(node.module.split(".")[0])
    return names


def test_every_library_the_package_imports_is_declared_in_pyproject():
    """pyproject's dependencies (and extras) name the distribution of every third-party module that
    src/grainbreak imports: pydantic came only through Snakemake's own requirements until Snakemake was
    pinned to a version without them."""
    from importlib.metadata import packages_distributions

    dists = packages_distributions()
    declared = _declared_distributions()
    third_party = {n for n in _imported_top_level(REPO / "src" / "grainbreak")
                   if n in dists and n not in sys.stdlib_module_names and n != "grainbreak"}
    assert third_party >= {"numpy", "sympy", "pydantic", "snakemake"}  # the scan sees them
    missing = {n: dists[n] for n in third_party
               if not {d.lower().replace("_", "-") for d in dists[n]} & declared}
    assert not missing, missing


def test_the_dependency_scan_sees_an_undeclared_import(tmp_path):
    (tmp_path / "m.py").write_text("def f():\n    import tabulate\n")
    assert "tabulate" in _imported_top_level(tmp_path)
    assert "tabulate" not in _declared_distributions()


def test_no_rule_lists_source_files_by_hand():
    for smk in (REPO / "workflow" / "rules").glob("*.smk"):
        text = smk.read_text()
        assert "src/grainbreak" not in text and "{SRC}" not in text, smk.name


#: the scripts of workflow/scripts/ that no rule runs: the pipeline benchmark and its no-op timer
NOT_RULE_SCRIPTS = {"bench_pipeline.py", "snakemake_phases.py"}


def test_scripts_read_the_config_only_through_their_params():
    used = {m for smk in (REPO / "workflow" / "rules").glob("*.smk")
            for m in re.findall(r'"\.\./scripts/(\w+\.py)"', smk.read_text())}
    scripts = {p.name for p in (REPO / "workflow" / "scripts").glob("*.py")}
    assert scripts - used == NOT_RULE_SCRIPTS  # every other script is a rule's
    for name in sorted(used):
        script = REPO / "workflow" / "scripts" / name
        text = script.read_text()
        assert "snakemake.config" not in text, script.name
        assert "start(snakemake)" in text, script.name


def test_code_inputs_follow_every_import():
    """The helper follows module-level, function-level and lazy package imports."""
    from grainbreak.core.imports import imports_of

    mods = imports_of(str(REPO / "workflow" / "scripts" / "fig5_data.py"))
    assert "grainbreak.outputs.figdata" in mods and "grainbreak.solve.closedform" in mods
    assert "grainbreak.solve.criteria" in mods  # indirect
    assert "grainbreak" in mods and "grainbreak.solve" in mods  # the package __init__s Python runs
    assert "grainbreak.symbolic.derivation" not in mods  # and nothing it does not import


def test_code_inputs_find_imports_in_every_kind_of_block(tmp_path):
    """Imports nested in if/try/except/finally/with/for/while/match/function/class bodies all count
    (the helper visits statements only, not expressions); a string that mentions an import does not."""
    from grainbreak.core.imports import imports_of

    pkg = tmp_path / "grainbreak"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    names = [f"m{i}" for i in range(12)]
    for n in names + ["never"]:
        (pkg / f"{n}.py").write_text("")
    (tmp_path / "script.py").write_text("""\
import grainbreak.m0
if x:
    import grainbreak.m1
else:
    from grainbreak import m2
try:
    from grainbreak.m3 import y
except ImportError:
    import grainbreak.m4
finally:
    import grainbreak.m5
with open(f) as fh:
    import grainbreak.m6
for i in r:
    import grainbreak.m7
while c:
    import grainbreak.m8
match v:
    case 1:
        import grainbreak.m9
def f():
    import grainbreak.m10
class K:
    def g(self):
        from grainbreak import m11
s = "import grainbreak.never"
""")
    mods = imports_of(str(tmp_path / "script.py"), src=str(tmp_path))
    assert mods == sorted(["grainbreak"] + [f"grainbreak.{n}" for n in names]), mods


def test_import_statements_are_exactly_those_of_the_syntax_tree_in_every_source_file():
    """The code inputs read each import statement on its own, not the whole module
    (grainbreak.core.imports.import_statements): for every source file of src/ and workflow/scripts/
    that finds exactly the import statements the module's full syntax tree has."""
    import ast

    from grainbreak.core.imports import import_statements

    files = sorted((REPO / "src").rglob("*.py")) + sorted((REPO / "workflow" / "scripts").glob("*.py"))
    assert len(files) > 100
    for path in files:
        text = path.read_text()
        tree = {ast.dump(n) for n in ast.walk(ast.parse(text)) if isinstance(n, (ast.Import, ast.ImportFrom))}
        assert {ast.dump(n) for n in import_statements(text)} == tree, path


def test_import_statements_of_every_form():
    """One-line blocks, `;`, parenthesized lists with comments, backslashes; not an import inside a
    string, a `from` of `raise ... from` or `yield from`."""
    import ast

    from grainbreak.core.imports import import_statements

    text = """\
import a
if x: import b
y = 1; from c import d
from e import (f,  # a comment (with a parenthesis
               g)  # )
from h import \\
    i
s = "import never1"
raise E from never2
def k():
    yield from never3
    from . import j
"""
    found = sorted((type(n).__name__, getattr(n, "module", None) or "", getattr(n, "level", 0),
                    tuple(a.name for a in n.names)) for n in import_statements(text))
    assert found == sorted([("Import", "", 0, ("a",)), ("Import", "", 0, ("b",)), ("ImportFrom", "c", 0, ("d",)),
                            ("ImportFrom", "e", 0, ("f", "g")), ("ImportFrom", "h", 0, ("i",)),
                            ("ImportFrom", "", 1, ("j",))]), found
    tree = [n for n in ast.walk(ast.parse(text)) if isinstance(n, (ast.Import, ast.ImportFrom))]
    assert len(tree) == len(found)


def test_a_code_input_file_names_the_files_with_their_digests_and_has_the_mtime_of_the_newest(tmp_path):
    """grainbreak.core.imports.stamp, one input standing for a rule's code files (common.smk, code): it
    names them with their digests (Snakemake compares the checksum of a small input with the one the
    rule last ran with), its mtime follows the newest file both ways (an edit, and an edit undone with
    its mtime restored), it is rewritten only when its content changes, and a missing file makes none
    (the rule then lists the files)."""
    import json
    import os

    from grainbreak.core.imports import stamp

    a, b = tmp_path / "a.py", tmp_path / "b.py"
    a.write_text("x")
    b.write_text("y")
    os.utime(a, ns=(10**18, 10**18))
    os.utime(b, ns=(2 * 10**18, 2 * 10**18))
    out = tmp_path / "code" / "rule.json"
    assert stamp(str(out), {str(a): "da", str(b): "db"}, "about")
    assert json.loads(out.read_text())["files"] == {str(a): "da", str(b): "db"}
    assert out.stat().st_mtime_ns == 2 * 10**18
    first = out.read_text()
    os.utime(a, ns=(3 * 10**18, 3 * 10**18))  # an edit of a
    assert stamp(str(out), {str(a): "da2", str(b): "db"}, "about")
    assert out.stat().st_mtime_ns == 3 * 10**18 and out.read_text() != first
    os.utime(a, ns=(10**18, 10**18))  # undone, its mtime restored
    assert stamp(str(out), {str(a): "da", str(b): "db"}, "about")
    assert out.stat().st_mtime_ns == 2 * 10**18 and out.read_text() == first
    inode = out.stat().st_ino
    assert stamp(str(out), {str(a): "da", str(b): "db"}, "about")
    assert out.stat().st_ino == inode  # the same content: not rewritten
    assert not stamp(str(tmp_path / "other.json"), {str(a): "da", str(tmp_path / "missing.py"): "dm"}, "about")
    assert not (tmp_path / "other.json").exists()


def test_public_objects_are_documented():
    missing = []
    for path in _sources():
        if path.name == "__main__.py":
            continue
        name = ".".join(path.relative_to(REPO / "src").with_suffix("").parts).removesuffix(".__init__")
        mod = importlib.import_module(name)
        if not (mod.__doc__ or "").strip():
            missing.append(name)
        for attr in getattr(mod, "__all__", []):
            obj = getattr(mod, attr)
            if (inspect.isfunction(obj) or inspect.isclass(obj)) and obj.__module__ == name and not obj.__doc__:
                missing.append(f"{name}.{attr}")
    assert len(missing) <= 0, missing  # a ratchet: lower it as docstrings are written


def test_the_workflow_is_snakefmt_formatted_and_lint_clean(tmp_path):
    """The Snakemake workflow template's style: `snakefmt --check` and `snakemake --lint` both pass."""
    from repo_copy import env_for

    fmt = subprocess.run([sys.executable, "-m", "snakefmt", "--check", "Snakefile", "workflow/rules/"], cwd=REPO,
                         capture_output=True, text=True)
    assert fmt.returncode == 0, fmt.stderr[-3000:]
    lint = subprocess.run([sys.executable, "-m", "snakemake", "--lint"], cwd=REPO, capture_output=True, text=True,
                          env=env_for(REPO, {"XDG_CACHE_HOME": str(tmp_path)}))
    assert lint.returncode == 0 and "good condition" in lint.stdout + lint.stderr, (lint.stdout + lint.stderr)[-3000:]
