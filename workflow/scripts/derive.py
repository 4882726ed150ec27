"""Rule derive: the sympy derivation -> the artefact (JSON + LaTeX); rule codegen turns it into the
numerical modules."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

from grainbreak.symbolic import derivation

der = derivation.derive()
derivation.save(der, snakemake.output.json, snakemake.output.tex)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
