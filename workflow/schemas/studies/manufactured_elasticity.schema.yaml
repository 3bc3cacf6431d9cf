$schema: "https://json-schema.org/draft/2020-12/schema"
title: study kind manufactured_elasticity (config/studies/<study>.yaml)
type: object
additionalProperties: false
required: [kind, description, material, manufactured_solution, numerics, sweep, references, report]
properties:
  kind: {const: manufactured_elasticity}
  description: {type: string, minLength: 1}
  material: {$ref: "#/$defs/elastic_material"}
  manufactured_solution:
    description: >
      The exact displacement, one sympy expression in x, y (, z) per component; the body
      force is derived from it (workflow/scripts/solid_manufactured.py).
    type: object
    additionalProperties: false
    required: [displacement_2d, displacement_3d]
    properties:
      displacement_2d: {type: array, items: {type: string, minLength: 1}, minItems: 2, maxItems: 2}
      displacement_3d: {type: array, items: {type: string, minLength: 1}, minItems: 3, maxItems: 3}
  numerics: {$ref: "#/$defs/numerics"}
  sweep:
    type: object
    additionalProperties: false
    required: [dims, degrees, refinements_2d, refinements_3d]
    properties:
      dims: {type: array, items: {enum: [2, 3]}, minItems: 1, uniqueItems: true}
      degrees: {type: array, items: {enum: [1, 2]}, minItems: 1, uniqueItems: true}
      refinements_2d: {$ref: "#/$defs/refinements"}
      refinements_3d: {$ref: "#/$defs/refinements"}
  references:
    type: object
    additionalProperties: false
    required: [expected_order, order_tolerance]
    properties:
      expected_order:
        description: expected order per error and element degree
        type: object
        additionalProperties: false
        required: [displacement_L2_error, displacement_H1_seminorm_error]
        properties:
          displacement_L2_error: {$ref: "#/$defs/orders_by_degree"}
          displacement_H1_seminorm_error: {$ref: "#/$defs/orders_by_degree"}
      order_tolerance: {$ref: "#/$defs/order_tolerance"}
  report: {$ref: "#/$defs/report"}

$defs:
  positive_number: {type: number, exclusiveMinimum: 0}
  elastic_material:
    type: object
    additionalProperties: false
    required: [youngs_modulus, poisson_ratio]
    properties:
      youngs_modulus: {type: number, exclusiveMinimum: 0, description: "E [Pa]"}
      poisson_ratio: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5}
  numerics:
    type: object
    additionalProperties: false
    required: [linear_solver_tolerance]
    properties:
      linear_solver_tolerance: {type: number, exclusiveMinimum: 0, maximum: 1.0e-6}
  refinements:
    description: global refinements of the unit square/cube, coarse to fine (h = 2^-r)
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
  order_tolerance:
    description: observed order may fall below the expectation by this much
    type: number
    minimum: 0
    maximum: 2
  report:
    type: object
    additionalProperties: false
    required: [fit_points]
    properties:
      fit_points:
        description: the observed order is fitted over this many finest cases of a series
        type: integer
        minimum: 2
