rule archive:
    input:
        f"{RESULTS}.tar.gz",


rule build_archive:
    input:
        unpack(get_archive_inputs),
        sources=get_workflow_sources,
    output:
        "results/{study}.tar.gz",
    log:
        "logs/{study}/build_archive.log",
    conda:
        "../envs/arcmax.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        config=get_resolved_config,
        root="results/{study}",
    script:
        "../scripts/build_archive.py"
