rule manifest:
    """results/manifest.json: every file under results/ with its sha256; the timings flagged by name.
    Its inputs are every other target of `rule all` (read when the DAG is built), so it runs last.
    """
    input:
        targets=lambda wildcards: [
            f for f in rules.all.input if f != "results/manifest.json"
        ],
        code=code("manifest.py"),
    output:
        "results/manifest.json",
    log:
        "results/logs/manifest.log",
    benchmark:
        "results/benchmarks/rules/manifest.tsv"
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/manifest.py"
