$schema: "https://json-schema.org/draft/2020-12/schema"
title: study kind taylor_couette (config/studies/<study>.yaml)
type: object
additionalProperties: false
required: [kind, description, fluid, geometry, motion, time, numerics, sweep, references, report]
properties:
  kind: {const: taylor_couette}
  description: {type: string, minLength: 1}
  fluid:
    type: object
    additionalProperties: false
    required: [nu, rho]
    properties:
      nu: {description: "kinematic viscosity [m^2/s]", $ref: "#/$defs/positive_number"}
      rho: {description: "density [kg/m^3]", $ref: "#/$defs/positive_number"}
  geometry:
    description: the cylinders are centred in the square box; R1 < R2 < box_width / 2
    type: object
    additionalProperties: false
    required: [inner_radius, outer_radius, box_width, thickness_2d]
    properties:
      inner_radius: {$ref: "#/$defs/positive_number"}
      outer_radius: {$ref: "#/$defs/positive_number"}
      box_width: {$ref: "#/$defs/positive_number"}
      thickness_2d: {$ref: "#/$defs/positive_number"}
  motion:
    type: object
    additionalProperties: false
    required: [angular_velocity]
    properties:
      angular_velocity: {description: "Omega of the inner cylinder [rad/s]", type: number, not: {const: 0}}
  time:
    type: object
    additionalProperties: false
    required: [end_time_viscous, delta_t_viscous, max_diffusion_number]
    properties:
      end_time_viscous: {description: "end time / ((R2 - R1)^2 / nu)", $ref: "#/$defs/positive_number"}
      delta_t_viscous: {description: "time step / ((R2 - R1)^2 / nu)", $ref: "#/$defs/positive_number"}
      max_diffusion_number: {description: "upper bound of nu dt / h^2", $ref: "#/$defs/positive_number"}
  numerics:
    type: object
    additionalProperties: false
    required: [body_mesh_size_cells, torque_average_fraction]
    properties:
      body_mesh_size_cells: {$ref: "#/$defs/positive_number"}
      torque_average_fraction: {type: number, exclusiveMinimum: 0, maximum: 1}
  sweep:
    type: object
    additionalProperties: false
    required: [cells_across]
    properties:
      cells_across:
        description: cells across the box, coarse to fine; case r<j> is entry j
        type: array
        minItems: 3
        items: {type: integer, minimum: 8}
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
    required: [profile_l2_error, torque_relative_error]
    properties:
      profile_l2_error: {$ref: "#/$defs/positive_number"}
      torque_relative_error: {$ref: "#/$defs/positive_number"}
