"""Figures 2-4: trajectories in each medium against vacuum."""


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    from arcmax.job import start_job

    start_job(smk)

    from arcmax.plots import save_all, trajectory_figures
    from arcmax.study import make_point

    media = [make_point(**pt) for pt in smk.params.media]
    figures = trajectory_figures(media, smk.params.g, smk.params.angles_deg)
    save_all(figures, [*smk.output.png, *smk.output.pdf])
    print(f"wrote {len(figures)} figures")


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
