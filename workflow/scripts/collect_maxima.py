"""Collect one row per grid point: refined optimum, grid maximum and fit maxima."""


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    from arcmax.job import start_job

    start_job(smk)

    from arcmax.data.columns import field_metadata
    from arcmax.data.shards import iter_shards
    from arcmax.data.study_tables import MAXIMA_SWEEP_COLUMNS, maxima_table
    from arcmax.io import write_table

    shards = iter_shards(
        smk.input.sweeps,
        smk.input.optima,
        smk.params.expected,
        smk.params.g,
        smk.params.angles_deg,
        columns=MAXIMA_SWEEP_COLUMNS,
    )
    maxima = maxima_table(shards, smk.params.degrees)
    write_table(maxima, smk.output.parquet, fields=field_metadata("maxima", maxima.columns))
    write_table(maxima, smk.output.csv)
    print(f"{len(maxima)} grid points from {len(smk.input.sweeps)} shards")
    print(maxima.head(50).to_string())


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
