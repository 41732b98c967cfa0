# The map of theta*(p, beta): the launch angle that maximises the arc length over the drag
# exponent p and the drag number beta = n v0^p / g, the number that decides it.  Run it with
#   uv run snakemake --cores 2 --configfile config/studies/map.yaml
# Keys not given here come from config/config.yaml (Snakemake merges the two); see that file
# for what every key means.  61 x 101 = 6,161 grid points at 180 angles: 8 sweep jobs of
# about 770 points (shard_size 800 asks for 8; shards come in powers of two), then the
# study-wide jobs.  Fig. 11 is the map itself.

# Outputs go to results/map/.
study: map

# Gravity, m/s^2, and one launch speed: with v0 = g = 1 the drag strength n equals beta.
g: 1.0

grid:
  # Power-law drag F/m = -n |v|^(p-1) v, any exponent.
  model: [power]
  # p from 0.25 to 4 in steps of 1/16 (61 values): 1 (linear) and 2 (quadratic) are on the
  # grid, at the 13th and 29th value.
  p: {start: 0.25, stop: 4.0, num: 61}
  # beta from 1e-3 to 1e3, log-spaced, 101 values (1 is the 51st); n = beta g / v0^p.
  beta: {start: 1.0e-3, stop: 1000.0, num: 101, scale: log}
  # Launch speed, m/s.
  v0: [1.0]

# Launch angles from 0.5 to 90 degrees in steps of 0.5 (180 angles): under strong drag the
# optimum climbs towards the vertical.
angles:
  start: 0.5
  stop: 90.0
  step: 0.5

# Polynomial degrees fitted to each sweep.
fit:
  degrees: [3, 5, 8]

plots:
  # The single-point figures show beta = 1 (n = 1, v0 = 1) at three exponents: the first,
  # the middle and the last value of p (0.25, 2.125 and 4).
  featured: {n: 1.0, v0: 1.0}
