$schema: "https://json-schema.org/draft/2020-12/schema"
title: study kind stokes_layer (config/studies/<study>.yaml)
type: object
additionalProperties: false
required: [kind, description, fluid, motion, geometry, time, sweep, references, report]
properties:
  kind: {const: stokes_layer}
  description: {type: string, minLength: 1}
  fluid:
    type: object
    additionalProperties: false
    required: [nu, rho]
    properties:
      nu: {description: "kinematic viscosity [m^2/s]", $ref: "#/$defs/positive_number"}
      rho: {description: "density [kg/m^3]", $ref: "#/$defs/positive_number"}
  motion:
    description: the plate's velocity U cos(omega t) along x
    type: object
    additionalProperties: false
    required: [amplitude, angular_frequency, function, samples_per_period]
    properties:
      amplitude: {description: "U [m/s]", $ref: "#/$defs/positive_number"}
      angular_frequency: {description: "omega [rad/s]", $ref: "#/$defs/positive_number"}
      function:
        description: "OpenFOAM Function1 of the velocity: sine, or table (sampled cosine, linear in between)"
        enum: [sine, table]
      samples_per_period: {description: "table samples per period (a multiple of 4)", type: integer, minimum: 8, multipleOf: 4}
  geometry:
    type: object
    additionalProperties: false
    required: [plate_cells, height_depths, cells_along, thickness_2d_cells, body_mesh_size_cells]
    properties:
      plate_cells: {type: integer, minimum: 1}
      height_depths: {description: "fluid height above the plate in penetration depths", type: number, minimum: 3}
      cells_along: {type: integer, minimum: 1}
      thickness_2d_cells: {$ref: "#/$defs/positive_number"}
      body_mesh_size_cells: {$ref: "#/$defs/positive_number"}
  time:
    type: object
    additionalProperties: false
    required: [periods]
    properties:
      periods: {description: "run length; the last period is compared", type: integer, minimum: 2}
  sweep:
    type: object
    additionalProperties: false
    required: [cells_per_depth, steps_per_period_per_cell, samples_per_period]
    properties:
      cells_per_depth:
        description: cells per penetration depth, coarse to fine; case r<j> is entry j
        type: array
        minItems: 3
        items: {type: integer, minimum: 1}
      steps_per_period_per_cell: {type: integer, minimum: 1}
      samples_per_period: {description: "fields written per period (must divide the steps per period)", type: integer, minimum: 1}
  references:
    type: object
    additionalProperties: false
    required: [expected_order, order_tolerance, max_relative_error]
    properties:
      expected_order: {$ref: "#/$defs/per_error"}
      order_tolerance: {type: number, minimum: 0, maximum: 2}
      max_relative_error: {$ref: "#/$defs/per_error"}
  report:
    type: object
    additionalProperties: false
    required: [fit_points]
    properties:
      fit_points: {type: integer, minimum: 2}
$defs:
  positive_number: {type: number, exclusiveMinimum: 0}
  per_error:
    type: object
    additionalProperties: false
    required: [velocity_l2_error, velocity_max_error]
    properties:
      velocity_l2_error: {$ref: "#/$defs/positive_number"}
      velocity_max_error: {$ref: "#/$defs/positive_number"}
