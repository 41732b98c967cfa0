rule plot_trajectories:
    output:
        png=get_report_figures("plot_trajectories"),
        pdf=get_pdf_figures("plot_trajectories"),
    log:
        "logs/{study}/plot_trajectories.log",
    benchmark:
        "logs/{study}/plot_trajectories.benchmark.tsv"
    priority: 0
    conda:
        "../envs/arcmax.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        media=get_media,
        g=STUDY.g,
        angles_deg=list(STUDY.trajectory_angles_deg),
    script:
        "../scripts/plot_trajectories.py"


rule plot_arc_lengths:
    input:
        sweeps=get_media_sweeps,
        optima=get_media_optima,
    output:
        png=get_report_figures("plot_arc_lengths"),
        pdf=get_pdf_figures("plot_arc_lengths"),
    log:
        "logs/{study}/plot_arc_lengths.log",
    benchmark:
        "logs/{study}/plot_arc_lengths.benchmark.tsv"
    priority: 2
    conda:
        "../envs/arcmax.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        media=get_media,
        expected=get_media_expected,
        angles_deg=get_angles_deg,
        g=STUDY.g,
        degrees=get_fit_degrees,
    script:
        "../scripts/plot_arc_lengths.py"


rule plot_summary:
    input:
        maxima="results/{study}/maxima.parquet",
    output:
        png=get_report_figures("plot_summary"),
        pdf=get_pdf_figures("plot_summary"),
        table=report(
            "results/{study}/maxima.html",
            caption="../report/maxima.rst",
            category="Tables",
            labels={"table": "Maxima: the optimum of every grid point, with units"},
        ),
    log:
        "logs/{study}/plot_summary.log",
    benchmark:
        "logs/{study}/plot_summary.benchmark.tsv"
    priority: 1
    conda:
        "../envs/arcmax.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        stems=get_summary_stems,
    script:
        "../scripts/plot_summary.py"
