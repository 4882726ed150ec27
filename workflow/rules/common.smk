# Configuration checks that run when the workflow is parsed, i.e. before any job; the helpers that
# derive each rule's code inputs (from its script's imports) and config params (what it reads).
import glob
import json
import os
import re
import sys

from snakemake.utils import update_config

# The Snakefile puts this checkout's src/ first on sys.path (the grainbreak the workflow imports).
# Everything imported here is light (no sympy, no numpy, no pydantic unless the config changed):
# the workflow is parsed at every `snakemake` invocation, a no-op included.
from grainbreak.audit.claims_file import load_claims
from grainbreak.core.errors import ConfigError, GrainbreakError, report_line
from grainbreak.core.imports import SRC, closure, stamp
from grainbreak.core.memo import (
    WORKFLOW_MEMO,
    Memo,
    digest,
    file_digest,
    file_digests,
    tree_digest,
)
from grainbreak.core.quickexit import quick_exit_after_noop
from grainbreak.core.ratelimit import rate_limit_off
from grainbreak.core.selection import greedy_selection
from grainbreak.core.yamlio import read_yaml
from grainbreak.model.parameters import figure_sets
from grainbreak.paper.files import PRINTED_USED, validate_paper
from grainbreak.verify.lammps.settings import BASE_SETTINGS, REPEAT_SETTINGS

# A run with nothing to do (the no-op) ends without Python's teardown of Snakemake's interpreter, which
# has nothing left to write; a successful run with jobs ends with the teardown, less the collector's
# walks over the objects alive at its exit (grainbreak.core.quickexit; GRAINBREAK_QUICK_EXIT=0 keeps
# Python's exit).
quick_exit_after_noop()


def refuse(exc):
    """One line on stderr, exit code 2, before any job (and before the DAG is built)."""
    sys.stderr.write(report_line(exc) + "\n")
    sys.exit(exc.exit_code)


# config/config.yaml is read here with yaml.safe_load, not by a `configfile:` directive: Snakemake's
# loader runs the Python expressions of a YTE template (a file with `__use_yte__: true`), and a
# config file is data.  Files given with --configfile are read by Snakemake before this file runs;
# one that is a YTE template is refused here (README, "what happens when").  The validated config
# (grainbreak.config: types, ranges, defaults declared once, in grainbreak.config.schema) replaces
# `config`, with every default filled in.
MEMO = Memo(WORKFLOW_MEMO)
# each rule's code inputs, as one file (code())
CODE_STAMPS = os.path.join(WORKFLOW_MEMO, "code_inputs")
# every module of src/: {name: sha256}, and one digest of them all (names and contents)
SOURCE_FILES = file_digests(SRC)
SOURCE_DIGEST = tree_digest(SRC, digests=SOURCE_FILES)
CONFIG_FILE = "config/config.yaml"
CLI_CONFIG_FILES = [str(f) for f in (workflow.overwrite_configfiles or [])]
CONFIG_LABEL = " + ".join([CONFIG_FILE] + CLI_CONFIG_FILES)
try:
    for f in CLI_CONFIG_FILES:
        with open(f, encoding="utf-8", errors="replace") as fh:
            if "__use_yte__" in fh.read():
                raise ConfigError(
                    f"{f}: __use_yte__: YTE templates are not accepted (a config file is data: "
                    "YAML mappings of numbers and names only)"
                )
    _raw = read_yaml(CONFIG_FILE, ConfigError)
    if not isinstance(_raw, dict):
        raise ConfigError(f"{CONFIG_FILE}: top level must be a mapping")
    update_config(
        _raw, dict(config)
    )  # --configfile / --config values win, as with `configfile:`
    # The validation is a function of the merged config and of the code: memoized under their hash
    # (grainbreak.core.memo, in .snakemake/grainbreak/), so that a no-op run does not import the
    # validator; any edit of the config or of src/ validates again.
    _key = digest(SOURCE_DIGEST, json.dumps(_raw, sort_keys=True, default=repr))
    _validated = MEMO.get("config", _key)
    if _validated is None:
        from grainbreak.config.validate import validate_config

        _validated = json.loads(json.dumps(validate_config(_raw, CONFIG_LABEL)))
        MEMO.put("config", _key, _validated)
    config.clear()
    config.update(_validated)
except GrainbreakError as exc:
    refuse(exc)

