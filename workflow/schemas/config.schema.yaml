$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  Configuration of an arcmax study: a grid of (model, n, v0, p) points, the swept launch
  angles, the polynomial fits and the figures.  Checked by workflow/rules/common.smk before any
  job starts; arcmax.study adds the checks a schema cannot express.
type: object
additionalProperties: false
properties:
  study:
    type: string
    description: >-
      Name of the study; outputs go to results/<study>/ and results/<study>.tar.gz.  A plain
      name: a letter or digit, then letters, digits, '_' or '-' (the whole string must match;
      a trailing newline is refused).  It must be short enough that every path the study
      writes fits the file system's limits (255 bytes a name, 4096 a path), which arcmax.study
      checks before any job runs.
    pattern: "^[A-Za-z0-9][A-Za-z0-9_-]*$"
    default: paper
  g:
    type: number
    description: >-
      Gravitational acceleration, m/s^2: 9.81 for a study in SI units.  The default, 1, is
      the paper's dimensionless units (v0 = g = 1 set the scale, and n is then beta).
    exclusiveMinimum: 0
    default: 1.0
  shard_size:
    type: integer
    description: >-
      Grid points per sweep job, as a target: each model's points are hashed into a power of
      two of shards at or above points / shard_size, at most 8192 a model (four-digit shard
      ids).  Lower it for more, smaller jobs (e.g. on a cluster).
    minimum: 1
    default: 800
  keep_sweeps:
    type: integer
    description: >-
      Which grid points' sweeps (one row per angle, most of a study's disk) stay in
      results/<study>/sweeps/ after the run: 1 keeps every point's; k > 1 keeps those of
      every k-th grid point (positions 0, k, 2k, ... of the grid's order, that of
      maxima.parquet); 0 keeps none.  The optima, fits, maxima, figures and Findings are
      always of every point: the sweep jobs write the full sweeps to results/<study>/temp/,
      and Snakemake deletes them once those have been made (and makes the ones a later
      rerun needs again).  For map-scale studies.
    minimum: 0
    default: 1
  grid:
    type: object
    description: >-
      Cross product of the axes below.  Give model, v0, and exactly one of n or beta (for
      models with drag), and p for model power.  A vacuum row ignores n and beta (one point
      per v0, n = 0); p applies to model power only (linear and quadratic have p = 1 and 2).
      Every axis is a list or a range {start, stop, num, scale}; values are rounded to 12
      significant digits, and values that round to the same number are an error.  A study
      file that gives grid (or grid_sheet) replaces the grid of config/config.yaml as a whole;
      grid keys are never merged.  No axis has a default.
    additionalProperties: false
    properties:
      model:
        type: array
        description: Drag models.
        items:
          type: string
          enum: [vacuum, linear, quadratic, power]
        uniqueItems: true
      n:
        type: [array, object]
        description: >-
          Drag strengths n >= 0 in F/m = -n |v|^(p-1) v (1/s for linear, 1/m for quadratic,
          m^(1-p) s^(p-2) in general: one n is another medium at each p, so a study over
          several p is given in beta, and a grid that crosses p with fixed n warns).  Either a list of values or a range mapping {start, stop, num, scale}
          (num values from start to stop, both included).
        items:
          type: number
          minimum: 0
        uniqueItems: true
        additionalProperties: false
        required: [start, stop, num]
        properties:
          start:
            type: number
            description: First value of the range.
            minimum: 0
          stop:
            type: number
            description: Last value of the range (included), >= start.
            minimum: 0
          num:
            type: integer
            description: Number of values, >= 1 (1 needs stop = start).
            minimum: 1
          scale:
            type: string
            description: >-
              Spacing of the range: linear (equal steps, the default) or log (equal
              ratios; needs start > 0).  (No schema default: Snakemake's default filling
              would write it into list axes too.)
            enum: [linear, log]
      beta:
        type: [array, object]
        description: >-
          Drag numbers beta = n v0^p / g >= 0, instead of n: each point gets n = beta g / v0^p
          (the axis of an exponent study: beta, not n, decides the optimum at every p).  At most arcmax.params.BETA_MAX.  Either a list of values or a range mapping {start, stop, num, scale}
          (num values from start to stop, both included).
        items:
          type: number
          minimum: 0
        uniqueItems: true
        additionalProperties: false
        required: [start, stop, num]
        properties:
          start:
            type: number
            description: First value of the range.
            minimum: 0
          stop:
            type: number
            description: Last value of the range (included), >= start.
            minimum: 0
          num:
            type: integer
            description: Number of values, >= 1 (1 needs stop = start).
            minimum: 1
          scale:
            type: string
            description: >-
              Spacing of the range: linear (equal steps, the default) or log (equal
              ratios; needs start > 0).  (No schema default: Snakemake's default filling
              would write it into list axes too.)
            enum: [linear, log]
      v0:
        type: [array, object]
        description: >-
          Launch speeds v0 > 0, m/s.  Either a list of values or a range mapping {start, stop, num, scale}
          (num values from start to stop, both included).
        items:
          type: number
          exclusiveMinimum: 0
        uniqueItems: true
        additionalProperties: false
        required: [start, stop, num]
        properties:
          start:
            type: number
            description: First value of the range.
            exclusiveMinimum: 0
          stop:
            type: number
            description: Last value of the range (included), >= start.
            exclusiveMinimum: 0
          num:
            type: integer
            description: Number of values, >= 1 (1 needs stop = start).
            minimum: 1
          scale:
            type: string
            description: >-
              Spacing of the range: linear (equal steps, the default) or log (equal
              ratios; needs start > 0).  (No schema default: Snakemake's default filling
              would write it into list axes too.)
            enum: [linear, log]
      p:
        type: [array, object]
        description: >-
          Velocity exponents of model power, 0.25 <= p <= 4 (arcmax.params.P_RANGE).  Either a list of values or a range mapping {start, stop, num, scale}
          (num values from start to stop, both included).
        items:
          type: number
          exclusiveMinimum: 0
        uniqueItems: true
        additionalProperties: false
        required: [start, stop, num]
        properties:
          start:
            type: number
            description: First value of the range.
            exclusiveMinimum: 0
          stop:
            type: number
            description: Last value of the range (included), >= start.
            exclusiveMinimum: 0
          num:
            type: integer
            description: Number of values, >= 1 (1 needs stop = start).
            minimum: 1
          scale:
            type: string
            description: >-
              Spacing of the range: linear (equal steps, the default) or log (equal
              ratios; needs start > 0).  (No schema default: Snakemake's default filling
              would write it into list axes too.)
            enum: [linear, log]
  grid_sheet:
    type: string
    description: >-
      Optional TSV with one row per grid point and columns model, n, v0, p (p may be empty for
      the named models, n for vacuum).  When set it replaces grid.
    minLength: 1
  angles:
    type: object
    description: The swept launch angles in degrees, start to stop (included) in steps of step.
    additionalProperties: false
    required: [start, stop, step]
    properties:
      start:
        type: number
        description: First angle, degrees, in (0, 90].
        exclusiveMinimum: 0
        maximum: 90
      stop:
        type: number
        description: Last angle, degrees, in (0, 90], >= start.
        exclusiveMinimum: 0
        maximum: 90
      step:
        type: number
        description: Step, degrees, > 0; stop - start must be a whole number of steps.
        exclusiveMinimum: 0
    default:
      start: 1.8
      stop: 81.0
      step: 0.9
  fit:
    type: object
    description: Polynomial fits of arc length against launch angle (radians).
    additionalProperties: false
    properties:
      degrees:
        type: array
        description: Polynomial degrees, each >= 1 and below the number of swept angles.
        items:
          type: integer
          minimum: 1
        minItems: 1
        uniqueItems: true
        default: [3, 5, 8]
    default: {}
  plots:
    type: object
    description: Figures.
    additionalProperties: false
    properties:
      trajectory_angles:
        type: array
        description: Launch angles of the trajectory figures, degrees, in (0, 90], each once.
        items:
          type: number
          exclusiveMinimum: 0
          maximum: 90
        minItems: 1
        uniqueItems: true
        default: [30, 48, 66, 84]
      featured:
        type: object
        description: >-
          The point of each medium drawn in the single-point figures (Figs. 2-7 and 9): the
          points at this n (or beta) and v0, one per drag model (one per p for model power, at
          most 3 exponents: the first, a middle and the last).
          A medium with no point there is left out of those figures, with a warning naming
          them.  By default the first n (or beta) and the first v0 of grid; with grid_sheet,
          the first row of each medium.
        additionalProperties: false
        required: [v0]
        properties:
          n:
            type: number
            description: Drag strength of the featured points (give n or beta).
            minimum: 0
          beta:
            type: number
            description: Drag number of the featured points (give n or beta).
            minimum: 0
          v0:
            type: number
            description: Launch speed of the featured points, m/s.
            exclusiveMinimum: 0
    default: {}
