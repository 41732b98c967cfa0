"""Sweep one grid point over the configured angles and find its refined optimum.

Lean on purpose: it imports the engine and pyarrow, never matplotlib.
"""

import sys


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    sys.stdout = sys.stderr = open(smk.log[0], "w", buffering=1)

    from arcmax.io import exit_on_sigterm

    exit_on_sigterm()

    from arcmax.datasets import write_sweep
    from arcmax.study import make_point

    point = smk.params.point
    grid_point = make_point(point["model"], point["n"], point["v0"], point["p"])
    print(f"sweeping {grid_point.partition}, g = {point['g']!r}")
    write_sweep(
        grid_point,
        point["g"],
        smk.params.angles_deg,
        smk.output.sweep,
        smk.output.optimum,
        n_jobs=smk.threads,
    )
    print("done")


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
