"""Figure 8, theta* against beta, the theta*(p, beta) map, arc vs range optimum, and the
maxima table as HTML for the report, from the maxima table."""

from pathlib import Path


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    from arcmax.job import start_job

    start_job(smk)

    import pandas as pd

    from arcmax.io import write_text
    from arcmax.plots import maxima_html, save_all, summary_figures

    maxima = pd.read_parquet(smk.input.maxima)
    stems = list(getattr(smk.params, "stems", None) or [])
    if not stems:  # the stems of this rule's PNG outputs
        stems = list(dict.fromkeys(Path(path).stem for path in smk.output.png))
    figures = summary_figures(maxima, stems)
    save_all(figures, [*smk.output.png, *smk.output.pdf])
    print(f"wrote {len(figures)} figures")
    table = getattr(smk.output, "table", None)
    if table:
        write_text(maxima_html(maxima, title=f"Maxima of study {smk.wildcards.study}"), table)
        print(f"wrote {table}")


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
