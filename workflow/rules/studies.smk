rule study_chunk:
    """One chunk of a parameter study (its config entry is a param: editing it re-runs it)."""
    input:
        derived=rules.codegen.output.code,
        code=code("study_chunk.py"),
    output:
        "results/studies/{study}/chunks/{chunk}.json",
        # the job's own wall time, CPU time and peak memory (getrusage): what a cluster job of this
        # size needs (a timing file, named exception of the manifest)
        usage="results/benchmarks/studies/{study}/chunk_{chunk}.json",
    log:
        "results/logs/studies/{study}_{chunk}.log",
    benchmark:
        "results/benchmarks/rules/studies/{study}_{chunk}.tsv"
    wildcard_constraints:
        chunk=r"\d+",
    # the studies come after every job the report and the notebook wait for (priorities 5-20), so they
    # fill the cores at the end of a cold build.  The chunks first among them: a chunked study's merge
    # waits for its chunks, and then (the merges all have the default priority) it is the first merge
    # to start, as Snakemake starts the job with the largest input first; the merges that evaluate their
    # whole study (one chunk) fill the end.  Measured: a merge of chunks started last left a core idle
    # for its whole run, about 3 s of a cold build (README, "Build speed")
    priority: 1
    conda:
        "../envs/grainbreak.yaml"
    resources:
        mem_mb=1000,
        runtime=30,
    params:
        config=study_config,
    script:
        "../scripts/study_chunk.py"


rule study_merge:
    """A study's data, summary and figure."""
    input:
        chunks=study_chunks,
        derived=rules.codegen.output.code,
        code=code("study_merge.py"),
    output:
        csv="results/studies/{study}/data.csv",
        summary="results/studies/{study}/summary.json",
        pdf="results/studies/{study}/figure.pdf",
        png=report(
            "results/studies/{study}/figure.png",
            caption=caption("studies"),
            category="Parameter studies",
            subcategory="{study}",
        ),
        # the merge is the serial part of a chunked study: its time and memory (timing file)
        usage="results/benchmarks/studies/{study}/merge.json",
    log:
        "results/logs/studies/{study}_merge.log",
    benchmark:
        "results/benchmarks/rules/studies/{study}_merge.tsv"
    conda:
        "../envs/grainbreak.yaml"
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        config=study_config,
    script:
        "../scripts/study_merge.py"
