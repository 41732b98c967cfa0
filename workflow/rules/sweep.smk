rule sweep_shard:
    output:
        sweep=SWEEP_OUTPUT,
        optima="results/{study}/optima/model={model}/shard-{shard}.parquet",
    log:
        "logs/{study}/sweep_shard/model={model}/shard-{shard}.log",
    benchmark:
        "logs/{study}/sweep_shard/model={model}/shard-{shard}.benchmark.tsv"
    priority: 3
    conda:
        "../envs/arcmax.yaml"
    threads: 1
    resources:
        mem_mb=get_shard_mem_mb,
        runtime=get_shard_runtime,
    params:
        points=get_shard_points,
        angles_deg=get_angles_deg,
        g=STUDY.g,
        engine=ENGINE_ID,
    script:
        "../scripts/sweep_shard.py"
