# The optional cross-check against LAMMPS (not part of `all`): snakemake -j2 crosscheck


rule crosscheck_lammps:
    """The six-disc assembly in LAMMPS against the incremental solver: results/crosscheck/lammps.json."""
    input:
        code=code("crosscheck_lammps.py"),
    output:
        "results/crosscheck/lammps.json",
    log:
        "results/logs/crosscheck_lammps.log",
    benchmark:
        "results/benchmarks/rules/crosscheck_lammps.tsv"
    conda:
        "../envs/grainbreak.yaml"
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        config=job_config(*MODEL, "crosscheck", sets=[config["crosscheck"]["parameter_set"]]),
    script:
        "../scripts/crosscheck_lammps.py"


rule crosscheck_figure:
    """F(Delta) of LAMMPS and the solver on one figure, and their relative difference."""
    input:
        "results/crosscheck/lammps.json",
        code=code("crosscheck_figure.py"),
    output:
        pdf="results/crosscheck/lammps.pdf",
        png="results/crosscheck/lammps.png",
    log:
        "results/logs/crosscheck_figure.log",
    benchmark:
        "results/benchmarks/rules/crosscheck_figure.tsv"
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/crosscheck_figure.py"


rule crosscheck:
    """Target: the LAMMPS cross-check (JSON and figure)."""
    input:
        rules.crosscheck_lammps.output,
        rules.crosscheck_figure.output,
