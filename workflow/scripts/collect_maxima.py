"""Collect one row per grid point: refined optimum, grid maximum and fit maxima."""

import sys


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    sys.stdout = sys.stderr = open(smk.log[0], "w", buffering=1)

    from arcmax.io import exit_on_sigterm

    exit_on_sigterm()

    from arcmax.datasets import maxima_table, read_points
    from arcmax.io import write_table

    points, sweeps, optima = read_points(smk.params.points, smk.input.sweeps, smk.input.optima)
    maxima = maxima_table(points, smk.params.g, sweeps, optima, smk.params.degrees)
    write_table(maxima, smk.output.parquet)
    write_table(maxima, smk.output.csv)
    print(maxima.to_string())


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
