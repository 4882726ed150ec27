# Configuration checks that run when the workflow is parsed, i.e. before any job.
import glob
import os
import sys

from snakemake.utils import validate

# Jobs import the grainbreak of *this* checkout (src/), whatever else is installed.
SRC_ROOT = os.path.join(workflow.basedir, "src")
sys.path.insert(0, SRC_ROOT)
os.environ["PYTHONPATH"] = os.pathsep.join(
    p for p in (SRC_ROOT, os.environ.get("PYTHONPATH")) if p
)

from grainbreak.derivation_names import PRINTED_USED
from grainbreak.params import ParamError, validate_config

try:
    validate_config(config, "config")
except ParamError as exc:
    sys.stderr.write(f"grainbreak: configuration error: {exc}\n")
    sys.exit(2)
validate(config, "../schemas/config.schema.yaml")

PAPER = "paper"
SRC = "src/grainbreak"


def eq_file(eid):
    return f"{PAPER}/equations/eq{int(eid):02d}.yaml"
