"""gmpy2 (environment.lock) changes no result: sympy and mpmath use it by themselves for their integer
arithmetic, and the derivation artefact, the generated numpy and mpmath modules and a 50-digit
reference come out byte for byte as without it (SYMPY_GROUND_TYPES=python, MPMATH_NOGMPY=1)."""

import json
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

#: run in a fresh interpreter (the backends are chosen at import): the backends in use, the sha256 of
#: the derivation's files, and the 50-digit breakage point of the Fig. 5 set
SCRIPT = r"""
import hashlib, json, os, sys, tempfile
import mpmath.libmp, sympy.external.gmpy
from grainbreak.config import load_config
from grainbreak.generated.loader import load_module
from grainbreak.model.parameters import resolve, resolve_choices
from grainbreak.symbolic import codegen, derivation
from grainbreak.verify.precision import reference_breakage

os.chdir(tempfile.mkdtemp())  # relative paths: the generated modules name the artefact's path
paths = {k: k for k in ("derivation.json", "derivation.tex", "closed_form.py", "closed_form_mp.py")}
derivation.save(derivation.derive(), paths["derivation.json"], paths["derivation.tex"])
codegen.generate_both(paths["derivation.json"], paths["closed_form.py"], paths["closed_form_mp.py"], key="k")
cfg = load_config(sys.argv[1])
ref = reference_breakage(resolve(cfg, "fig5"), resolve_choices(cfg), load_module(paths["closed_form_mp.py"]))
print(json.dumps({"sympy": sympy.external.gmpy.GROUND_TYPES, "mpmath": mpmath.libmp.BACKEND,
                  "sha256": {k: hashlib.sha256(open(p, "rb").read()).hexdigest() for k, p in paths.items()},
                  "reference": {k: str(getattr(ref, k)) for k in ("Delta_b", "F_b", "F_after", "theta_b")}}))
"""


def _run(**env):
    base = {k: v for k, v in os.environ.items() if k not in ("SYMPY_GROUND_TYPES", "MPMATH_NOGMPY")}
    r = subprocess.run([sys.executable, "-c", SCRIPT, str(REPO / "config" / "config.yaml")],
                       env={**base, "PYTHONPATH": str(REPO / "src"), **env}, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout)


def test_gmpy2_is_used_and_changes_no_byte_of_the_derivation_or_the_reference():
    fast = _run()
    plain = _run(SYMPY_GROUND_TYPES="python", MPMATH_NOGMPY="1")
    assert (fast["sympy"], fast["mpmath"]) == ("gmpy", "gmpy")  # environment.lock has it
    assert (plain["sympy"], plain["mpmath"]) == ("python", "python")
    assert fast["sha256"] == plain["sha256"]
    assert fast["reference"] == plain["reference"]
    assert fast["reference"]["Delta_b"] not in ("None", "")
