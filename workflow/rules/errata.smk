rule check_equations:
    """Every printed equation item checked against the derivation: exact, numeric, dimensions; only
    the items whose inputs changed are checked again (grainbreak.audit.incremental: the per-item
    cache is in .snakemake/grainbreak/, outside results/)."""
    input:
        equations=sorted(glob.glob(f"{PAPER}/equations/eq*.yaml")),
        symbols=f"{PAPER}/symbols.yaml",
        derivation=rules.derive.output.json,
        code=code("check_equations.py"),
    output:
        "results/errata/checks.json",
    log:
        "results/logs/check_equations.log",
    benchmark:
        "results/benchmarks/rules/check_equations.tsv"
    priority: 10  # on the critical path of a cold build: start it as soon as the derivation is there
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/check_equations.py"


rule check_claims:
    """The testable statements of Sec. 2.4 and Sec. 4, evaluated with both equation sets."""
    input:
        claims=f"{PAPER}/claims.yaml",
        derived=rules.codegen.output.code,
        printed=rules.printed_closed_form.output.code,
        code=code("check_claims.py"),
    output:
        "results/errata/claims.json",
    log:
        "results/logs/check_claims.log",
    benchmark:
        "results/benchmarks/rules/check_claims.tsv"
    priority: 9  # the errata report reads it: ready when the equation check ends
    conda:
        "../envs/grainbreak.yaml"
    params:
        config=job_config(*MODEL, *FIGURES, "sec3", "claims", sets=figure_sets(config)),
    script:
        "../scripts/check_claims.py"


rule model_entries:
    """The audit entries computed from the model alone (Sec. 3's choices, the breakage step's
    release): beside the equation checks, and not again when an equation file is edited.
    """
    input:
        derived=rules.codegen.output.code,
        code=code("model_entries.py"),
    output:
        "results/errata/model_entries.json",
    log:
        "results/logs/model_entries.log",
    benchmark:
        "results/benchmarks/rules/model_entries.tsv"
    priority: 9  # the errata report reads it: ready when the equation check ends
    conda:
        "../envs/grainbreak.yaml"
    params:
        config=job_config(*MODEL, *FIGURES, "sec3", "solver", sets=figure_sets(config)),
    script:
        "../scripts/model_entries.py"


rule errata_report:
    """The errata report in three forms, and the impact of every erratum at the paper's sets with the
    Sec. 4 parameter audit (impact.json: one job, as the report is its one reader; memoized, so that
    an edit of a note or of the report's code re-uses it: grainbreak.audit.impact_memo).
    """
    input:
        checks="results/errata/checks.json",
        claims="results/errata/claims.json",
        parameters=f"{PAPER}/parameters.yaml",
        symbols=f"{PAPER}/symbols.yaml",
        derived=rules.codegen.output.code,
        printed=rules.printed_closed_form.output.code,
        model=rules.model_entries.output[0],
        fig5="results/data/fig5.json",
        fig6="results/data/fig6.json",
        fig7="results/data/fig7.json",
        work_precision="results/benchmarks/work_precision.json",
        work_precision_png="results/benchmarks/work_precision.png",
        stress_test="results/benchmarks/stress_test.json",
        robustness=ROBUSTNESS_REPORT,
        code=code("errata_report.py"),
    output:
        impact="results/errata/impact.json",
        json="results/errata/errata.json",
        md=report(
            "results/errata/errata.md", caption=caption("errata"), category="Errata"
        ),
        html=report(
            "results/errata/errata.html", caption=caption("errata"), category="Errata"
        ),
    log:
        "results/logs/errata_report.log",
    benchmark:
        "results/benchmarks/rules/errata_report.tsv"
    priority: 10  # on the critical path of a cold build (check_equations -> report -> notebook)
    conda:
        "../envs/grainbreak.yaml"
    params:
        config=job_config(
            *MODEL,
            *FIGURES,
            "sec3",
            "solver.rotations",
            "solver.dmax_over_delta_b",
            "solver.steps",
            sets=figure_sets(config),
        ),
    script:
        "../scripts/errata_report.py"
