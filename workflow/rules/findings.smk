# The Findings section: weak-drag law, strong-drag asymptotics, range beside arc
# length, fit convergence and the theta*(p, beta) formula, from the study's maxima and the
# engine; part of every study's default targets and archive (common.smk: get_findings).


rule findings:
    input:
        maxima="results/{study}/maxima.parquet",
    output:
        md="results/{study}/findings/findings.md",
        rst=report(
            "results/{study}/findings/findings.rst",
            caption="../report/findings.rst",
            category="Findings",
            labels={"table": "Findings: weak drag, strong drag, range, fits, formula"},
        ),
        tables=multiext("results/{study}/findings/", *FINDINGS_TABLES),
        weak_drag=report(
            "results/{study}/findings/weak_drag_c1.png",
            caption="../report/findings_figures.rst",
            category="Findings",
            labels={"figure": "Findings: weak-drag slope c1 against the exponent p"},
        ),
        asymptotics=report(
            "results/{study}/findings/asymptotics.png",
            caption="../report/findings_figures.rst",
            category="Findings",
            labels={"figure": "Findings: the optimum under strong drag"},
        ),
        convergence=report(
            "results/{study}/findings/convergence.png",
            caption="../report/findings_figures.rst",
            category="Findings",
            labels={"figure": "Findings: convergence of polynomial fits with degree"},
        ),
    log:
        "logs/{study}/findings.log",
    benchmark:
        "logs/{study}/findings.benchmark.tsv"
    priority: 2
    conda:
        "../envs/arcmax.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    script:
        "../scripts/findings.py"