PAPER = "paper"
# The transcription: every file's shape and every formula's grammar (grainbreak.paper.files, no sympy:
# the full parse runs in the jobs), before any job; memoized under the hash of paper/ and of src/ (a
# file that passed once passes again).  Checked by the main Snakemake process only: a cluster job's own
# Snakemake (SLURM profile: two per job) re-reads the workflow of a run that has passed this check.
if workflow.is_main_process:
    try:
        _key = digest(SOURCE_DIGEST, tree_digest(PAPER, suffix=".yaml"))
        if MEMO.get("paper", _key) is None:
            validate_paper(PAPER)
            load_claims(PAPER)
            MEMO.put("paper", _key, True)
    except GrainbreakError as exc:
        refuse(exc)


def code(script):
    """A rule's code inputs: the source files of every grainbreak module its script imports,
    directly or not (grainbreak.core.imports: read from the imports, never typed by hand).
    Memoized under the hash of src/ and of the script (finding the imports reads every module), with
    each file's name in src/ (computing those names took 0.03 s of every parse over the 27 calls; with
    them kept, the calls take 0.017 s).
    Listed as one file, .snakemake/grainbreak/code_inputs/<script>.json, that names them with
    their sha256 and has the mtime of the newest (grainbreak.core.imports.stamp): Snakemake
    re-runs the rule exactly when it would with the files as inputs, and each parse, a no-op
    included, handles one input instead of 20-60 (10 alternating no-ops: median 1.32 s with the
    files, 1.28 s with one file each).  Written by the main Snakemake process; a cluster job's
    own Snakemake reads it as made.
    """
    path = os.path.join(workflow.basedir, "workflow", "scripts", script)
    key = digest(
        "files, names in src", SOURCE_DIGEST, path, file_digest(path), os.getcwd()
    )
    found = MEMO.get("code", key)
    if found is None:
        files = closure([path])
        # each file's name relative to src/ (its key in SOURCE_FILES), kept with it
        found = [[f, os.path.relpath(os.path.abspath(f), SRC)] for f in files]
        MEMO.put("code", key, found)
    files = [f for f, _ in found]
    made = os.path.join(CODE_STAMPS, script.removesuffix(".py") + ".json")
    if not workflow.is_main_process and os.path.exists(made):
        return made
    about = f"the source files workflow/scripts/{script} imports (common.smk, code)"
    digests = {f: SOURCE_FILES.get(r) for f, r in found}
    # a file that is not a module of src/ as it is now: the rule lists the files themselves
    if None in digests.values():
        return files
    return made if stamp(made, digests, about) else files


def job_config(*paths, sets=()):
    """The part of the config a rule's script reads, as one canonical string: a params entry
    `config`, so that an edit of it re-runs the job and an edit of anything else does not
    (Snakemake sees params, not what a script reads; grainbreak.core.jobs gives it to the script).
    paths: top-level sections, or `section.member` for one member; sets: the parameter sets.
    """
    out = {}
    for path in paths:
        head, _, member = path.partition(".")
        if member:
            out.setdefault(head, {})[member] = config[head][member]
        else:
            out[head] = config[head]
    if sets:
        out["parameter_sets"] = {
            n: config["parameter_sets"][n] for n in dict.fromkeys(sets)
        }
    return json.dumps(out, sort_keys=True)


#: the model's inputs, read by every rule that resolves a parameter set
MODEL = ("paper_constants", "choices")
FIGURES = ("figures.fig5", "figures.fig6", "figures.fig7")
#: the paper's parameter sets (config figures): where our DEM (LAMMPS) runs
PAPER_SETS = figure_sets(config)
PAPER_SETS_RE = "|".join(re.escape(s) for s in PAPER_SETS)
#: what the DEM's base run and its repeats read of config crosscheck
DEM_BASE = tuple(f"crosscheck.{k}" for k in BASE_SETTINGS)
DEM_REPEATS = tuple(f"crosscheck.{k}" for k in REPEAT_SETTINGS)


def eq_file(eid):
    return f"{PAPER}/equations/eq{int(eid):02d}.yaml"


#: up to this many random sets the stress test runs on one core (a few seconds), beside the other
#: jobs; a larger one takes two (a two-thread job waits until both cores of -j2 are free)
STRESS_TEST_ONE_CORE_N = 5000
STUDIES = sorted(config["studies"])
FITS = sorted(config["fits"])
for (
    _name
) in (
    FITS
):  # a fit's curve file: checked here (relative to the repository), before any job
    if not os.path.isfile(config["fits"][_name]["curve"]):
        refuse(
            ConfigError(
                f"{CONFIG_LABEL}: fits.{_name}.curve = {config['fits'][_name]['curve']!r}: no such file "
                "(relative to the repository)"
            )
        )

