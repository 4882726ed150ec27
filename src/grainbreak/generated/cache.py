"""The one cache of generated numerical modules: where the closed-form code comes from, for the
CLI, the tests and the jobs.

The pipeline writes results/derivation/closed_form.py (numpy), results/derivation/closed_form_mp.py
(mpmath) and results/paper/printed_closed_form.py.  Each records INPUTS_KEY, a hash of the sources it
was produced from: the files of the import closure of the code that made it
(grainbreak.core.imports) and, for the printed forms, the transcription files they read.
`derived_module()`, `mp_module()` and `printed_module()` use the pipeline's file when its key matches
the current sources, and otherwise (re)generate it into a per-user cache keyed the same way -- so the
CLI always runs the derivation's own code, never a hand-typed formula, and never a stale one.
`load_module(path)` imports a given generated file (a job's input) once per process.
"""

from __future__ import annotations

import os

from ..core.errors import TranscriptionError
from ..core.paths import PAPER_DIR, cache_dir
from ..paper.files import PRINTED_USED
from .keys import derivation_inputs, inputs_key, printed_inputs
from .loader import key_of, load_module

__all__ = ["derived_module", "derivation_json", "mp_module", "printed_module"]


def _get(kind, key, candidates, build):
    for path in candidates:
        if path and os.path.exists(path) and key_of(path) == key:
            return load_module(path)
    target = os.path.join(cache_dir(), key)
    py = os.path.join(target, f"{kind}.py")
    if key_of(py) != key:
        os.makedirs(target, exist_ok=True)
        tmp = os.path.join(target, f".{kind}.{os.getpid()}")
        build(tmp + ".json", tmp + ".tex", tmp + ".py", key)
        for ext in ("json", "tex", "py"):
            if os.path.exists(f"{tmp}.{ext}"):
                os.replace(f"{tmp}.{ext}", os.path.join(target, f"{kind}.{ext}"))
    return load_module(py)


def _derive(js, tex, py, key):
    from ..symbolic import codegen, derivation

    derivation.save(derivation.derive(), js, tex)
    codegen.generate(js, py, key=key)


def derived_module(results_dir="results"):
    """The numpy functions of the derivation (results/derivation/closed_form.py if current)."""
    key = inputs_key(derivation_inputs())
    return _get("closed_form", key, [os.path.join(results_dir, "derivation", "closed_form.py")], _derive)


def derivation_json(results_dir="results"):
    """The derivation artefact (JSON) of the current sources: the pipeline's
    results/derivation/derivation.json if its closed_form.py is current, else the one regenerated
    into the per-user cache with derived_module()."""
    key = inputs_key(derivation_inputs())
    pipeline = os.path.join(results_dir, "derivation", "derivation.json")
    if key_of(os.path.join(results_dir, "derivation", "closed_form.py")) == key and os.path.exists(pipeline):
        return pipeline
    derived_module(results_dir)  # (re)generates the artefact into the cache if it is not there
    return os.path.join(cache_dir(), key, "closed_form.json")


def mp_module(results_dir="results"):
    """The mpmath functions of the derivation (results/derivation/closed_form_mp.py if current),
    generated from the same derivation artefact as derived_module()'s."""
    key = inputs_key(derivation_inputs())

    def build(js, tex, py, key):
        from ..symbolic import codegen

        derived_module(results_dir)
        pipeline = os.path.join(results_dir, "derivation")
        src = (os.path.join(pipeline, "derivation.json") if key_of(os.path.join(pipeline, "closed_form.py")) == key
               else os.path.join(cache_dir(), key, "closed_form.json"))
        codegen.generate_mp(src, py, key=key)

    return _get("closed_form_mp", key, [os.path.join(results_dir, "derivation", "closed_form_mp.py")], build)


def printed_module(paper_dir=None, results_dir="results"):
    """The numpy functions of the paper's printed closed forms (34)-(37), (41), (43)."""
    paper_dir = paper_dir or PAPER_DIR

    def build(js, tex, py, key):
        from ..paper import printed  # sympy: only where the printed forms are built
        from ..symbolic import codegen, derivation

        derivation.save(printed.build(paper_dir), js, tex)
        codegen.generate(js, py, key=key)

    try:
        key = inputs_key(printed_inputs(paper_dir, PRINTED_USED))
    except FileNotFoundError as exc:
        raise TranscriptionError(f"{os.path.relpath(exc.filename)}: file not found (the printed closed forms "
                                 "read paper/symbols.yaml and the equation files of (34)-(37), (41), (43))") from None
    return _get("printed_closed_form", key, [os.path.join(results_dir, "paper", "printed_closed_form.py")], build)
