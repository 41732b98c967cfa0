"""Figures 5-7 and 9: arc length against launch angle, and the polynomial fits."""


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    from arcmax.job import start_job

    start_job(smk)

    from arcmax.data.shards import read_points
    from arcmax.plots import arc_length_figures, save_all
    from arcmax.study import make_point

    media = [make_point(**pt) for pt in smk.params.media]
    sweeps, optima = read_points(
        media,
        smk.input.sweeps,
        smk.input.optima,
        smk.params.expected,
        smk.params.g,
        smk.params.angles_deg,
    )
    figures = arc_length_figures(media, smk.params.g, sweeps, optima, smk.params.degrees)
    save_all(figures, [*smk.output.png, *smk.output.pdf])
    print(f"wrote {len(figures)} figures")


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
