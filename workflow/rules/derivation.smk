rule derive:
    """Symbolic derivation from geometry and contact laws; numerical code generated from it."""
    input:
        code=code("derive.py"),
    output:
        json="results/derivation/derivation.json",
        tex="results/derivation/derivation.tex",
        code="results/derivation/closed_form.py",
    log:
        "results/logs/derive.log",
    benchmark:
        "results/benchmarks/rules/derive.tsv"
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/derive.py"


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
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/printed.py"
