$schema: "https://json-schema.org/draft/2020-12/schema"
title: study kind cook_membrane (config/studies/<study>.yaml)
type: object
additionalProperties: false
required: [kind, description, material, geometry, load, formulations, numerics, sweep, references, report]
properties:
  kind: {const: cook_membrane}
  description: {type: string, minLength: 1}
  material:
    type: object
    additionalProperties: false
    required: [shear_modulus, poisson_ratio, density]
    properties:
      shear_modulus: {$ref: "#/$defs/positive_number"}
      poisson_ratio: {type: number, minimum: 0.4, maximum: 0.4999}
      density: {$ref: "#/$defs/positive_number"}
  geometry:
    type: object
    additionalProperties: false
    required: [corners, probe]
    properties:
      corners:
        description: counter-clockwise; edges bottom, loaded, top, clamped in that order
        type: array
        items: {$ref: "#/$defs/point2"}
        minItems: 4
        maxItems: 4
      probe: {$ref: "#/$defs/point2"}
  load:
    type: object
    additionalProperties: false
    required: [traction, load_steps]
    properties:
      traction: {type: number, not: {const: 0}, description: "dead shear traction on 'loaded' [Pa]"}
      load_steps: {type: integer, minimum: 1, maximum: 1000}
  formulations:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [material_law, degree]
      properties:
        material_law: {enum: [neo-Hookean, nearly incompressible neo-Hookean, St. Venant-Kirchhoff]}
        degree: {enum: [1, 2]}
        linear_solver:
          description: >
            fsci-solid's "Linear solver/Type" for this formulation (absent: cg): cg (CG + ML AMG)
            or direct (sparse LU, Amesos KLU), for the nearly incompressible tangents
            (kappa/mu ~ 5000) that CG + AMG does not converge on
          enum: [cg, direct]
  numerics:
    type: object
    additionalProperties: false
    required: [linear_solver_tolerance]
    properties:
      linear_solver_tolerance: {type: number, exclusiveMinimum: 0, maximum: 1.0e-6}
      nonlinear_solver:
        description: entries of fsci-solid's "Nonlinear solver" section, passed on as they are
        type: object
        additionalProperties: false
        properties:
          Maximum iterations: {type: integer, minimum: 1}
          Relative residual tolerance: {$ref: "#/$defs/positive_number"}
          Absolute residual tolerance: {$ref: "#/$defs/positive_number"}
          Increment tolerance: {$ref: "#/$defs/positive_number"}
          Maximum line search steps: {type: integer, minimum: 0, maximum: 50}
  sweep:
    type: object
    additionalProperties: false
    required: [elements_per_edge]
    properties:
      elements_per_edge:
        type: array
        items: {type: integer, minimum: 1, maximum: 256}
        minItems: 1
        uniqueItems: true
  references:
    type: object
    additionalProperties: false
    required: [tip_displacement, tip_relative_tolerance, checked_formulations, order_tolerance]
    properties:
      tip_displacement: {type: number, not: {const: 0}, description: "published converged u_y [m]"}
      tip_relative_tolerance: {$ref: "#/$defs/positive_number"}
      checked_formulations: {type: array, items: {type: string}, minItems: 1}
      order_tolerance: {type: number, minimum: 0, maximum: 2}
  report:
    type: object
    additionalProperties: false
    required: [fit_points]
    properties:
      fit_points: {type: integer, minimum: 2}

$defs:
  positive_number: {type: number, exclusiveMinimum: 0}
  point2:
    type: array
    items: {type: number}
    minItems: 2
    maxItems: 2
