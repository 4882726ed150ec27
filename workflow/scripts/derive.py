"""Rule derive: the sympy derivation -> artefact JSON + LaTeX + generated numerical module."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak
sys.stderr = open(snakemake.log[0], "w")  # warnings and tracebacks go to the rule's log

from grainbreak import artefacts, codegen, derivation

der = derivation.derive()
derivation.save(der, snakemake.output.json, snakemake.output.tex)
codegen.generate(snakemake.output.json, snakemake.output.code,
                 key=artefacts.inputs_key(artefacts.derivation_inputs()))
