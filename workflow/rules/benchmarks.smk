rule mp_reference:
    """The derived functions in mpmath: the 50-digit reference through the same equations."""
    input:
        rules.derive.output.json,
        code=code("mp_reference.py"),
    output:
        "results/derivation/closed_form_mp.py",
    log:
        "results/logs/mp_reference.log",
    benchmark:
        "results/benchmarks/rules/mp_reference.tsv"
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/mp_reference.py"


rule work_precision:
    """Run time against error: closed form, event-driven path, fixed-step solver (timings)."""
    input:
        derived=rules.derive.output.code,
        mp_code=rules.mp_reference.output[0],
        code=code("work_precision.py"),
    output:
        csv="results/benchmarks/work_precision.csv",
        json="results/benchmarks/work_precision.json",
    log:
        "results/logs/work_precision.log",
    benchmark:
        "results/benchmarks/rules/work_precision.tsv"
    conda:
        "../envs/grainbreak.yaml"
    params:
        config=job_config(
            *MODEL,
            "benchmarks.throughput_n",
            "benchmarks.work_precision_set",
            "benchmarks.fixed_step_order_set",
            sets=[
                config["benchmarks"]["work_precision_set"],
                config["benchmarks"]["fixed_step_order_set"],
            ],
        ),
    script:
        "../scripts/work_precision.py"


rule fig_work_precision:
    """The log-log plot of error against run time."""
    input:
        "results/benchmarks/work_precision.json",
        code=code("fig_work_precision.py"),
    output:
        pdf="results/benchmarks/work_precision.pdf",
        png="results/benchmarks/work_precision.png",
    log:
        "results/logs/fig_work_precision.log",
    benchmark:
        "results/benchmarks/rules/fig_work_precision.tsv"
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/fig_work_precision.py"


rule stress_test:
    """float64 against the 50-digit reference over 12 decades of every stiffness ratio, with edges."""
    input:
        derived=rules.derive.output.code,
        mp_code=rules.mp_reference.output[0],
        code=code("stress_test.py"),
    output:
        json="results/benchmarks/stress_test.json",
        timing="results/benchmarks/stress_test_timing.json",
    log:
        "results/logs/stress_test.log",
    benchmark:
        "results/benchmarks/rules/stress_test.tsv"
    conda:
        "../envs/grainbreak.yaml"
    threads: 2
    params:
        config=job_config(
            *MODEL,
            "benchmarks.stress_test_n",
            "benchmarks.seed",
            "benchmarks.stress_test_sets",
            sets=config["benchmarks"]["stress_test_sets"],
        ),
    script:
        "../scripts/stress_test.py"
