"""Where the generated numerical modules come from, for the CLI and the tests.

The pipeline writes results/derivation/closed_form.py and results/paper/printed_closed_form.py.
Each records INPUTS_KEY, a hash of the files it was produced from.  `derived_module()` uses the
pipeline's file when its key matches the current sources, and otherwise (re)generates it into a
per-user cache keyed the same way -- so the CLI always runs the derivation's own code, never a
second hand-typed formula, and never a stale one.
"""

from __future__ import annotations

import hashlib
import os

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
DERIVATION_SOURCES = ("geometry", "contact", "derivation", "codegen", "symbols", "parsing")
PRINTED_SOURCES = ("printed", "transcription", "yamlio", "derivation", "codegen", "symbols", "parsing")


def inputs_key(paths) -> str:
    h = hashlib.sha256()
    for path in paths:
        h.update(os.path.basename(path).encode())
        with open(path, "rb") as fh:
            h.update(fh.read())
    return h.hexdigest()[:20]


def derivation_inputs():
    return [os.path.join(HERE, f"{m}.py") for m in DERIVATION_SOURCES]


def printed_inputs(paper_dir):
    from .printed import USED
    from .transcription import equation_path

    return ([os.path.join(HERE, f"{m}.py") for m in PRINTED_SOURCES]
            + [os.path.join(paper_dir, "symbols.yaml")] + [equation_path(e, paper_dir) for e in USED])


def cache_dir() -> str:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "grainbreak")


def _key_of(py_path):
    try:
        with open(py_path) as fh:
            for line in fh:
                if line.startswith("INPUTS_KEY = "):
                    return line.split("=", 1)[1].split("#")[0].strip().strip("'\"")
    except OSError:
        return None
    return None


def _get(kind, key, candidates, build):
    from .codegen import load_module

    for path in candidates:
        if path and os.path.exists(path) and _key_of(path) == key:
            return load_module(path, f"grainbreak_{kind}_{key}")
    target = os.path.join(cache_dir(), key)
    py = os.path.join(target, f"{kind}.py")
    if _key_of(py) != key:
        os.makedirs(target, exist_ok=True)
        tmp = os.path.join(target, f".{kind}.{os.getpid()}")
        build(tmp + ".json", tmp + ".tex", tmp + ".py", key)
        for ext in ("json", "tex", "py"):
            os.replace(f"{tmp}.{ext}", os.path.join(target, f"{kind}.{ext}"))
    return load_module(py, f"grainbreak_{kind}_{key}")


def derived_module(results_dir="results"):
    def build(js, tex, py, key):
        from . import codegen, derivation

        derivation.save(derivation.derive(), js, tex)
        codegen.generate(js, py, key=key)

    key = inputs_key(derivation_inputs())
    return _get("closed_form", key, [os.path.join(results_dir, "derivation", "closed_form.py")], build)


def printed_module(paper_dir=None, results_dir="results"):
    from .transcription import PAPER_DIR

    paper_dir = paper_dir or PAPER_DIR

    def build(js, tex, py, key):
        from . import codegen, derivation, printed

        derivation.save(printed.build(paper_dir), js, tex)
        codegen.generate(js, py, key=key)

    try:
        key = inputs_key(printed_inputs(paper_dir))
    except FileNotFoundError as exc:
        from .transcription import TranscriptionError

        raise TranscriptionError(f"{os.path.relpath(exc.filename)}: file not found (the printed closed forms "
                                 "read paper/symbols.yaml and the equation files of (34)-(37), (41), (43))") from None
    return _get("printed_closed_form", key, [os.path.join(results_dir, "paper", "printed_closed_form.py")], build)
