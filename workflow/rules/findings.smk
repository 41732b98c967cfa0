# The Findings section: weak-drag law, strong-drag asymptotics and fit convergence (the
# general results, the same for every study, computed once per arcmax version into
# results/_shared/findings/<key>/ and copied from there), then range beside arc length and
# the theta*(p, beta) formula on the study's own maxima; part of every study's default
# targets and archive (common.smk: get_findings).


rule findings_general:
    output:
        text="results/{study}/findings/general.md",
        tables=[
            f"results/{{study}}/findings/{name}"
            for name in GENERAL_FILES
            if name.endswith(".csv")
        ],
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
        "logs/{study}/findings_general.log",
    benchmark:
        "logs/{study}/findings_general.benchmark.tsv"
    priority: 2
    conda:
        "../envs/arcmax.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        cache=SHARED_FINDINGS,
    script:
        "../scripts/findings_general.py"


rule findings:
    input:
        maxima="results/{study}/maxima.parquet",
        general="results/{study}/findings/general.md",
    output:
        md="results/{study}/findings/findings.md",
        rst=report(
            "results/{study}/findings/findings.rst",
            caption="../report/findings.rst",
            category="Findings",
            labels={"table": "Findings: weak drag, strong drag, range, fits, formula"},
        ),
        tables=[
            f"results/{{study}}/findings/{name}"
            for name in STUDY_FINDINGS
            if name.endswith(".csv")
        ],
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
