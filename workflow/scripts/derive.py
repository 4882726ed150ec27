"""Rule derive: the sympy derivation -> artefact JSON + LaTeX + generated numerical module."""
from grainbreak import artefacts, codegen, derivation

der = derivation.derive()
derivation.save(der, snakemake.output.json, snakemake.output.tex)
codegen.generate(snakemake.output.json, snakemake.output.code,
                 key=artefacts.inputs_key(artefacts.derivation_inputs()))
