"""grainbreak's sources compiled once, in the job server (grainbreak.core.forkserver), for every job
it forks: `CodeCache` (its docstring says why and how)."""

from __future__ import annotations

import os

__all__ = ["CodeCache"]


class CodeCache:
    """grainbreak's sources compiled once, in the server, for every job it forks.

    A job imports its grainbreak modules itself (its trace lists them against the rule's code inputs,
    so the server imports none of them), and where no ``__pycache__`` file is read -- a fresh checkout,
    PYTHONDONTWRITEBYTECODE set, as on this machine -- each job compiled each module anew: about 1.2 s
    of sampled CPU in a cold build (py-spy, 2026-12-24), for the same few hundred kilobytes of source.
    `precompile(folder)` compiles every ``.py`` file under `folder` as the import system would
    (``compile(source, path, "exec", dont_inherit=True)``, the path as importlib spells it) and keeps
    the code object with the source bytes; `install()` has importlib's SourceFileLoader return the kept
    code object for the same path and the same bytes, and compile as before for anything else (another
    file, an edited one, another optimization level).  The same source, file name and flags give the
    same code object (tests/test_jobserver.py compares each kept one with a fresh compile, byte for byte
    in marshal's form).  Nothing is written; where ``__pycache__`` files are used, importlib reads them
    first, as before.
    """

    def __init__(self):
        self.codes = {}  # path -> (source bytes, code object)
        self.hits = 0

    def precompile(self, folder):
        """Compile each .py file under `folder` that is not kept yet or has changed; the number compiled."""
        from importlib._bootstrap_external import _path_join

        n = 0
        for dirpath, dirnames, filenames in os.walk(folder):
            dirnames[:] = sorted(d for d in dirnames if d != "__pycache__")
            for name in sorted(filenames):
                if not name.endswith(".py"):
                    continue
                path = _path_join(dirpath, name)
                try:
                    with open(path, "rb") as fh:
                        data = fh.read()
                    kept = self.codes.get(path)
                    if kept is None or kept[0] != data:
                        self.codes[path] = (data, compile(data, path, "exec", dont_inherit=True))
                        n += 1
                except (OSError, SyntaxError, ValueError):  # the job that imports it compiles it (and fails)
                    self.codes.pop(path, None)
        return n

    def install(self, loader_class=None):
        """SourceFileLoader.source_to_code (or `loader_class`'s) served from the kept code objects;
        returns the function that undoes it."""
        import importlib.machinery

        cls = importlib.machinery.SourceFileLoader if loader_class is None else loader_class
        own = cls.__dict__.get("source_to_code")
        compile_ = cls.source_to_code
        cache = self

        def source_to_code(loader, data, path, *, _optimize=-1):
            kept = cache.codes.get(path) if _optimize == -1 else None
            if kept is not None and kept[0] == data:
                cache.hits += 1
                return kept[1]
            return compile_(loader, data, path, _optimize=_optimize)

        source_to_code.cache = cache  # where a fork finds its count of hits
        cls.source_to_code = source_to_code

        def undo():
            if own is None:
                del cls.source_to_code
            else:
                cls.source_to_code = own

        return undo
