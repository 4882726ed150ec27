rule robustness_chunk:
    """One chunk of the robustness sample: every verdict at each of its points."""
    input:
        claims=f"{PAPER}/claims.yaml",
        derived=rules.derive.output.code,
        printed=rules.printed_closed_form.output.code,
        code=code("robustness_chunk.py"),
    output:
        "results/robustness/chunks/{chunk}.json",
    log:
        "results/logs/robustness/chunk_{chunk}.log",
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
        derived=rules.derive.output.code,
        printed=rules.printed_closed_form.output.code,
        code=code("robustness_merge.py"),
    output:
        json="results/robustness/robustness.json",
        csv="results/robustness/robustness.csv",
        pdf="results/robustness/robustness.pdf",
        png="results/robustness/robustness.png",
    log:
        "results/logs/robustness/merge.log",
    conda:
        "../envs/grainbreak.yaml"
    resources:
        mem_mb=1000,
        runtime=60,
    params:
        config=job_config(
            *MODEL, *FIGURES, "sec3", "solver", "robustness", sets=figure_sets(config)
        ),
    script:
        "../scripts/robustness_merge.py"
