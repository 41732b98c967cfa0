"""Pack the study's results, resolved config, software versions and data card."""

import sys


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    sys.stdout = sys.stderr = open(smk.log[0], "w", buffering=1)

    from arcmax.io import exit_on_sigterm

    exit_on_sigterm()

    from arcmax.archive import build_study_archive

    groups = ("sweeps", "optima", "fits", "maxima", "figures")
    files = [path for key in groups for path in smk.input[key]]
    build_study_archive(
        smk.output[0],
        root=smk.params.root,
        files=files,
        config=smk.params.config,
        lockfile=smk.input.lock,
    )
    print(f"archived {len(files)} result files into {smk.output[0]}")


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
