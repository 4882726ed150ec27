"""Rule model_entries: the audit entries computed from the model alone -- Sec. 3's choices
(grainbreak.audit.sec3) and the breakage step's release (grainbreak.audit.release) -- apart from the
equation checks, so that they run beside check_equations and an edit of paper/equations/ does not
compute them again (the errata report's job appends them to impact.json's extra entries)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

cfg = start(snakemake)  # the rule's log, its part of the config

from grainbreak.audit.release import release_entry
from grainbreak.audit.sec3 import sec3_entries
from grainbreak.core.jsonio import write_json
from grainbreak.generated.loader import load_module
from grainbreak.model.parameters import resolve_choices

derived_mod = load_module(snakemake.input.derived)
entries = sec3_entries(derived_mod, cfg, resolve_choices(cfg)) + [release_entry(derived_mod, cfg)]
write_json(snakemake.output[0], {"entries": [e.to_dict() for e in entries]})
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
