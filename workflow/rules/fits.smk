rule fit:
    """A curve fit of config `fits` (grainbreak.verify.fit): values, intervals, identifiability, figure."""
    input:
        curve=lambda wildcards: config["fits"][wildcards.fit]["curve"],
        code=code("fit_curve.py"),
    output:
        json="results/fits/{fit}/fit.json",
        pdf="results/fits/{fit}/fit.pdf",
        png="results/fits/{fit}/fit.png",
    log:
        "results/logs/fits/{fit}.log",
    benchmark:
        "results/benchmarks/rules/fits/{fit}.tsv"
    # with the studies' chunks, before their merges: at the default priority it came last, a 2 s job
    # beside the short ones at the end of a cold build (one core idle for about 1.3 s of it)
    priority: 1
    conda:
        "../envs/grainbreak.yaml"
    params:
        config=lambda wildcards: job_config(
            *MODEL,
            f"fits.{wildcards.fit}",
            "solver.breakage_release",
            "solver.release_substeps",
            sets=[config["fits"][wildcards.fit]["parameter_set"]],
        ),
    script:
        "../scripts/fit_curve.py"
