"""A content-addressed memo: results of deterministic work stored under the hash of everything they
are computed from, so that the same inputs never pay twice.

The workflow keeps the checks it runs every time it is parsed here (the validated configuration,
each rule's code inputs; workflow/rules/common.smk) and the equation audit its per-item entries
(grainbreak.audit.incremental).  A key is a sha256 over named parts (file contents, strings); a
value is JSON.  The store lives outside results/ and outside git (.snakemake/grainbreak/ of the
checkout, or the per-user cache): never committed, never shipped, safe to delete at any time --
a missing or unreadable entry is recomputed, a store that cannot be written is skipped.
"""

from __future__ import annotations

import hashlib
import json
import os

from .jsonio import temporary_path

__all__ = ["digest", "file_digest", "file_digests", "tree_digest", "Memo", "WORKFLOW_MEMO"]

#: the workflow's memo, relative to the directory Snakemake runs in (next to its own .snakemake state)
WORKFLOW_MEMO = os.path.join(".snakemake", "grainbreak")


def digest(*parts) -> str:
    """sha256 of the parts (str or bytes), each length-prefixed so that no two lists collide."""
    h = hashlib.sha256()
    for p in parts:
        b = p if isinstance(p, bytes) else str(p).encode()
        h.update(len(b).to_bytes(8, "little"))
        h.update(b)
    return h.hexdigest()


def file_digest(path) -> str:
    """sha256 (hex) of a file's bytes."""
    with open(path, "rb") as fh:
        return hashlib.sha256(fh.read()).hexdigest()


def file_digests(root, suffix=".py") -> dict:
    """{name relative to root: sha256 (hex)} of every file ending in `suffix` below root, in the order
    of a sorted walk."""
    out = {}
    for d, dirs, files in os.walk(root):
        dirs[:] = sorted(x for x in dirs if x != "__pycache__")
        for name in sorted(files):
            if name.endswith(suffix):
                path = os.path.join(d, name)
                out[os.path.relpath(path, root)] = file_digest(path)
    return out


def tree_digest(root, suffix=".py", digests=None) -> str:
    """sha256 of every file ending in `suffix` below root: relative names and contents, sorted
    (digests: their file_digests, if already computed)."""
    digests = file_digests(root, suffix) if digests is None else digests
    return digest(*[x for item in digests.items() for x in item])


class Memo:
    """JSON values under string keys in a directory (one file per key, written atomically)."""

    def __init__(self, root):
        self.root = root

    def _path(self, kind, key):
        return os.path.join(self.root, kind, key[:2], key + ".json")

    def get(self, kind, key):
        try:
            with open(self._path(kind, key), encoding="utf-8") as fh:
                return json.load(fh)
        except (OSError, ValueError):
            return None

    def put(self, kind, key, value) -> None:
        path = self._path(kind, key)
        try:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            tmp = temporary_path(path)
            with open(tmp, "w", encoding="utf-8") as fh:
                json.dump(value, fh, sort_keys=True)
            os.replace(tmp, path)
        except OSError:
            pass  # a read-only or full disk: the work is simply done again next time

    def keys(self, kind):
        base = os.path.join(self.root, kind)
        if not os.path.isdir(base):
            return []
        return sorted(f[:-5] for d in os.listdir(base) for f in os.listdir(os.path.join(base, d))
                      if f.endswith(".json"))

    def keep_only(self, kind, keys) -> None:
        """Drop the entries of `kind` other than `keys` (a pipeline's memo then holds the current ones)."""
        for k in self.keys(kind):
            if k not in keys:
                self.remove(kind, k)

    def remove(self, kind, key) -> None:
        try:
            os.remove(self._path(kind, key))
        except OSError:
            pass
