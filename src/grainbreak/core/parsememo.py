"""Snakemake's parse of each rule file, memoized by content (installed by the Snakefile).

Every `snakemake` command, a no-op included, turns each rule file into Python code with
`snakemake.parser.parse` (a tokenizer and an automaton over every token: 0.17-0.20 s of CPU for the
Snakefile and its 13 included files on a slow host, in-process) before it compiles and runs it.  That parse is a function
of the file's text, the file's path (the code names it), the rule count it starts from, the shell
command that may override every `shell:` (`overwrite_shellcmd`) and the parser itself; nothing else
of the workflow enters it (`Snakefile` reads the file through the workflow's source cache, and the rule
count is passed in).  `memoize_parse()` wraps the name `snakemake.workflow` calls, so that a parse of
a local file with a key seen before returns what was stored: the code, the rule count after it, and
the line map (the parsed line -> the file's line, which Snakemake's error messages read) filled in
as the parse fills it.  Everything else of `include` (the compile, the exec, the include stack) is
Snakemake's own.

The key (grainbreak.core.memo.digest) is of: Snakemake's version, the bytes of its parser module, the
marker the parser writes into rule functions, the Python version (its tokenizer), the encoding the
file is opened with, the path, the rule count, the override, and the file's bytes.  An edit of a rule
file, another Snakemake or another Python is another key; a missing, unreadable or malformed entry is
parsed afresh (and stored, in place of the path's earlier entries: the memo holds one parse per
path); an entry is only ever written complete (grainbreak.core.memo.Memo).  A
file that is not a local file (a remote or git include) is parsed as before, never stored.  The memo
is in .snakemake/grainbreak/parse/ of the working directory, beside the workflow's other memos, never
committed or shipped.  `GRAINBREAK_PARSE_MEMO=0` turns it off.

Limits: the Snakefile itself is parsed before its first line runs, so it is parsed every time (a
few dozen lines); only `include:`d files go through the memo.  Measured in a built copy on a slow host
(2026-12-24, reference about 1.8 s), 10 alternating no-ops with and without (`GRAINBREAK_PARSE_MEMO=0`):
1.16-1.30 s (median 1.21 s) against 1.26-1.41 s (median 1.29 s), each pair faster with it.
"""

from __future__ import annotations

import hashlib
import locale
import os
import sys

from .memo import WORKFLOW_MEMO, Memo, digest

__all__ = ["ENV", "memoize_parse", "parse_key", "path_prefix"]

#: set to 0 to parse every rule file at every command, as Snakemake does by itself
ENV = "GRAINBREAK_PARSE_MEMO"
KIND = "parse"


def _parser_identity() -> str:
    """What the parser's output depends on besides its arguments: Snakemake's version, its parser
    module's bytes, the rule-function marker, the Python (tokenizer) and the default encoding."""
    import snakemake
    import snakemake.common
    import snakemake.parser

    with open(snakemake.parser.__file__, "rb") as fh:
        parser_sha = hashlib.sha256(fh.read()).hexdigest()
    return digest("snakemake-parse", snakemake.__version__, parser_sha,
                  snakemake.common.RULEFUNC_CONTEXT_MARKER, sys.version, locale.getpreferredencoding(False))


def path_prefix(path: str) -> str:
    """The first part of every key of one path (so that a new parse of it can drop the old ones)."""
    return digest("path", path)[:16]


def parse_key(identity: str, path: str, data: bytes, rulecount, overwrite_shellcmd) -> str:
    """The memo key of one parse: the path's prefix, then a digest of the parser's identity, the path,
    the rule count, the override and the file's bytes."""
    return path_prefix(path) + digest(identity, path, repr(rulecount), repr(overwrite_shellcmd), data)


def _valid(value) -> bool:
    return (isinstance(value, dict) and isinstance(value.get("code"), str)
            and isinstance(value.get("rulecount"), int) and isinstance(value.get("linemap"), dict)
            and all(isinstance(k, str) and k.isdigit() and isinstance(v, int) for k, v in value["linemap"].items()))


def memoize_parse(root: str = WORKFLOW_MEMO):
    """Wrap `snakemake.workflow.parse` (module docstring) with the memo in `root`; return the function
    that undoes it, or None when it is off (GRAINBREAK_PARSE_MEMO=0) or already installed."""
    if os.environ.get(ENV, "1") == "0":
        return None
    import snakemake.parser
    import snakemake.workflow
    from snakemake.sourcecache import LocalSourceFile

    original = snakemake.workflow.parse
    if getattr(original, "_grainbreak_memo", False):
        return None
    identity = _parser_identity()
    memo = Memo(root)

    def parse(path, workflow, linemap, overwrite_shellcmd=None, rulecount=0):
        def fresh():
            return original(path, workflow, linemap=linemap, overwrite_shellcmd=overwrite_shellcmd,
                            rulecount=rulecount)

        if type(path) is not LocalSourceFile:
            return fresh()
        name = path.get_path_or_uri(secret_free=True)
        try:
            with open(name, "rb") as fh:
                data = fh.read()
        except OSError:
            return fresh()  # Snakemake's own message for a file it cannot read
        key = parse_key(identity, name, data, rulecount, overwrite_shellcmd)
        hit = memo.get(KIND, key)
        if _valid(hit):
            snakemake.parser.Shell.overwrite_cmd = overwrite_shellcmd  # what the parse sets, as it would
            linemap.update({int(k): v for k, v in hit["linemap"].items()})
            return hit["code"], hit["rulecount"]
        code, count = fresh()
        # the memo keeps one parse per path: the one of the file as it is now
        prefix = path_prefix(name)
        try:
            for old in memo.keys(KIND):
                if old.startswith(prefix) and old != key:
                    memo.remove(KIND, old)
        except OSError:  # an unreadable memo: the old entries stay, the parse is stored as usual
            pass
        memo.put(KIND, key, {"code": code, "rulecount": count, "linemap": {str(k): v for k, v in linemap.items()}})
        return code, count

    parse._grainbreak_memo = True
    snakemake.workflow.parse = parse

    def undo():
        snakemake.workflow.parse = original

    return undo
