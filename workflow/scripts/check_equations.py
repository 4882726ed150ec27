"""Rule check_equations: every printed equation item against the derivation (sympy), incrementally:
only the items whose inputs changed are checked again (grainbreak.audit.incremental; the cache is in
.snakemake/grainbreak/, outside results/)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

import os

from grainbreak.audit.incremental import LAST_RUN, audit
from grainbreak.core.jsonio import write_json
from grainbreak.core.memo import WORKFLOW_MEMO, Memo

paper_dir = os.path.dirname(os.path.abspath(snakemake.input.symbols))
memo = Memo(WORKFLOW_MEMO)
result = audit(paper_dir, snakemake.input.derivation, memo, prune=True)
write_json(snakemake.output[0], {
    "entries": result.entries,
    "transcription_notes": {eid: eq.transcription_notes for eid, eq in result.equations.items()},
    "equations_latex": {eid: eq.latex.strip() for eid, eq in result.equations.items()},
})
# what was checked again (not part of results/: a cache-hit count would differ between builds)
memo.put(LAST_RUN, "check_equations", {"checked": result.checked, "from_cache": result.cached,
                                       "seconds": round(result.seconds, 3)})
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
