"""The study's datasets: their columns, the shard files, the study-wide tables and archives.

One job per module, each importing only those above it:

- :mod:`~arcmax.data.columns`: the column table (name, dtype, unit, meaning), the tables'
  column lists; everything that documents a column reads it from here (the type is
  :mod:`~arcmax.data.column_type`, the Findings' columns :mod:`~arcmax.data.findings_columns`);
- :mod:`~arcmax.data.shards`: shard files: their metadata, writing, reading and checking;
- :mod:`~arcmax.data.compute`: computing a shard (the engine and the optimiser);
- :mod:`~arcmax.data.study_tables`: the ``maxima`` and ``fits`` tables;
- :mod:`~arcmax.data.consistency`: whether a study's files agree with its config;
- :mod:`~arcmax.data.stale`: removing the files a changed grid no longer makes;
- :mod:`~arcmax.data.container`: the deterministic ``.tar.gz`` with its manifest;
- :mod:`~arcmax.data.datacard`, :mod:`~arcmax.data.crate`, :mod:`~arcmax.data.archive`: a
  study archive's README, its RO-Crate metadata, and the study archive's assembly; the
  crate's parts are :mod:`~arcmax.data.crate_params` (the workflow's parameters),
  :mod:`~arcmax.data.file_entities` (what it says of each file),
  :mod:`~arcmax.data.citation` (the paper), :mod:`~arcmax.data.slurm` (where the run ran)
  and :mod:`~arcmax.data.build_time` (``SOURCE_DATE_EPOCH``);
- :mod:`~arcmax.data.verify`: checking an archive without extracting it.

Nothing is imported here, so a job pays only for the modules it uses.
"""
