"""Write the study's Findings section from its maxima table, the engine and the general
results (findings_general)."""


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    from arcmax.job import start_job

    start_job(smk)

    from pathlib import Path

    import pandas as pd

    from arcmax.science.findings import build_findings

    maxima = pd.read_parquet(smk.input.maxima)
    out = Path(smk.output.md).parent
    general = Path(smk.input.general).read_text(encoding="utf-8")
    print(build_findings(maxima, out, study=smk.wildcards.study, general=general))


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
