# The captions of Snakemake's report (`snakemake --report results/snakemake_report.zip`) and of
# results/report.html: the RST templates of workflow/report/ with the numbers of this build.


rule captions:
    """Every caption in words, with the build's numbers (templates: workflow/report/*.rst)."""
    input:
        fig5="results/data/fig5.json",
        dem=f"results/dem/{config['figures']['fig5']['parameter_set']}.json",
        fig6="results/data/fig6.json",
        fig7="results/data/fig7.json",
        errata="results/errata/errata.json",
        study_summaries=expand("results/studies/{study}/summary.json", study=STUDIES),
        templates=expand("workflow/report/{t}.rst", t=CAPTION_TEMPLATES),
        code=code("captions.py"),
    output:
        fig5=CAPTIONS["fig5"],
        fig6=CAPTIONS["fig6"],
        fig7=CAPTIONS["fig7"],
        errata=CAPTIONS["errata"],
        work_precision=CAPTIONS["work_precision"],
        studies=CAPTIONS["studies"],
        study_texts="results/captions/studies.json",
    log:
        "results/logs/captions.log",
    benchmark:
        "results/benchmarks/rules/captions.tsv"
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/captions.py"
