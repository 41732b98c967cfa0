"""Pack the study as a Workflow Run RO-Crate: results, config, software, data card, workflow."""

import os


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    from arcmax.job import start_job

    start_job(smk)

    from arcmax.data.archive import build_study_archive

    # Every named input but the workflow's source is a result file
    # (get_archive_inputs in common.smk: sweeps, optima, fits, maxima, figures, ...).
    files = [
        path
        for key, paths in smk.input.items()
        if key != "sources"
        for path in ([paths] if isinstance(paths, str) else paths)
    ]
    build_study_archive(
        smk.output[0],
        root=smk.params.root,
        files=files,
        config=smk.params.config,
        sources=list(smk.input.sources),
        source_root=os.path.dirname(smk.input.sources[0]),  # the root Snakefile's folder
    )
    print(f"archived {len(files)} result files and the workflow into {smk.output[0]}")


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
