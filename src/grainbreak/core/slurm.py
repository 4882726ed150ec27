"""A machine with SLURM's client commands but no reachable cluster: keep every `snakemake` command fast.

Snakemake loads every installed executor plugin when it starts, and the SLURM plugin (pinned in
environment-slurm.lock, installed for the SLURM profile and the tests) runs `scontrol show config`
(timeout 10 s) while it is loaded. Where Debian's slurm-client is installed but no controller answers
(no configuration: scontrol looks for one by DNS; or the configuration of a cluster that is down -- e.g.
a CI machine after tests/test_slurm.py, or a laptop with the package), every snakemake command, a no-op
included, then takes about 9 s longer.
Pointing SLURM_CONF at a configuration whose controller refuses at once (a closed port on localhost)
removes the wait and changes nothing else: the local executor never talks to SLURM.  A cluster that
answers is left alone.  Used by the tests and by workflow/scripts/bench_pipeline.py; README, "What
happens when".
"""

from __future__ import annotations

import os
import shutil
import subprocess

__all__ = ["NO_CLUSTER_CONF", "PING_TIMEOUT_S", "unreachable", "no_cluster_env"]

#: a slurm.conf whose controller refuses at once
NO_CLUSTER_CONF = "ClusterName=none\nSlurmctldHost=localhost\nSlurmctldPort=9\nMessageTimeout=1\n"
#: how long `scontrol ping` may take before the cluster counts as unreachable
PING_TIMEOUT_S = 2.0


#: configurations found unreachable (kept: a cluster that answered may go down, but one that did not
#: answer stays so within a test session, and a ping can take PING_TIMEOUT_S)
_UNREACHABLE = set()


def _unreachable(slurm_conf) -> bool:
    if slurm_conf in _UNREACHABLE:
        return True
    if shutil.which("scontrol") is None:
        return False  # no SLURM: the plugin finds no scontrol and does not wait
    env = dict(os.environ)
    if slurm_conf is not None:
        env["SLURM_CONF"] = slurm_conf
    try:
        r = subprocess.run(["scontrol", "ping"], env=env, capture_output=True, text=True, timeout=PING_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        r = None
    if r is None or r.returncode != 0 or "UP" not in r.stdout:
        _UNREACHABLE.add(slurm_conf)
        return True
    return False


def unreachable(environ=None) -> bool:
    """scontrol is installed and no controller answers within PING_TIMEOUT_S (module docstring)."""
    environ = os.environ if environ is None else environ
    return _unreachable(environ.get("SLURM_CONF"))


def no_cluster_env(directory, environ=None) -> dict:
    """{"SLURM_CONF": path} of a refusing configuration written in `directory` where SLURM is
    installed but unreachable, else {} (a cluster that answers is left alone)."""
    if not unreachable(environ):
        return {}
    os.makedirs(directory, exist_ok=True)
    path = os.path.join(directory, "no-cluster-slurm.conf")
    with open(path, "w") as fh:
        fh.write(NO_CLUSTER_CONF)
    return {"SLURM_CONF": path}
