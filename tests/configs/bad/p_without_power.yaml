# Bad config: exponents p for a grid without model power, where they would have no effect.
grid:
  model: [linear, quadratic]
  n: [1.0]
  v0: [1.0]
  p: [1.5, 3.0]
