# grainbreak: executable re-derivation of Liu et al. (2015), CJGE 37(2):276-283.
# Thin on purpose: configuration, validation, includes and the default target.


# config/config.yaml: read (yaml.safe_load) and validated in workflow/rules/common.smk; no `configfile:`
# directive, whose loader would run the Python of a YTE template.  `snakemake --report
# results/snakemake_report.zip` after a build: the figures, errata pages and studies marked report()
# with the captions of workflow/rules/report.smk.


import os
import sys

# The workflow and its scripts import the grainbreak of *this* checkout (src/), whatever else is
# installed (each script puts ../../src first on sys.path, see workflow/scripts/).
sys.path.insert(0, os.path.join(workflow.basedir, "src"))

from grainbreak.core.parsememo import memoize_parse

# Snakemake's parse of each included rule file, memoized by content in .snakemake/grainbreak/ (every
# command parses them all, a no-op included; grainbreak.core.parsememo).
memoize_parse()


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/derivation.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/errata.smk"
include: "workflow/rules/benchmarks.smk"
include: "workflow/rules/studies.smk"
include: "workflow/rules/robustness.smk"
include: "workflow/rules/fits.smk"
include: "workflow/rules/notebook.smk"
include: "workflow/rules/site.smk"
include: "workflow/rules/crosscheck.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/manifest.smk"


rule all:
    default_target: True
    input:
        rules.derive.output,
        rules.codegen.output,
        rules.fig5.output,
        rules.fig6.output,
        rules.fig7.output,
        rules.errata_report.output,
        rules.work_precision.output,
        rules.stress_test.output,
        expand("results/studies/{study}/figure.pdf", study=STUDIES),
        rules.captions.output,
        ROBUSTNESS_FIGURE,
        expand("results/fits/{fit}/fit.json", fit=FITS),
        rules.site.output,
        "results/manifest.json",  # last: hashes everything above (workflow/rules/manifest.smk)
