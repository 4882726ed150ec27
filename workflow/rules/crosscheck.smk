# Our DEM (LAMMPS): the base run of a paper set (the Fig. 5 set's is part of `all`: Fig. 5 draws it),
# and the optional cross-check at every paper set with its repeats: snakemake -j2 crosscheck


rule dem_run:
    """Our DEM: the six discs in LAMMPS at one paper set, beside the solver with the DEM's conventions
    (the base run, reproducible bytes; its wall times in a file of their own)."""
    input:
        code=code("dem_run.py"),
    output:
        json="results/dem/{pset}.json",
        timing="results/dem/timing/{pset}.json",
    log:
        "results/logs/dem_run_{pset}.log",
    benchmark:
        "results/benchmarks/rules/dem_run_{pset}.tsv"
    wildcard_constraints:
        pset=PAPER_SETS_RE,
    priority: 5  # Fig. 5 draws it, and the notebook shows Fig. 5
    conda:
        "../envs/grainbreak.yaml"
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        config=lambda wildcards: job_config(
            *MODEL, *DEM_BASE, "sec3", sets=[wildcards.pset]
        ),
    script:
        "../scripts/dem_run.py"


rule crosscheck_repeats:
    """One paper set's DEM at half the loading rate and with every stiffness x f (quasi-static? geometric?)."""
    input:
        base="results/dem/{pset}.json",
        code=code("crosscheck_repeats.py"),
    output:
        "results/crosscheck/repeats/{pset}.json",
    log:
        "results/logs/crosscheck_repeats_{pset}.log",
    benchmark:
        "results/benchmarks/rules/crosscheck_repeats_{pset}.tsv"
    wildcard_constraints:
        pset=PAPER_SETS_RE,
    conda:
        "../envs/grainbreak.yaml"
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        config=lambda wildcards: job_config(
            *MODEL, *DEM_BASE, *DEM_REPEATS, sets=[wildcards.pset]
        ),
    script:
        "../scripts/crosscheck_repeats.py"


rule crosscheck_lammps:
    """LAMMPS against the solver at every paper set: results/crosscheck/lammps.json (and its wall times)."""
    input:
        bases=expand("results/dem/{pset}.json", pset=PAPER_SETS),
        timings=expand("results/dem/timing/{pset}.json", pset=PAPER_SETS),
        repeats=expand("results/crosscheck/repeats/{pset}.json", pset=PAPER_SETS),
        code=code("crosscheck_lammps.py"),
    output:
        json="results/crosscheck/lammps.json",
        timing="results/crosscheck/lammps_timing.json",
    log:
        "results/logs/crosscheck_lammps.log",
    benchmark:
        "results/benchmarks/rules/crosscheck_lammps.tsv"
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/crosscheck_lammps.py"


rule crosscheck_figure:
    """F(Delta) of LAMMPS and the solver at every paper set, their differences, disc 3's cell stress."""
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
    """Target: the LAMMPS cross-check at every paper set (JSON and figure)."""
    input:
        rules.crosscheck_lammps.output,
        rules.crosscheck_figure.output,