#: the caption templates (workflow/report/) and the captions the rule `captions` renders from them
#: with the build's numbers; report() takes a caption path relative to the rule file (workflow/rules/)
CAPTION_TEMPLATES = ("fig5", "sec3", "errata", "study", "work_precision")
CAPTIONS = {
    name: f"results/captions/{name}.rst"
    for name in ("fig5", "fig6", "fig7", "errata", "work_precision", "studies")
}


def caption(name):
    """The path report() wants for a rendered caption: relative to workflow/rules/."""
    return os.path.join("..", "..", CAPTIONS[name])


def study_chunks(wildcards):
    """The chunk files of one parameter study (config studies.<name>.chunks); none for a study of
    one chunk, which the merge job evaluates itself (one job instead of two)."""
    n = config["studies"][wildcards.study]["chunks"]
    if n == 1:
        return []
    return [f"results/studies/{wildcards.study}/chunks/{i}.json" for i in range(n)]


def study_config(wildcards):
    """What a study's jobs read: its entry, the model, its base set; the solver where its route is
    not the closed form (its rotations), Sec. 3 where it draws stress-strain curves."""
    st = config["studies"][wildcards.study]
    extra = (
        ("solver.rotations", "solver.breakage_release", "solver.release_substeps")
        if st["route"] != "closed"
        else ()
    ) + (("sec3",) if st["plot"] == "stress_strain" else ())
    return job_config(*MODEL, f"studies.{wildcards.study}", *extra, sets=[st["base"]])


#: the robustness study in the default build and the errata report (config robustness.in_report), or not
ROBUSTNESS_REPORT = (
    ["results/robustness/robustness.json"] if config["robustness"]["in_report"] else []
)
ROBUSTNESS_FIGURE = (
    ["results/robustness/robustness.png"] if config["robustness"]["in_report"] else []
)


def robustness_chunks(wildcards):
    """The chunk files of the robustness study (config robustness.chunks); none for one chunk, which the
    merge job evaluates itself."""
    n = config["robustness"]["chunks"]
    if n == 1:
        return []
    return [f"results/robustness/chunks/{i}.json" for i in range(n)]


#: what the chunk jobs read (the sample and the model); the merge job reads the rest of `robustness` too
ROBUSTNESS_SAMPLE = tuple(
    f"robustness.{k}" for k in ("n", "design", "seed", "chunks", "box")
)


# Snakemake's job rate limiter (default 100 jobs/s) keeps a local run alive up to a second after its
# last job and re-runs the job selection once a second while jobs wait for a core; a local run starts
# at most --cores jobs, so the limit never binds there: off (grainbreak.core.ratelimit).  The jobs are
# selected greedily: the default integer program (CBC) sometimes takes its full 10 s time limit when
# the cores are busy (grainbreak.core.selection; `--scheduler ilp` keeps it).  A local run forks its
# jobs from a job server that has imported numpy and sympy once -- and matplotlib, for a run of
# MIN_JOBS jobs or more -- when it has MIN_JOBS jobs, or EARLY_MIN_JOBS with the server started below
# (grainbreak.core.jobserver; GRAINBREAK_JOB_SERVER=0 runs each job in a fresh process); it is stopped
# when the run ends, whether it succeeded or not.
JOB_SERVER = []
#: a server started while the workflow is read, for onstart to adopt
EARLY_SERVER = []

# The job server starts now, while Snakemake reads the rest of the workflow and builds the DAG, so that
# it has imported what the first jobs import (sympy, for derive in a cold build and for the equation
# check after an edit) by the time they start; onstart adopts it for a run of EARLY_MIN_JOBS jobs or
# more (and tells it whether to import the rest, matplotlib: for MIN_JOBS jobs or more), and stops it
# otherwise; a no-op never reaches onstart, and the server ends with Snakemake.  Not
# for a command that runs no job (a dry run, --lint, ...) nor with one usable CPU
# (grainbreak.core.serverhooks.start_early).
from grainbreak.core.serverhooks import start_early

EARLY_SERVER.append(start_early(SRC))


def stop_job_server():
    for server in JOB_SERVER:
        if server is not None:
            server.stop()


onstart:
    rate_limit_off(workflow)
    greedy_selection(workflow)
    # imported here: a no-op does not need it
    from grainbreak.core.serverhooks import start_server

    JOB_SERVER.append(
        start_server(
            workflow, SRC, early=EARLY_SERVER.pop() if EARLY_SERVER else None
        )
    )


onsuccess:
    stop_job_server()


onerror:
    stop_job_server()
