"""The equation audit, incrementally: every item's entry cached under the hash of what it is computed
from, so that an edit of one equation file re-checks only the items whose result can change.

The key of an item (`item_key`) hashes
  * the code that checks it: every source file of the import closure of the checking code
    (grainbreak.audit.check, grainbreak.core.imports), so that an edit of it re-checks everything;
  * the derivation artefact (results/derivation/derivation.json, its bytes) and paper/symbols.yaml
    (units, LaTeX names), so that a new derivation or symbol table re-checks everything;
  * the item as transcribed (its YAML mapping: lhs, rhs, expr, condition, free) and its equation's id;
  * the equations its reference is built from, as transcribed (grainbreak.audit.dependencies: (56)
    reads (11), (57) reads (12); every other reference comes from the derivation or the code).
Notes (an item's `note`, an equation's `transcription_notes`) do not enter the check: they are not
in the key, and a cached entry gets the current ones.  An item is checked on its own (its random points
are its own, grainbreak.audit.context), so a cached entry is the entry a full run gives.  The entries
not of one item (conventions, text) are keyed by the code and the derivation.

Only the items to check need sympy: the rest (reading the files, the keys, the cache) is light, so
that a rebuild whose items all come from the cache costs a fraction of a second.  Two of its parts are
memoized as well, under keys that include a hash of every source file of grainbreak (`_sources`), so
that an edit of any of them computes them again: the key of the checking code (`code_key`, an import
closure read from about 45 files), and the light check of each equation file (its YAML content, under
the hash of its bytes and of the symbol names: the file is checked by the grammar once, and read from
the memo while it is unchanged).  Together 0.2 of the 0.3 s that a rebuild whose items all come from
the cache took on a slow host.

The cache is a grainbreak.core.memo.Memo: the pipeline's lives in .snakemake/grainbreak/ (never in
results/, never committed), the command line's (`grainbreak audit`) in the per-user cache.
"""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, field

from ..core.imports import SRC
from ..core.memo import Memo, digest, file_digest, tree_digest
from ..generated.keys import code_files, inputs_key
from ..paper import files
from ..paper.files import load_symbols
from .dependencies import dependents, reads

__all__ = ["AUDIT_CODE", "Audit", "code_key", "item_key", "audit", "light_equations", "LAST_RUN", "CODE_KEY", "LIGHT"]

#: the modules whose import closure is the checking code (check: references, compare, correction, ...;
#: conventions, mechanics: the entries not of one item)
AUDIT_CODE = ("grainbreak.audit.check", "grainbreak.audit.conventions", "grainbreak.audit.mechanics",
              "grainbreak.audit.incremental")
#: the keys of an item's mapping that do not enter its check (copied into the cached entry)
NOTES = ("note",)
#: the memo entry naming the items the last pipeline run checked (what workflow/scripts/bench_pipeline.py lists)
LAST_RUN = "last_run"
#: the memo's kinds for the key of the checking code and for the light check of one equation file
CODE_KEY, LIGHT = "audit_code_key", "light_equation"


def _sources() -> str:
    """A hash of every source file of grainbreak (names and bytes): the part of the memo keys below that
    stands for the code."""
    return tree_digest(SRC)


def _code_memo_key(sources) -> str:
    return digest(CODE_KEY, sources)


def code_key(memo: Memo | None = None, sources: str | None = None) -> str:
    """The key of the checking code: inputs_key of the import closure of AUDIT_CODE (module docstring);
    from `memo` when it holds it for these sources (the closure is a function of them alone)."""
    if memo is None:
        return inputs_key(code_files(AUDIT_CODE))
    k = _code_memo_key(sources or _sources())
    held = memo.get(CODE_KEY, k)
    if isinstance(held, str):
        return held
    value = inputs_key(code_files(AUDIT_CODE))
    memo.put(CODE_KEY, k, value)
    return value


def _canon(obj) -> str:
    return json.dumps(obj, sort_keys=True, default=str)


def _checked(raw) -> dict:
    return {k: v for k, v in raw.items() if k not in NOTES}


def item_key(code, derivation_digest, symbols_digest, eq, item, deps) -> str:
    """The cache key of one item (module docstring); deps: {equation id: Equation} of reads(...)."""
    return digest("item", code, derivation_digest, symbols_digest, eq.id, _canon(_checked(item.raw)),
                  *[_canon([d, [_checked(it.raw) for it in deps[d].items.values()]]) for d in sorted(deps)])


@dataclass
class Audit:
    entries: list = field(default_factory=list)  # entry dicts, in the order of the pipeline's checks.json
    checked: list = field(default_factory=list)  # "id/item" of the entries computed (not from the cache)
    cached: int = 0
    seconds: float = 0.0
    equations: dict = field(default_factory=dict)  # id -> Equation (shape only, for notes and LaTeX)


def light_equations(paper_dir, extra=None, memo: Memo | None = None, sources=None, used=None):
    """Every equation file of paper/ checked without sympy (and the files of `extra`, which replace
    paper/'s equation of the same id): {id: Equation}, {id: path}.  memo: where each file's check is
    kept (module docstring; `used` collects the keys it read or wrote), None for none."""
    names = set(load_symbols(paper_dir))
    eqs, paths = {}, {}
    base = digest(LIGHT, sources or _sources(), *sorted(names)) if memo is not None else None
    for path in files.equation_paths(paper_dir) + list(extra or []):
        eq = files.check_equation(path, names) if memo is None else _light(path, names, memo, base, used)
        if eq.id in paths and path not in (extra or []):
            raise files.TranscriptionError(f"{path}: equation ({eq.id}) transcribed twice")
        eqs[eq.id], paths[eq.id] = eq, path
    return eqs, paths


