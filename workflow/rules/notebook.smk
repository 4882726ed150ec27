rule notebook:
    """The narrative notebook paper/notebook.py, executed against the artefacts, and its HTML."""
    input:
        notebook="paper/notebook.py",
        errata="results/errata/errata.json",
        data=expand("results/data/{f}.json", f=["fig5", "fig6", "fig7"]),
        figures=expand("results/figures/{f}.png", f=["fig5", "fig6", "fig7"]),
        work_precision="results/benchmarks/work_precision.json",
        work_precision_png="results/benchmarks/work_precision.png",
        code=code("render_notebook.py"),
    output:
        ipynb="results/notebook/notebook.ipynb",
        html="results/notebook/notebook.html",
    log:
        "results/logs/notebook.log",
    benchmark:
        "results/benchmarks/rules/notebook.tsv"
    priority: 10  # on the critical path of a cold build (the report -> notebook -> site)
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/render_notebook.py"
