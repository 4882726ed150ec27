rule derive:
    """Symbolic derivation from geometry and contact laws -> the artefact (JSON + LaTeX).  One thread (with
    the canonical form taken by factor alone, a process pool for the energy-balance blocks no longer
    paid): the other core builds the printed closed form, the curve fit and the DEM run meanwhile.
    """
    input:
        code=code("derive.py"),
    output:
        json="results/derivation/derivation.json",
        tex="results/derivation/derivation.tex",
    log:
        "results/logs/derive.log",
    benchmark:
        "results/benchmarks/rules/derive.tsv"
    priority: 20  # everything but the printed closed form waits for it
    conda:
        "../envs/grainbreak.yaml"
    threads: 1
    script:
        "../scripts/derive.py"


rule codegen:
    """Numerical code generated from the derivation artefact (numpy, and mpmath: the 50-digit
    reference), both from one common-subexpression pass.  Its own job so that the equation check, which
    reads only the artefact, starts as soon as the artefact is written: on two cores the code generation
    then runs in the slot the first jobs leave free."""
    input:
        json=rules.derive.output.json,
        code=code("codegen.py"),
    output:
        code="results/derivation/closed_form.py",
        mp="results/derivation/closed_form_mp.py",
    log:
        "results/logs/codegen.log",
    benchmark:
        "results/benchmarks/rules/codegen.tsv"
    priority: 20  # every job that evaluates the derived closed form waits for it
    conda:
        "../envs/grainbreak.yaml"
    threads: 1
    script:
        "../scripts/codegen.py"


rule printed_closed_form:
    """The paper's printed closed forms (34)-(37), (41), (43) as numerical code."""
    input:
        equations=[eq_file(e) for e in PRINTED_USED],
        symbols=f"{PAPER}/symbols.yaml",
        code=code("printed.py"),
    output:
        json="results/paper/printed.json",
        tex="results/paper/printed.tex",
        code="results/paper/printed_closed_form.py",
    log:
        "results/logs/printed_closed_form.log",
    benchmark:
        "results/benchmarks/rules/printed_closed_form.tsv"
    priority: 8  # right after the derivation: the checks, figures and impact need it
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/printed.py"
