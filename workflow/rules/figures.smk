rule fig5_data:
    """Every number Fig. 5 draws but the DEM's: both equation sets, the exact event path (no sympy)."""
    input:
        derived=rules.codegen.output.code,
        printed=rules.printed_closed_form.output.code,
        code=code("fig5_data.py"),
    output:
        "results/data/fig5.json",
    log:
        "results/logs/fig5_data.log",
    benchmark:
        "results/benchmarks/rules/fig5_data.tsv"
    priority: 9  # the errata report reads it: ready when the equation check ends (a cold build's critical path)
    conda:
        "../envs/grainbreak.yaml"
    params:
        config=job_config(
            *MODEL,
            "figures.fig5",
            "solver.rotations",
            "solver.breakage_release",
            "solver.release_substeps",
            sets=[config["figures"]["fig5"]["parameter_set"]],
        ),
    script:
        "../scripts/fig5_data.py"


rule fig5:
    """Fig. 5: force-displacement: derived and printed closed forms, the solver, our DEM (LAMMPS)."""
    input:
        data="results/data/fig5.json",
        dem=f"results/dem/{config['figures']['fig5']['parameter_set']}.json",
        code=code("fig5.py"),
    output:
        pdf="results/figures/fig5.pdf",
        png=report(
            "results/figures/fig5.png", caption=caption("fig5"), category="Figures"
        ),
    log:
        "results/logs/fig5.log",
    benchmark:
        "results/benchmarks/rules/fig5.tsv"
    priority: 5  # the notebook shows it: drawn before the studies and the stress test
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/fig5.py"


rule sec3_data:
    """Every number Fig. 6 / Fig. 7 draws: both routes through breakage (closed form, exact event
    path), through Sec. 3."""
    input:
        derived=rules.codegen.output.code,
        printed=rules.printed_closed_form.output.code,
        code=code("sec3_data.py"),
    output:
        "results/data/{fig}.json",
    log:
        "results/logs/sec3_data_{fig}.log",
    benchmark:
        "results/benchmarks/rules/sec3_data_{fig}.tsv"
    wildcard_constraints:
        fig="fig6|fig7",
    priority: 9  # the errata report reads it: ready when the equation check ends
    conda:
        "../envs/grainbreak.yaml"
    params:
        config=lambda wildcards: job_config(
            *MODEL,
            f"figures.{wildcards.fig}",
            "solver.rotations",
            "solver.dmax_over_delta_b",
            "solver.breakage_release",
            "solver.release_substeps",
            "sec3",
            sets=config["figures"][wildcards.fig]["parameter_sets"],
        ),
    script:
        "../scripts/sec3_data.py"


rule fig6:
    """Fig. 6: alpha varied; stress-strain and volumetric strain."""
    input:
        "results/data/fig6.json",
        code=code("fig6.py"),
    output:
        pdf="results/figures/fig6.pdf",
        png=report(
            "results/figures/fig6.png", caption=caption("fig6"), category="Figures"
        ),
    log:
        "results/logs/fig6.log",
    benchmark:
        "results/benchmarks/rules/fig6.tsv"
    priority: 5  # the notebook shows it: drawn before the studies and the stress test
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/fig6.py"


rule fig7:
    """Fig. 7: beta varied; stress-strain and volumetric strain."""
    input:
        "results/data/fig7.json",
        code=code("fig7.py"),
    output:
        pdf="results/figures/fig7.pdf",
        png=report(
            "results/figures/fig7.png", caption=caption("fig7"), category="Figures"
        ),
    log:
        "results/logs/fig7.log",
    benchmark:
        "results/benchmarks/rules/fig7.tsv"
    priority: 5  # the notebook shows it: drawn before the studies and the stress test
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/fig7.py"
