"""Fit polynomials of the configured degrees to every sweep."""


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    from arcmax.job import start_job

    start_job(smk)

    from arcmax.data.columns import field_metadata
    from arcmax.data.shards import iter_shards
    from arcmax.data.study_tables import FIT_SWEEP_COLUMNS, fit_table
    from arcmax.io import write_table

    shards = iter_shards(
        smk.input.sweeps,
        smk.input.optima,
        smk.params.expected,
        smk.params.g,
        smk.params.angles_deg,
        columns=FIT_SWEEP_COLUMNS,
    )
    fits = fit_table(shards, smk.params.degrees)
    write_table(fits, smk.output.parquet, fields=field_metadata("fits", fits.columns))
    write_table(fits, smk.output.csv)
    print(f"fitted {len(fits)} (point, degree) pairs with degrees {smk.params.degrees}")


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
