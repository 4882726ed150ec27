"""Rule check_equations: every printed equation item against the derivation (sympy)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import json
import os

from grainbreak import audit, derivation, eqcheck, transcription

paper_dir = os.path.dirname(os.path.abspath(snakemake.input.symbols))
eqs = transcription.load_equations(paper_dir)
derived = derivation.load(snakemake.input.derivation)
entries = eqcheck.run(eqs, derived, transcription.load_symbols(paper_dir))
entries += audit.extra_entries(derived)
out = {
    "entries": [e.to_dict() for e in entries],
    "transcription_notes": {eid: eq.transcription_notes for eid, eq in eqs.items()},
    "equations_latex": {eid: eq.latex.strip() for eid, eq in eqs.items()},
}
with open(snakemake.output[0], "w") as fh:
    json.dump(out, fh, indent=1, sort_keys=True)
    fh.write("\n")
