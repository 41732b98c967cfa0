"""The general part of the Findings (weak drag, strong drag, fit convergence): the same for
every study, so taken from the shared cache, and computed into it when it has none."""


def main(smk) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    from arcmax.job import start_job

    start_job(smk)

    from pathlib import Path

    from arcmax.science.findings import cached_general, general_key

    out = Path(smk.output.text).parent
    _, reused = cached_general(out, smk.params.cache)
    where = Path(smk.params.cache) / general_key()
    print(f"general findings {'reused from' if reused else 'computed into'} {where}")


if __name__ == "__main__":
    main(snakemake)  # noqa: F821
