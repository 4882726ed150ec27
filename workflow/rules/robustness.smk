rule robustness_chunk:
    """One chunk of the robustness sample: every verdict at each of its points."""
    input:
        claims=f"{PAPER}/claims.yaml",
        derived=rules.codegen.output.code,
        printed=rules.printed_closed_form.output.code,
        code=code("robustness_chunk.py"),
    output:
        "results/robustness/chunks/{chunk}.json",
    log:
        "results/logs/robustness/chunk_{chunk}.log",
    benchmark:
        "results/benchmarks/rules/robustness/chunk_{chunk}.tsv"
    wildcard_constraints:
        chunk=r"\d+",
    conda:
        "../envs/grainbreak.yaml"
    resources:
        mem_mb=1000,
        runtime=60,
    params:
        config=job_config(
            *MODEL,
            *FIGURES,
            "sec3",
            "solver",
            "claims",
            *ROBUSTNESS_SAMPLE,
            sets=figure_sets(config),
        ),
    script:
        "../scripts/robustness_chunk.py"


rule robustness_merge:
    """The robustness study: verdicts over the box, its table (json, csv) and figure."""
    input:
        chunks=robustness_chunks,
        claims=f"{PAPER}/claims.yaml",
        derived=rules.codegen.output.code,
        printed=rules.printed_closed_form.output.code,
        code=code("robustness_merge.py"),
    output:
        json="results/robustness/robustness.json",
        csv="results/robustness/robustness.csv",
        pdf="results/robustness/robustness.pdf",
        png="results/robustness/robustness.png",
    log:
        "results/logs/robustness/merge.log",
    benchmark:
        "results/benchmarks/rules/robustness/merge.tsv"
    conda:
        "../envs/grainbreak.yaml"
    resources:
        mem_mb=1000,
        runtime=60,
    params:
        config=job_config(
            *MODEL,
            *FIGURES,
            "sec3",
            "solver",
            "claims",
            "robustness",
            sets=figure_sets(config),
        ),
    script:
        "../scripts/robustness_merge.py"


rule robustness:
    """Target: the robustness study alone (results/robustness/), whether or not the default build has it."""
    input:
        rules.robustness_merge.output,
