"""Rule printed_closed_form: the paper's printed closed forms -> JSON + generated numerical module."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

import os

from grainbreak.generated.keys import inputs_key, printed_inputs
from grainbreak.paper import printed
from grainbreak.symbolic import codegen, derivation

paper_dir = os.path.dirname(os.path.abspath(snakemake.input.symbols))
der = printed.build(paper_dir=paper_dir)
derivation.save(der, snakemake.output.json, snakemake.output.tex)
key = inputs_key(printed_inputs(paper_dir, printed.USED))
codegen.generate(snakemake.output.json, snakemake.output.code, key=key)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
