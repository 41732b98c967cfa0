# A study with keep_sweeps other than 1 (workflow/schemas/config.schema.yaml) keeps the sweeps
# of only some points: each sweep job writes its full sweep as a temporary file under
# results/<study>/temp/, which the fits, maxima and figures read, and this rule writes the
# kept points' rows to results/<study>/sweeps/.  Included only for such a study, where no
# other rule makes those files.


rule keep_sweeps:
    input:
        "results/{study}/temp/sweeps/model={model}/shard-{shard}.parquet",
    output:
        "results/{study}/sweeps/model={model}/shard-{shard}.parquet",
    log:
        "logs/{study}/keep_sweeps/model={model}/shard-{shard}.log",
    localrule: True
    conda:
        "../envs/arcmax.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        kept=get_kept_points,
        angles_deg=get_angles_deg,
        g=STUDY.g,
    script:
        "../scripts/keep_sweeps.py"
