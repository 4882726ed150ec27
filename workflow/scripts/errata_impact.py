"""Rule errata_impact: Sec. 4 parameter entries, and the impact of every erratum in per cent."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

import json
import os

from grainbreak.audit.entry import Entry
from grainbreak.audit.impact import impacts
from grainbreak.audit.parameters import parameter_entries
from grainbreak.audit.release import release_entry
from grainbreak.audit.sec3 import sec3_entries
from grainbreak.core.jsonio import write_json
from grainbreak.generated.loader import load_module
from grainbreak.model.parameters import resolve_choices
from grainbreak.paper.transcription import load_parameters, load_symbols

checks = json.load(open(snakemake.input.checks))
entries = [Entry(**e) for e in checks["entries"]]
paper_dir = os.path.dirname(os.path.abspath(snakemake.input.parameters))
printed_params = load_parameters(paper_dir)
extra = parameter_entries(printed_params, cfg)
derived_mod, printed_mod = load_module(snakemake.input.derived), load_module(snakemake.input.printed)
choices = resolve_choices(cfg)
summary = impacts(entries + extra, derived_mod, printed_mod, cfg, choices, printed_params, load_symbols(paper_dir))
sec3 = sec3_entries(derived_mod, cfg, choices)
release = [release_entry(derived_mod, cfg)]
write_json(snakemake.output[0], {
    "impact": {f"{e.id}/{e.item}": e.impact for e in entries if e.impact},
    "changes_figure": {f"{e.id}/{e.item}": e.changes_figure for e in entries if e.changes_figure},
    "extra_entries": [e.to_dict() for e in extra + sec3 + release],
    "summary": summary,
})
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
