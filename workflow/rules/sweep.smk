rule sweep_angles:
    output:
        sweep="results/{study}/sweeps/model={model}/n={n}/v0={v0}/p={p}/sweep.parquet",
        optimum="results/{study}/optima/model={model}/n={n}/v0={v0}/p={p}/optimum.json",
    log:
        "logs/{study}/sweep_angles/model={model}/n={n}/v0={v0}/p={p}.log",
    priority: 3
    conda:
        "../envs/arcmax.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=10,
    params:
        point=get_point,
        angles_deg=get_angles_deg,
    script:
        "../scripts/sweep_angles.py"
