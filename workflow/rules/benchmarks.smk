rule work_precision:
    """Run time against error: closed form, event-driven path, fixed-step solver (timings), and the
    log-log plot of error against run time (redrawn whenever the timings are taken: one job).
    """
    input:
        derived=rules.codegen.output.code,
        mp_code=rules.codegen.output.mp,
        code=code("work_precision.py"),
    output:
        csv="results/benchmarks/work_precision.csv",
        json="results/benchmarks/work_precision.json",
        pdf="results/benchmarks/work_precision.pdf",
        png=report(
            "results/benchmarks/work_precision.png",
            caption=caption("work_precision"),
            category="Benchmarks",
        ),
    log:
        "results/logs/work_precision.log",
    benchmark:
        "results/benchmarks/rules/work_precision.tsv"
    priority: 10  # on the critical path of a cold build (derive -> work_precision -> report)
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


rule stress_test:
    """float64 against the 50-digit reference over 12 decades of every stiffness ratio, with edges."""
    input:
        derived=rules.codegen.output.code,
        mp_code=rules.codegen.output.mp,
        code=code("stress_test.py"),
    output:
        json="results/benchmarks/stress_test.json",
        timing="results/benchmarks/stress_test_timing.json",
    log:
        "results/logs/stress_test.log",
    benchmark:
        "results/benchmarks/rules/stress_test.tsv"
    priority: 9  # the errata report reads it: ready when the equation check ends
    conda:
        "../envs/grainbreak.yaml"
    threads: 1 if config["benchmarks"]["stress_test_n"] <= STRESS_TEST_ONE_CORE_N else 2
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
