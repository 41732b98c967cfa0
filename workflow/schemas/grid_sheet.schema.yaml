$schema: "https://json-schema.org/draft/2020-12/schema"
description: One row of a grid sheet (grid_sheet), i.e. one grid point.
type: object
additionalProperties: false
required: [model, v0]
properties:
  model:
    type: string
    description: Drag model.
    enum: [vacuum, linear, quadratic, power]
  n:
    type: number
    description: Drag strength, >= 0 (ignored for vacuum).
    minimum: 0
  v0:
    type: number
    description: Launch speed, m/s, > 0.
    exclusiveMinimum: 0
  p:
    type: number
    description: Velocity exponent, > 0 (required for power; 1 or 2 or empty for the named models).
    exclusiveMinimum: 0
