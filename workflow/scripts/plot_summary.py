"""Figure 8 and theta* against beta, from the maxima table."""

import sys


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    sys.stdout = sys.stderr = open(smk.log[0], "w", buffering=1)

    from arcmax.io import exit_on_sigterm

    exit_on_sigterm()

    import pandas as pd

    from arcmax.plots import save_all, summary_figures

    figures = summary_figures(pd.read_parquet(smk.input.maxima))
    save_all(figures, [*smk.output.png, *smk.output.pdf])
    print(f"wrote {len(figures)} figures")


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
