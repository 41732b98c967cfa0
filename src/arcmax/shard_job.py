"""The ``sweep_shard`` job: sweep one shard of grid points and refine their optima.

``workflow/scripts/sweep_shard.py`` only calls :func:`sweep_shard`: Snakemake reruns every
shard when that script's file is newer than the shards, whatever the edit, so the work lives
here, where a change reruns the shards through the engine digest among the rule's params
(:mod:`arcmax.provenance`).  Lean on purpose: the engine and pyarrow, never pandas or
matplotlib.
"""

from __future__ import annotations

import time
from typing import Any


def sweep_shard(smk: Any) -> None:
    """Run the job described by the ``snakemake`` object ``smk``."""
    from arcmax.job import start_job

    start_job(smk)

    from arcmax.data.compute import write_shard
    from arcmax.study import make_point

    model, shard = smk.wildcards.model, smk.wildcards.shard
    # [n, v0, p], and the configured beta as a fourth value where the grid is in beta.
    points = [make_point(model, *row[:3]) for row in smk.params.points]
    betas = [row[3] for row in smk.params.points] if smk.params.points[0][3:] else None
    angles = smk.params.angles_deg
    print(
        f"shard {model}/{shard}: {len(points)} points x {len(angles)} angles, g = {smk.params.g!r}"
    )
    print(f"computed by {smk.params.engine}")
    start = time.perf_counter()

    def progress(done: int, total: int) -> None:
        print(f"{done}/{total} points done ({time.perf_counter() - start:.1f} s)")

    write_shard(
        model,
        shard,
        points,
        smk.params.g,
        angles,
        smk.output.sweep,
        smk.output.optima,
        progress=progress,
        betas=betas,
    )
    print("done")
