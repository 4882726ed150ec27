# Configuration checks that run when the workflow is parsed, i.e. before any job.
import sys

from snakemake.utils import validate

from grainbreak.params import ParamError, validate_config

try:
    validate_config(config, "config")
except ParamError as exc:
    sys.stderr.write(f"grainbreak: configuration error: {exc}\n")
    sys.exit(2)
validate(config, "../schemas/config.schema.yaml")

PAPER = "paper"
SRC = "src/grainbreak"
# The equations the printed closed form (Fig. 5 overlay) is built from: grainbreak.printed.USED.
PRINTED_USED = ["34", "35", "36", "37", "41", "43"]


def eq_file(eid):
    return f"{PAPER}/equations/eq{int(eid):02d}.yaml"
