"""Write the study's Findings section from its maxima table and the engine."""


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    from arcmax.job import start_job

    start_job(smk)

    from pathlib import Path

    import pandas as pd

    from arcmax.science.findings import build_findings

    maxima = pd.read_parquet(smk.input.maxima)
    out = Path(smk.output.md).parent
    print(build_findings(maxima, out, study=smk.wildcards.study))


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
