"""Rule check_equations: every printed equation item against the derivation (sympy)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import start

start(snakemake)  # the rule's log

import os

from grainbreak.audit.check import run
from grainbreak.audit.conventions import extra_entries
from grainbreak.audit.mechanics import mechanics_entries
from grainbreak.core.jsonio import write_json
from grainbreak.paper import transcription
from grainbreak.symbolic import derivation

paper_dir = os.path.dirname(os.path.abspath(snakemake.input.symbols))
eqs = transcription.load_equations(paper_dir)
derived = derivation.load(snakemake.input.derivation)
entries = run(eqs, derived, transcription.load_symbols(paper_dir))
entries += extra_entries(derived)
entries += mechanics_entries(derived)
write_json(snakemake.output[0], {
    "entries": [e.to_dict() for e in entries],
    "transcription_notes": {eid: eq.transcription_notes for eid, eq in eqs.items()},
    "equations_latex": {eid: eq.latex.strip() for eid, eq in eqs.items()},
})
