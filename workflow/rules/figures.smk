rule fig5_data:
    """Every number Fig. 5 draws: breakage points of both equation sets (no sympy)."""
    input:
        derived=rules.derive.output.code,
        printed=rules.printed_closed_form.output.code,
        code=expand(f"{SRC}/{{m}}.py", m=["closedform", "figures", "params", "yamlio"]),
    output:
        "results/data/fig5.json",
    log:
        "results/logs/fig5_data.log",
    conda:
        "../envs/grainbreak.yaml"
    params:
        fig5=lambda wildcards: config["figures"]["fig5"],
    script:
        "../scripts/fig5_data.py"


rule fig5:
    """Fig. 5: force-displacement, derived vs printed closed forms."""
    input:
        "results/data/fig5.json",
    output:
        pdf="results/figures/fig5.pdf",
        png="results/figures/fig5.png",
    log:
        "results/logs/fig5.log",
    conda:
        "../envs/grainbreak.yaml"
    script:
        "../scripts/fig5.py"
