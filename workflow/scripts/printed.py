"""Rule printed_closed_form: the paper's printed closed forms -> JSON + generated numerical module."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

import os

from grainbreak import artefacts, codegen, derivation, printed

paper_dir = os.path.dirname(os.path.abspath(snakemake.input.symbols))
der = printed.build(paper_dir=paper_dir)
derivation.save(der, snakemake.output.json, snakemake.output.tex)
codegen.generate(snakemake.output.json, snakemake.output.code,
                 key=artefacts.inputs_key(artefacts.printed_inputs(paper_dir)))
