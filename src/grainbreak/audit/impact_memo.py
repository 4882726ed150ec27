"""The impact of the errata (grainbreak.audit.impact) as results/errata/impact.json holds it, memoized
in parts: what no erratum changes (the parameter entries, the model entries, the summary at the
paper's sets) under one key, and the impact of the errata of each equation under a key of its own.
Every key (`impact_keys`) hashes what its part is computed from, so that an edit that changes none of
it -- a note, an evidence text, the report's own code -- rewrites impact.json from the memo
(grainbreak.core.memo) without loading sympy or solving the model again, and an edit of one
equation's items computes that equation's impact alone.  The errata report's job
(workflow/scripts/errata_report.py) calls `impact_json`; it is the impact's one reader."""

from __future__ import annotations

import json
from functools import cached_property

from ..core.jsonio import dumps
from ..core.memo import Memo, digest, file_digest
from ..generated.keys import code_files, inputs_key

__all__ = ["IMPACT_FIELDS", "IMPACT_INPUTS", "STATIC", "impact_keys", "impact_json"]

#: the fields of an entry the impact reads (which erratum, its status and correction; impact and
#: changes_figure are what it writes): its notes, evidence and forms do not enter
IMPACT_FIELDS = ("id", "item", "status", "corrected", "changes_figure", "impact")
#: the files it reads besides checks.json (names of the job's inputs): paper/'s parameters and symbols,
#: the generated modules (derived and printed), the entries of rule model_entries
IMPACT_INPUTS = ("parameters", "symbols", "derived", "printed", "model")
#: the memo's kinds: the part no erratum changes, and the errata of one equation
STATIC, EQUATION = "impact", "impact_equation"


def _by_equation(entries) -> dict:
    """{equation id: its entries, in order}, in the order the ids first appear."""
    out = {}
    for e in entries:
        out.setdefault(str(e.get("id")), []).append(e)
    return out


def impact_keys(entries, files: dict, config: str) -> dict:
    """The keys: {STATIC: key of the part no erratum changes, equation id: key of the impact of its errata}.
    Each hashes the bytes of the input files `files` ({name: path}, IMPACT_INPUTS) and of every source
    file of this module's import closure (the impact's code, the lazy imports included; inputs_key: base
    names and bytes) and the job's config (its params string); an equation's key also the
    IMPACT_FIELDS of its entries, in order (an erratum's impact reads nothing else of the entries:
    grainbreak.audit.impact.attach).  Nothing in them depends on where the checkout is."""
    base = digest("impact", config, inputs_key(code_files([__name__])),
                  *[f"{k}:{file_digest(files[k])}" for k in sorted(files)])
    keys = {STATIC: digest(base, STATIC)}
    for eq, es in _by_equation(entries).items():
        fields = [{k: e.get(k) for k in IMPACT_FIELDS} for e in es]
        keys[eq] = digest(base, EQUATION, eq, json.dumps(fields, sort_keys=True, default=str))
    return keys


def impact_json(checks: dict, inputs, cfg: dict, config: str, memo: Memo | None) -> dict:
    """impact.json's content for checks.json `checks`: the impact of every erratum, the Sec. 4
    parameter entries and the model entries after them, the summary at the paper's sets.  inputs: the
    job's named input files (IMPACT_INPUTS); cfg: the job's config and `config` its params string.
    JSON types, keys sorted (as impact.json holds it); each part from the memo when its key is there
    (memo None: all computed); the memo keeps the current keys only."""
    keys = impact_keys(checks["entries"], {k: getattr(inputs, k) for k in IMPACT_INPUTS}, config)
    ctx = _Inputs(inputs, cfg)
    static = memo.get(STATIC, keys[STATIC]) if memo is not None else None
    if static is None:
        static = _json(ctx.static())
        if memo is not None:
            memo.put(STATIC, keys[STATIC], static)
    impact, changes = {}, {}
    for eq, entries in _by_equation(checks["entries"]).items():
        part = memo.get(EQUATION, keys[eq]) if memo is not None else None
        if part is None:
            part = _json(ctx.errata(entries))
            if memo is not None:
                memo.put(EQUATION, keys[eq], part)
        impact.update(part["impact"])
        changes.update(part["changes_figure"])
    if memo is not None:
        memo.keep_only(STATIC, {keys[STATIC]})
        memo.keep_only(EQUATION, {v for k, v in keys.items() if k != STATIC})
    return _json({"impact": impact, "changes_figure": changes, **static})


def _json(value):
    """As the file and the memo hold it (JSON types, sorted keys)."""
    return json.loads(dumps(value))


class _Inputs:
    """The job's inputs, read once a part is computed, a generated module only once that part looks at
    it: sympy and the solver are imported in grainbreak.audit.impact where a part needs them."""

    def __init__(self, inputs, cfg):
        self.inputs, self.cfg = inputs, cfg

    @cached_property
    def paper_dir(self):
        import os

        return os.path.dirname(os.path.abspath(self.inputs.parameters))

    @cached_property
    def printed_params(self):
        from ..paper.files import load_parameters

        return load_parameters(self.paper_dir)

    @cached_property
    def symbol_names(self):
        from ..paper.files import load_symbols

        return load_symbols(self.paper_dir)

    @cached_property
    def choices(self):
        from ..model.parameters import resolve_choices

        return resolve_choices(self.cfg)

    def module(self, name):
        from ..generated.loader import load_module

        return _Lazy(lambda: load_module(getattr(self.inputs, name)))

    def static(self):
        """The parameter entries (with their impact) and the model entries, the summary."""
        from .impact import attach, summary
        from .parameters import parameter_entries

        derived, printed = self.module("derived"), self.module("printed")
        extra = parameter_entries(self.printed_params, self.cfg)
        attach(extra, derived, printed, self.cfg, self.choices, self.printed_params, self.symbol_names)
        with open(self.inputs.model, encoding="utf-8") as fh:
            model = json.load(fh)["entries"]
        return {"extra_entries": [e.to_dict() for e in extra] + model,
                "summary": summary(derived, printed, self.cfg, self.choices)}

    def errata(self, entries):
        """{"impact": {id/item: impact}, "changes_figure": {id/item: figures}} of the errata among
        `entries` (one equation's, as checks.json holds them)."""
        from .entry import Entry
        from .impact import attach

        es = [Entry(**e) for e in entries]
        attach(es, self.module("derived"), self.module("printed"), self.cfg, self.choices, self.printed_params,
               self.symbol_names)
        return {"impact": {f"{e.id}/{e.item}": e.impact for e in es if e.impact},
                "changes_figure": {f"{e.id}/{e.item}": e.changes_figure for e in es if e.changes_figure}}


class _Lazy:
    """A generated module, loaded at the first look at one of its attributes."""

    def __init__(self, load):
        self._load, self._module = load, None

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        if self._module is None:
            self._module = self._load()
        return getattr(self._module, name)

