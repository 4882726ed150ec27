"""tools/ab_builds.py refuses a malformed revision:venv pair with one line and exit 2, before it
clones or builds anything (the measurement itself, two cold builds a pair, is a tool run, not a test)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def test_ab_builds_refuses_a_pair_without_a_venv(tmp_path):
    for spec in ("HEAD", f"HEAD:{tmp_path / 'no-venv'}"):
        p = subprocess.run([sys.executable, str(REPO / "tools" / "ab_builds.py"), spec, spec],
                           capture_output=True, text=True, cwd=tmp_path)
        assert p.returncode == 2, p.stderr
        assert p.stdout == ""
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1 and "expected REV:VENV" in lines[0] and repr(spec) in lines[0], p.stderr
    assert not any(tmp_path.iterdir())
