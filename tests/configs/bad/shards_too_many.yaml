# Bad config: a shard_size that would cut a model into more shards than four-digit ids allow
# (9000 points at shard_size 1: 16384 shards).
shard_size: 1
grid:
  model: [linear]
  n: {start: 0.0, stop: 1.0, num: 9000}
  v0: [1.0]
