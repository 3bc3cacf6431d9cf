$schema: "https://json-schema.org/draft/2020-12/schema"
title: study kind cantilever (config/studies/<study>.yaml)
type: object
additionalProperties: false
required: [kind, description, material, geometry, load, numerics, static, vibration, energy, references, report]
properties:
  kind: {const: cantilever}
  description: {type: string, minLength: 1}
  material:
    type: object
    additionalProperties: false
    required: [youngs_modulus, poisson_ratio, density]
    properties:
      youngs_modulus: {$ref: "#/$defs/positive_number"}
      poisson_ratio:
        description: 0 makes plane strain the Euler–Bernoulli beam of modulus E
        const: 0.0
      density: {$ref: "#/$defs/positive_number"}
  geometry:
    type: object
    additionalProperties: false
    required: [length, height]
    properties:
      length: {$ref: "#/$defs/positive_number"}
      height: {$ref: "#/$defs/positive_number"}
  load:
    type: object
    additionalProperties: false
    required: [tip_traction]
    properties:
      tip_traction: {type: number, not: {const: 0}, description: "shear traction on x = L [Pa]"}
  numerics:
    type: object
    additionalProperties: false
    required: [linear_solver_tolerance, newmark_beta, newmark_gamma]
    properties:
      linear_solver_tolerance: {type: number, exclusiveMinimum: 0, maximum: 1.0e-6}
      newmark_beta: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      newmark_gamma: {type: number, minimum: 0.5, maximum: 1}
  static:
    type: object
    additionalProperties: false
    required: [degree, cells]
    properties:
      degree: {enum: [1, 2]}
      cells:
        description: cells along and across the beam, coarse to fine
        type: array
        minItems: 1
        items: {type: array, items: {type: integer, minimum: 1}, minItems: 2, maxItems: 2}
  vibration:
    type: object
    additionalProperties: false
    required: [degree, cells, steps_per_period, periods]
    properties:
      degree: {enum: [1, 2]}
      cells: {type: array, items: {type: integer, minimum: 1}, minItems: 2, maxItems: 2}
      steps_per_period: {type: array, items: {type: integer, minimum: 8}, minItems: 1, uniqueItems: true}
      periods: {type: number, minimum: 1, maximum: 1000}
  energy:
    type: object
    additionalProperties: false
    required: [degree, cells, steps_per_period, periods]
    properties:
      degree: {enum: [1, 2]}
      cells: {type: array, items: {type: integer, minimum: 1}, minItems: 2, maxItems: 2}
      steps_per_period: {type: integer, minimum: 8}
      periods: {type: number, minimum: 1, maximum: 1000}
  large_deflection:
    description: the finite-strain cases against the elastica (optional)
    type: object
    additionalProperties: false
    required: [material_law, degree, cells, load_parameters, load_steps]
    properties:
      material_law: {enum: [St. Venant-Kirchhoff, neo-Hookean]}
      degree: {enum: [1, 2]}
      cells: {type: array, items: {type: integer, minimum: 1}, minItems: 2, maxItems: 2}
      load_parameters:
        description: k = P L² / (E I) of each case
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 10}
        minItems: 1
        uniqueItems: true
      load_steps: {type: integer, minimum: 1, maximum: 1000}
  references:
    type: object
    additionalProperties: false
    required: [tolerances, order_tolerance]
    properties:
      tolerances:
        description: checked on the finest case of each series
        type: object
        additionalProperties: false
        required: [tip_deflection_relative_error, period_relative_error, energy_drift]
        properties:
          elastica_tip_error: {$ref: "#/$defs/positive_number"}
          tip_deflection_relative_error: {$ref: "#/$defs/positive_number"}
          period_relative_error: {$ref: "#/$defs/positive_number"}
          energy_drift: {$ref: "#/$defs/positive_number"}
      order_tolerance: {type: number, minimum: 0, maximum: 2}
  report:
    type: object
    additionalProperties: false
    required: [fit_points]
    properties:
      fit_points: {type: integer, minimum: 2}

$defs:
  positive_number: {type: number, exclusiveMinimum: 0}
