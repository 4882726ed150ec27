# Configuration checks that run when the workflow is parsed, i.e. before any job.
import glob
import os
import sys

from snakemake.utils import validate

# The workflow and its scripts import the grainbreak of *this* checkout (src/), whatever else is
# installed (each script puts ../../src first on sys.path, see workflow/scripts/).
sys.path.insert(0, os.path.join(workflow.basedir, "src"))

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


STUDIES = sorted((config.get("studies") or {}).keys())


def study_chunks(wildcards):
    """The chunk files of one parameter study (config studies.<name>.chunks); none for a study of
    one chunk, which the merge job evaluates itself (one job instead of two)."""
    n = config["studies"][wildcards.study].get("chunks", 1)
    if n == 1:
        return []
    return [f"results/studies/{wildcards.study}/chunks/{i}.json" for i in range(n)]


def crosscheck_settings():
    """The crosscheck section with its defaults (validated above)."""
    from grainbreak.crosscheck import check_settings

    return check_settings(config, "config")


def crosscheck_params():
    """The 14 model parameters of the crosscheck parameter set."""
    from grainbreak.params import resolve

    return resolve(config, crosscheck_settings()["parameter_set"])
