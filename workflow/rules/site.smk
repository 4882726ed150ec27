rule site:
    """One HTML page for the whole build, offline, linking every artefact."""
    input:
        figures=expand("results/figures/{f}.png", f=["fig5", "fig6", "fig7"]),
        errata="results/errata/errata.json",
        errata_html="results/errata/errata.html",
        work_precision="results/benchmarks/work_precision.png",
        study_png=expand("results/studies/{study}/figure.png", study=STUDIES),
        study_summary=expand("results/studies/{study}/summary.json", study=STUDIES),
        captions=[CAPTIONS[f] for f in ("fig5", "fig6", "fig7")],
        study_captions="results/captions/studies.json",
        notebook="results/notebook/notebook.html",
        robustness=ROBUSTNESS_FIGURE,
        fits=expand("results/fits/{fit}/fit.png", fit=FITS),
        code=code("site.py"),
    output:
        "results/report.html",
    log:
        "results/logs/site.log",
    benchmark:
        "results/benchmarks/rules/site.tsv"
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/site.py"
