$schema: "https://json-schema.org/draft/2020-12/schema"
title: study kind heat_conduction (config/studies/<study>.yaml)
type: object
additionalProperties: false
required: [kind, description, material, half_space, steady_manufactured, numerics, references, report]
properties:
  kind: {const: heat_conduction}
  description: {type: string, minLength: 1}
  material:
    type: object
    additionalProperties: false
    required: [youngs_modulus, poisson_ratio, density, specific_heat_capacity, thermal_conductivity,
               thermal_expansion_coefficient]
    properties:
      youngs_modulus: {$ref: "#/$defs/positive_number"}
      poisson_ratio: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5}
      density: {$ref: "#/$defs/positive_number"}
      specific_heat_capacity: {$ref: "#/$defs/positive_number"}
      thermal_conductivity: {$ref: "#/$defs/positive_number"}
      thermal_expansion_coefficient: {type: number, minimum: 0}
  half_space:
    type: object
    additionalProperties: false
    required: [length, width, initial_temperature, temperature_rise, end_time, theta, cells_along,
               steps_coarsest, time_step_order]
    properties:
      length: {$ref: "#/$defs/positive_number"}
      width: {$ref: "#/$defs/positive_number"}
      initial_temperature: {type: number}
      temperature_rise: {type: number, not: {const: 0}}
      end_time: {$ref: "#/$defs/positive_number"}
      theta: {type: number, minimum: 0.5, maximum: 1}
      cells_along:
        description: cells along the strip, coarse to fine; each a multiple of the first
        type: array
        items: {type: integer, minimum: 2}
        minItems: 2
        uniqueItems: true
      steps_coarsest: {type: integer, minimum: 1, description: time steps of the coarsest case}
      time_step_order:
        description: the time steps grow as (cells / coarsest cells)^time_step_order (Δt ∝ h^order)
        enum: [1, 2]
  steady_manufactured:
    type: object
    additionalProperties: false
    required: [dims, degrees, temperature_2d, temperature_3d, refinements_2d, refinements_3d]
    properties:
      dims: {type: array, items: {enum: [2, 3]}, minItems: 1, uniqueItems: true}
      degrees: {type: array, items: {enum: [1, 2]}, minItems: 1, uniqueItems: true}
      temperature_2d: {type: string, minLength: 1, description: sympy expression in x, y}
      temperature_3d: {type: string, minLength: 1, description: sympy expression in x, y, z}
      refinements_2d: {$ref: "#/$defs/refinements"}
      refinements_3d: {$ref: "#/$defs/refinements"}
  numerics:
    type: object
    additionalProperties: false
    required: [linear_solver_tolerance]
    properties:
      linear_solver_tolerance: {type: number, exclusiveMinimum: 0, maximum: 1.0e-6}
  references:
    type: object
    additionalProperties: false
    required: [half_space_order, half_space_max_relative_error, steady_expected_order, order_tolerance]
    properties:
      half_space_order: {type: number, minimum: 0, maximum: 5}
      half_space_max_relative_error: {$ref: "#/$defs/positive_number"}
      steady_expected_order:
        type: object
        additionalProperties: false
        required: [temperature_L2_error, temperature_H1_seminorm_error]
        properties:
          temperature_L2_error: {$ref: "#/$defs/orders_by_degree"}
          temperature_H1_seminorm_error: {$ref: "#/$defs/orders_by_degree"}
      order_tolerance: {type: number, minimum: 0, maximum: 2}
  report:
    type: object
    additionalProperties: false
    required: [fit_points]
    properties:
      fit_points: {type: integer, minimum: 2}

$defs:
  positive_number: {type: number, exclusiveMinimum: 0}
  refinements:
    type: array
    items: {type: integer, minimum: 0, maximum: 8}
    minItems: 2
    uniqueItems: true
  orders_by_degree:
    type: object
    additionalProperties: false
    required: [q1, q2]
    properties:
      q1: {type: number, minimum: 0, maximum: 5}
      q2: {type: number, minimum: 0, maximum: 5}