def _unchecked(text, names, **kw):  # what the grammar check returns for a formula it accepts
    return None


def _light(path, names, memo, base, used):
    """files.check_equation(path, names), its YAML content kept in `memo` under the hash of the file's
    bytes (and `base`: the sources and the names); a file whose content JSON does not give back exactly
    (a date, a key that is not a string) is checked each time."""
    key = digest(base, file_digest(path))
    if used is not None:
        used.add(key)
    held = memo.get(LIGHT, key)
    if held is not None:
        return files.read_equation(path, names, _unchecked, data=held)
    data = files.read_paper_yaml(path)
    eq = files.check_equation(path, names, data)
    try:
        exact = json.loads(json.dumps(data)) == data
    except (TypeError, ValueError):
        exact = False
    if exact:
        memo.put(LIGHT, key, data)
    return eq


def audit(paper_dir, derivation_path, memo: Memo | None, ids=None, items=None, extra=None, conventions=True,
          prune=False) -> Audit:
    """The entries of the printed items (of the equations `ids`, of the item names `items`; all if
    None) and, with `conventions`, the entries that are not one item.  extra: transcription files that
    replace paper/'s equation of the same id (`grainbreak audit --file`; their dependents are checked
    too).  memo None: no cache.  prune: drop the cached entries this run did not use (the pipeline's
    cache then holds exactly the current items)."""
    t0 = time.perf_counter()
    sources = _sources() if memo is not None else None
    light_keys = set()
    light, paths = light_equations(paper_dir, extra, memo, sources, light_keys)
    if extra:
        own = {files.check_equation(p, set(load_symbols(paper_dir))).id for p in extra}
        ids = sorted(own | {k[0] for e in own for k in dependents(e)} | set(ids or ()), key=int)
    code = code_key(memo, sources)
    der_digest = file_digest(derivation_path)
    sym_digest = file_digest(os.path.join(paper_dir, "symbols.yaml"))
    wanted = []
    for eid in sorted(light, key=int):
        if ids and eid not in ids:
            continue
        for name, item in light[eid].items.items():
            if items and name not in items:
                continue
            deps = {d: light[d] for d in reads(eid, name)}
            wanted.append((eid, name, item_key(code, der_digest, sym_digest, light[eid], item, deps)))
    out = Audit(equations=light)
    found = {k: memo.get("audit", k) for _, _, k in wanted} if memo is not None else {}
    missing = [(e, n, k) for e, n, k in wanted if found.get(k) is None]
    extra_key = digest("conventions", code, der_digest)
    extra_hit = memo.get("audit", extra_key) if (memo is not None and conventions) else None
    if missing or (conventions and extra_hit is None):
        computed, extra_new = _check(paper_dir, derivation_path, paths, missing, conventions and extra_hit is None)
        for (eid, name, key), entry in zip(missing, computed):
            found[key] = entry
            out.checked.append(f"{eid}/{name}")
            if memo is not None:
                memo.put("audit", key, entry)
        if extra_new is not None:
            extra_hit = extra_new
            out.checked.append("conventions")
            if memo is not None:
                memo.put("audit", extra_key, extra_hit)
    out.entries = []
    for eid, name, key in wanted:  # the notes as they are now (not part of the check)
        raw = light[eid].items[name].raw
        out.entries.append({**found[key], "note": str(raw.get("note", "")),
                            "transcription_notes": list(light[eid].transcription_notes)})
    out.entries += list(extra_hit) if conventions else []
    out.cached = len(wanted) - len(missing)
    out.seconds = time.perf_counter() - t0
    if memo is not None and prune:
        memo.keep_only("audit", {k for _, _, k in wanted} | {extra_key})
        memo.keep_only(LIGHT, light_keys)
        memo.keep_only(CODE_KEY, {_code_memo_key(sources)})
    return out


def _check(paper_dir, derivation_path, paths, missing, conventions):
    """Check the missing items (and, if asked, the entries not of one item) with sympy: (entry dicts,
    convention entries or None).  The symbolic layer is imported here, where it is needed."""
    from ..paper.transcription import load_equation
    from ..symbolic import derivation
    from .check import check_item
    from .context import Context
    from .conventions import extra_entries
    from .mechanics import mechanics_entries

    derived = derivation.Lazy(derivation_path)
    symbols = load_symbols(paper_dir)
    need = sorted({e for e, _, _ in missing} | {d for e, n, _ in missing for d in reads(e, n)}, key=int)
    eqs = {e: load_equation(paths[e], set(symbols)) for e in need}
    ctx = Context(derived, symbols, eqs)
    entries = [json.loads(json.dumps(check_item(eqs[e], eqs[e].items[n], ctx).to_dict())) for e, n, _ in missing]
    extra = (json.loads(json.dumps([e.to_dict() for e in extra_entries(derived) + mechanics_entries(derived)]))
             if conventions else None)
    return entries, extra
