"""The one writer of reproducible JSON and CSV bytes.

JSON: sorted keys, indent 1, a final newline; CSV: the header from the first row, floats as
`%.17g` (round-trip exact).  Written to a temporary file next to the target and moved into place,
so that an interrupted job never leaves a half-written file that looks finished.  A job killed
while it writes (SIGKILL: no handler runs) can leave that temporary file behind, next to the output;
`leftover_temporaries(path)` finds such files of an output, and each job removes those of its own
outputs when it starts again (grainbreak.core.jobs.start).
"""

from __future__ import annotations

import csv
import json
import os

__all__ = ["dumps", "write_json", "write_csv", "write_text", "temporary_path", "leftover_temporaries"]


def dumps(obj, default=None) -> str:
    """obj as reproducible JSON text: sorted keys, indent 1, a final newline (default: as for json.dumps)."""
    return json.dumps(obj, indent=1, sort_keys=True, default=default) + "\n"


def temporary_path(path) -> str:
    """Where write_text writes `path` first: next to it, named by the writing process (PATH.PID.tmp)."""
    return f"{os.fspath(path)}.{os.getpid()}.tmp"


def leftover_temporaries(path) -> list[str]:
    """The temporary files of `path` (temporary_path's names, of any process) that are on disk: what a
    writer killed between writing and moving into place left behind."""
    path = os.fspath(path)
    folder, prefix = os.path.dirname(path) or ".", os.path.basename(path) + "."
    try:
        names = os.listdir(folder)
    except OSError:
        return []
    return sorted(os.path.join(folder, n) for n in names
                  if n.startswith(prefix) and n.endswith(".tmp") and n[len(prefix):-len(".tmp")].isdigit())


def write_text(path, text: str) -> None:
    """Write text to path atomically: to a temporary file next to it, then moved into place (newlines as given)."""
    path = os.fspath(path)
    tmp = temporary_path(path)
    with open(tmp, "w", newline="") as fh:
        fh.write(text)
    os.replace(tmp, path)


def write_json(path, obj, default=None) -> None:
    """Write obj to path as dumps() gives it, atomically (write_text)."""
    write_text(path, dumps(obj, default))


def write_csv(path, rows, fields=None, float_format="{:.17g}") -> None:
    """rows: a list of dicts; fields: the column order (default: the first row's keys)."""
    import io

    fields = list(fields or (rows[0] if rows else []))
    buf = io.StringIO(newline="")
    w = csv.DictWriter(buf, fieldnames=fields)
    w.writeheader()
    for r in rows:
        w.writerow({k: (float_format.format(v) if isinstance(v, float) and float_format else v) for k, v in r.items()})
    write_text(path, buf.getvalue())
