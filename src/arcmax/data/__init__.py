"""The study's datasets: their columns, the shard files, the study-wide tables and archives.

One job per module, each importing only those above it:

- :mod:`~arcmax.data.columns`: the column table (name, dtype, unit, meaning), the tables'
  column lists; everything that documents a column reads it from here;
- :mod:`~arcmax.data.shards`: shard files: their metadata, writing, reading and checking;
- :mod:`~arcmax.data.compute`: computing a shard (the engine and the optimiser);
- :mod:`~arcmax.data.study_tables`: the ``maxima`` and ``fits`` tables;
- :mod:`~arcmax.data.consistency`: whether a study's files agree with its config;
- :mod:`~arcmax.data.stale`: removing the files a changed grid no longer makes;
- :mod:`~arcmax.data.container`: the deterministic ``.tar.gz`` with its manifest;
- :mod:`~arcmax.data.datacard`, :mod:`~arcmax.data.crate`, :mod:`~arcmax.data.archive`: a
  study archive's README, its RO-Crate metadata, and the study archive's assembly;
- :mod:`~arcmax.data.verify`: checking an archive without extracting it.

Nothing is imported here, so a job pays only for the modules it uses.
"""
