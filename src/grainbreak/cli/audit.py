"""`grainbreak audit`: check printed equations against the derivation, in this process.

    grainbreak audit 35 [41 ...] [--item K1e ...] [--json]    equations of paper/ by number
    grainbreak audit --file my_eq.yaml [--json]               a transcription not in paper/ yet
    grainbreak audit [--paper DIR] [--no-cache]               every equation (of DIR)

Each entry: status, the printed form, the corrected form and the correction (as text and as edits
of the printed tree), the evidence.  The same check as the pipeline's rule check_equations
(grainbreak.audit.incremental) against the same derivation artefact: the pipeline's
results/derivation/derivation.json when it matches the current sources, otherwise the one
regenerated into the per-user cache.  Entries are cached per item (per-user cache; --no-cache
checks everything again).  A file given with --file replaces paper/'s equation of its id; the
items whose reference is built from that equation ((56) from (11), (57) from (12)) are checked
against it too.  A bad file or argument: one line, exit code 2.
"""

from __future__ import annotations

import json
import os
import sys

from ..core.errors import InputError, TranscriptionError
from ..core.paths import PAPER_DIR

__all__ = ["add_parser", "cmd_audit"]

_FIELDS = ("printed", "corrected", "correction", "evidence", "reference")


def add_parser(sub):
    """The `audit` subcommand on the subparsers `sub` (cmd_audit its function); returns its parser."""
    a = sub.add_parser("audit", help="check printed equations against the derivation (status, correction, evidence)")
    a.add_argument("ids", nargs="*", metavar="N", help="equation numbers (1-57); default: all")
    a.add_argument("--item", action="append", metavar="NAME", help="only this item (e.g. K1e); repeatable")
    a.add_argument("--file", action="append", metavar="FILE",
                   help="a transcription file (the format of paper/equations/eqNN.yaml) to check instead of "
                        "paper/'s equation of its id; repeatable")
    a.add_argument("--paper", default=None, metavar="DIR", help="the transcription folder (default: paper/)")
    a.add_argument("--no-cache", action="store_true", help="check every item again (no per-item cache)")
    a.add_argument("--json", action="store_true", help="the entries as JSON (a list)")
    a.set_defaults(func=cmd_audit)
    return a


def _ids(args, paper_dir):
    from ..paper.files import EQUATIONS

    out = []
    for text in args.ids:
        if not text.isdigit() or not 1 <= int(text) <= EQUATIONS:
            raise InputError(f"audit {text!r}: not an equation number (allowed: 1-{EQUATIONS})")
        out.append(str(int(text)))
    return out


def _files(args):
    out = []
    for path in args.file or []:
        if not os.path.isfile(path):
            raise TranscriptionError(f"--file {path}: file not found")
        out.append(os.path.abspath(path))
    return out


def _check_items(paper_dir, extra, items, ids):
    from ..audit.incremental import light_equations

    if not items:
        return
    eqs, _ = light_equations(paper_dir, extra)
    if extra:
        ids = sorted(set(ids) | {e.id for p in extra for e in eqs.values() if e.path == p})
    known = {n for eid, eq in eqs.items() if not ids or eid in ids for n in eq.items}
    unknown = sorted(set(items) - known)
    if unknown:
        raise InputError(f"--item {unknown[0]}: no such item in the equations checked (allowed: "
                         f"{' '.join(sorted(known))})")


def cmd_audit(args):
    """`grainbreak audit` (module docstring): the entries as text (the counts on stderr) or as JSON; exit code 0."""
    from ..audit.incremental import audit
    from ..core.memo import Memo
    from ..core.paths import cache_dir
    from ..generated.cache import derivation_json

    paper_dir = args.paper or (PAPER_DIR if not os.path.isdir("paper") else "paper")
    if not os.path.isdir(os.path.join(paper_dir, "equations")):
        raise InputError(f"--paper {paper_dir}: not a transcription folder (no equations/ inside)")
    ids = _ids(args, paper_dir)
    extra = _files(args)
    _check_items(paper_dir, extra, args.item, ids)
    memo = None if args.no_cache else Memo(os.path.join(cache_dir(), "memo"))
    result = audit(paper_dir, derivation_json(), memo, ids=ids or None, items=args.item, extra=extra,
                   conventions=False)
    entries = result.entries
    if args.json:
        json.dump(entries, sys.stdout, indent=1, sort_keys=True)
        sys.stdout.write("\n")
        return 0
    for e in entries:
        print(f"({e['id']}) {e['item']}: {e['status']}")
        for k in _FIELDS:
            if e.get(k):
                print(f"  {k:<10} {e[k]}")
        if e.get("edits"):
            print(f"  {'edits':<10} {json.dumps(e['edits'])}")
    print(f"{len(entries)} item(s): {len(result.checked)} checked, {result.cached} from the cache, "
          f"{result.seconds:.2f} s", file=sys.stderr)
    return 0
