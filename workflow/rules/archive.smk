import os

from arcmax.data.archive import source_files


rule archive:
    input:
        f"{RESULTS}.tar.gz",


# What it takes to run the study again, archived under source/ (arcmax.data.archive.
# source_files): relative to the working directory, so that a moved or copied project records
# the same inputs.
WORKFLOW_SOURCES = [
    os.path.relpath(path)
    for path in source_files(workflow.basedir, STUDY.config.get("grid_sheet"))
]


rule build_archive:
    input:
        unpack(get_archive_inputs),
        sources=WORKFLOW_SOURCES,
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
