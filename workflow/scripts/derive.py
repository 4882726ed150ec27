"""Rule derive: the sympy derivation -> artefact JSON + LaTeX + generated numerical module."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import start

start(snakemake)  # the rule's log

from grainbreak.generated.keys import derivation_inputs, inputs_key
from grainbreak.symbolic import codegen, derivation

der = derivation.derive()
derivation.save(der, snakemake.output.json, snakemake.output.tex)
codegen.generate(snakemake.output.json, snakemake.output.code, key=inputs_key(derivation_inputs()))
