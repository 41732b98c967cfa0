"""Sweep one shard of grid points over the configured angles and refine their optima.

The work is arcmax.shard_job.sweep_shard.  This file stays this short because Snakemake
reruns every shard when it is newer than the shards, whatever the edit; a change of the
package's engine reruns them through the rule's `engine` param instead.
"""

from arcmax.shard_job import sweep_shard

sweep_shard(snakemake)  # noqa: F821
