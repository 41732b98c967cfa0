"""Figures 2-4: trajectories in each medium against vacuum."""

import sys


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    sys.stdout = sys.stderr = open(smk.log[0], "w", buffering=1)

    from arcmax.io import exit_on_sigterm

    exit_on_sigterm()

    from arcmax.plots import save_all, trajectory_figures
    from arcmax.study import make_point

    media = [make_point(**pt) for pt in smk.params.media]
    figures = trajectory_figures(media, smk.params.g, smk.params.angles_deg)
    save_all(figures, [*smk.output.png, *smk.output.pdf])
    print(f"wrote {len(figures)} figures")


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
