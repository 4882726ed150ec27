"""Helpers shared by the end-to-end tests: a copy of the repository, Snakemake run in it, hashes
of a results/ tree.  (Not a test module; conftest.py builds one clean copy per session.)"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

from grainbreak.core.slurm import no_cluster_env

REPO = Path(__file__).resolve().parent.parent


def repo_files(root: Path) -> list[str]:
    out = subprocess.run(["git", "-C", str(root), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                         check=True, capture_output=True).stdout
    return sorted({f.decode() for f in out.split(b"\0") if f})


def copy_repo(dest: Path) -> Path:
    """The tracked + untracked-not-ignored files of this checkout (no results/, no .snakemake/)."""
    files = repo_files(REPO)
    assert "Snakefile" in files and "config/config.yaml" in files
    for rel in files:
        src = REPO / rel
        if not src.exists() and not src.is_symlink():  # tracked but deleted in the work tree
            continue
        (dest / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(src, dest / rel, follow_symlinks=False)
    assert not (dest / "results").exists(), "results/ must not be tracked"
    return dest


def clone_build(src: Path, dest: Path) -> Path:
    """A copy of a built copy (results/ and .snakemake/ included, mtimes kept): up to date as it is."""
    shutil.copytree(src, dest, symlinks=True, dirs_exist_ok=True)
    return dest


def env_for(cwd: Path, extra=None) -> dict:
    """The environment of a process run in the copy: the copy's own src/ first on PYTHONPATH, no
    GRAINBREAK_CONFIG or GRAINBREAK_TRACE, and a private cache for the CLI's generated code.  Where
    SLURM is installed but unconfigured, SLURM_CONF names a cluster that refuses at once (the test of
    the SLURM profile sets its own)."""
    env = dict(os.environ)
    env.pop("GRAINBREAK_CONFIG", None)
    env.pop("GRAINBREAK_TRACE", None)
    env.update(no_cluster_env(str(Path(cwd) / ".cache"), env))  # grainbreak.core.slurm
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(cwd / "src"), env.get("PYTHONPATH")]))
    env["XDG_CACHE_HOME"] = str(cwd / ".cache")
    env.update(extra or {})
    return env


def snakemake(cwd: Path, *args, timeout=1800, env=None):
    """`python -m snakemake ARGS` in the copy; env: extra environment variables (e.g. GRAINBREAK_TRACE)."""
    r = subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=cwd, env=env_for(cwd, env),
                       capture_output=True, text=True, timeout=timeout)
    r.output = r.stdout + r.stderr
    return r


def tree_hashes(root: Path) -> dict[str, str]:
    """results/-relative path -> sha256 of every file under root."""
    out = {}
    for path in sorted(root.rglob("*")):
        if path.is_file():
            out[path.relative_to(root).as_posix()] = hashlib.sha256(path.read_bytes()).hexdigest()
    return out


def tree_state(root: Path) -> dict[str, tuple[str, int]]:
    """relative path -> (sha256 of the bytes, mtime_ns) for every file under root."""
    state = {}
    for path in sorted(root.rglob("*")):
        if path.is_file():
            state[str(path.relative_to(root))] = (hashlib.sha256(path.read_bytes()).hexdigest(),
                                                  path.stat().st_mtime_ns)
    return state


def bench_pipeline():
    """workflow/scripts/bench_pipeline.py as a module (a script, not part of the package)."""
    import importlib.util

    path = REPO / "workflow" / "scripts" / "bench_pipeline.py"
    spec = importlib.util.spec_from_file_location("bench_pipeline", path)
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    return bench
