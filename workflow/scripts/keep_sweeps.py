"""Write the kept points' rows of one full sweep shard (rule keep_sweeps)."""


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    from arcmax.job import start_job

    start_job(smk)

    from arcmax.data.compute import write_kept_sweep
    from arcmax.study import make_point

    kept = [make_point(smk.wildcards.model, *row) for row in smk.params.kept]
    write_kept_sweep(smk.input[0], smk.output[0], kept, smk.params.g, smk.params.angles_deg)
    print(f"kept {len(kept)} point(s) of {smk.input[0]}")


main(snakemake)  # noqa: F821
