"""Rule derive: the sympy derivation -> artefact JSON + LaTeX + the generated numerical modules (numpy,
and mpmath: the 50-digit reference)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

from grainbreak.generated.keys import derivation_inputs, inputs_key
from grainbreak.symbolic import codegen, derivation

der = derivation.derive()
derivation.save(der, snakemake.output.json, snakemake.output.tex)
codegen.generate_both(snakemake.output.json, snakemake.output.code, snakemake.output.mp,
                      key=inputs_key(derivation_inputs()))
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
