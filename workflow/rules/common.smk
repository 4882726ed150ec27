# Configuration checks that run when the workflow is parsed, i.e. before any job.
import glob
import os
import sys

from snakemake.utils import update_config, validate

# The workflow and its scripts import the grainbreak of *this* checkout (src/), whatever else is
# installed (each script puts ../../src first on sys.path, see workflow/scripts/).
sys.path.insert(0, os.path.join(workflow.basedir, "src"))

from grainbreak.derivation_names import PRINTED_USED
from grainbreak.params import ParamError, validate_config
from grainbreak.transcription import TranscriptionError, validate_paper
from grainbreak.yamlio import read_yaml


def refuse(kind, message):
    """One line on stderr, exit code 2, before any job (and before the DAG is built)."""
    sys.stderr.write(f"grainbreak: {kind} error: {message}\n")
    sys.exit(2)


# config/config.yaml is read here with yaml.safe_load, not by a `configfile:` directive: Snakemake's
# loader runs the Python expressions of a YTE template (a file with `__use_yte__: true`), and a
# config file is data.  Files given with --configfile are read by Snakemake before this file runs;
# one that is a YTE template is refused here (README, "what happens when").
CONFIG_FILE = "config/config.yaml"
CLI_CONFIG_FILES = [str(f) for f in (workflow.overwrite_configfiles or [])]
for f in CLI_CONFIG_FILES:
    with open(f, encoding="utf-8", errors="replace") as fh:
        if "__use_yte__" in fh.read():
            refuse("configuration", f"{f}: __use_yte__: YTE templates are not accepted (a config file is data: "
                   "YAML mappings of numbers and names only)")
CONFIG_LABEL = " + ".join([CONFIG_FILE] + CLI_CONFIG_FILES)
try:
    _base = read_yaml(CONFIG_FILE, ParamError)
    if not isinstance(_base, dict):
        raise ParamError(f"{CONFIG_FILE}: top level must be a mapping")
    update_config(_base, dict(config))  # --configfile / --config values win, as with `configfile:`
    config.clear()
    config.update(_base)
    validate_config(config, CONFIG_LABEL)
except ParamError as exc:
    refuse("configuration", exc)

PAPER = "paper"
# The transcription: every file parses (restricted parser, no eval), before any job.  Checked by the
# main Snakemake process only: a cluster job's own Snakemake (SLURM profile: two per job) re-reads the
# workflow of a run that has passed this check, and skipping it there saves ~1 s per job and level.
if workflow.is_main_process:
    try:
        validate_paper(PAPER)
    except TranscriptionError as exc:
        refuse("transcription", exc)
validate(config, "../schemas/config.schema.yaml")

SRC = "src/grainbreak"

#: the sections of the config that the model reads (parameters, choices, Sec. 3, the solver)
MODEL = ("paper_constants", "choices", "parameter_sets", "sec3", "solver")


def config_part(*keys):
    """The config sections a job's script reads from snakemake.config, as one canonical string: given
    as a `params:` entry, a change of any of them re-runs the job (Snakemake sees params, not what
    a script reads)."""
    import json

    return json.dumps({k: config.get(k) for k in keys}, sort_keys=True)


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
