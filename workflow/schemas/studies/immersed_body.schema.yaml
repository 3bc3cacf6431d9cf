$schema: "https://json-schema.org/draft/2020-12/schema"
title: study kind immersed_body (config/studies/<study>.yaml)
description: >
  A fixed or moving body (a gmsh file or a built-in circle/cylinder) immersed in a channel with
  a parabolic or uniform inflow, held by fictitiousDomainSource in pimpleFoam, at several
  resolutions: the force history of the body, its drag and lift coefficients against reference
  values, and their observed convergence.
type: object
additionalProperties: false
required: [kind, description, channel, inflow, fluid, body, numerics, sweep, references, report]
properties:
  kind: {const: immersed_body}
  description: {type: string, minLength: 1}
  channel:
    description: the box [0, length] x [0, height] (x [0, depth] in 3D), inflow at x = 0, outflow at x = length
    type: object
    additionalProperties: false
    required: [dim, length, height]
    properties:
      dim: {enum: [2, 3]}
      length: {$ref: "#/$defs/positive_number"}
      height: {$ref: "#/$defs/positive_number"}
      depth: {description: "3D only: extent in z [m]", $ref: "#/$defs/positive_number"}
      thickness_2d: {description: "2D only: the one-cell thickness in z [m]", $ref: "#/$defs/positive_number"}
      side_walls: {description: "the walls y = 0, height (and z = 0, depth)", enum: [no_slip, slip]}
  inflow:
    type: object
    additionalProperties: false
    required: [profile, max_velocity]
    properties:
      profile: {enum: [parabolic, uniform]}
      max_velocity: {description: "centreline speed (parabolic) or the speed (uniform) [m/s]", $ref: "#/$defs/positive_number"}
  fluid:
    type: object
    additionalProperties: false
    required: [nu, rho]
    properties:
      nu: {$ref: "#/$defs/positive_number"}
      rho: {$ref: "#/$defs/positive_number"}
  body:
    type: object
    additionalProperties: false
    required: [shape]
    properties:
      shape:
        description: >
          {kind: circle, centre: [x, y], radius} (a cylinder along z in 3D), or
          {kind: file, path: <gmsh .msh>, physical_group: <optional>}.
        type: object
        required: [kind]
        properties:
          kind: {enum: [circle, file]}
          centre: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
          radius: {$ref: "#/$defs/positive_number"}
          path: {type: string, minLength: 1}
          physical_group: {type: integer, minimum: 1}
        additionalProperties: false
      mesh_size_ratio: {description: "body mesh size over the fluid cell size (circle)", $ref: "#/$defs/positive_number"}
      penalty_factor: {$ref: "#/$defs/positive_number"}
      motion:
        description: as in the case spec (workflow/schemas/fluid_case.schema.yaml)
        type: object
  numerics:
    type: object
    additionalProperties: false
    required: [end_time, courant, tolerance]
    properties:
      end_time: {$ref: "#/$defs/positive_number"}
      courant:
        description: "time step = courant h / max_velocity, rounded down to divide end_time"
        $ref: "#/$defs/positive_number"
      tolerance: {type: number, exclusiveMinimum: 0, maximum: 1.0e-4}
      convection: {enum: [linear, linearUpwind, upwind]}
      n_outer_correctors: {type: integer, minimum: 1, maximum: 50}
  sweep:
    type: object
    additionalProperties: false
    required: [cells_across_height]
    properties:
      cells_across_height:
        description: coarse to fine; the index is the r<N> of the case id; cells along x follow from the aspect ratio
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 4}
  references:
    type: object
    additionalProperties: false
    required: [reference_velocity, reference_length, drag_coefficient, lift_coefficient,
               max_drag_error, averaging_fraction]
    properties:
      reference_velocity: {description: "U of c = 2 F / (rho U^2 L) [m/s]", $ref: "#/$defs/positive_number"}
      reference_length: {description: "L of the coefficients (the diameter) [m]", $ref: "#/$defs/positive_number"}
      drag_coefficient: {type: number}
      lift_coefficient: {type: number}
      max_drag_error: {description: "largest accepted relative c_D error on the finest mesh", type: number, exclusiveMinimum: 0}
      max_lift_error: {description: "largest accepted absolute c_L error on the finest mesh (optional)", type: number, exclusiveMinimum: 0}
      expected_order:
        description: >
          Optional check: lower bound of the observed order of convergence of c_D on the three
          finest meshes (Richardson; a non-monotone sequence has none and fails the check).
          Without it the order is measured and reported only.
        type: number
        minimum: 0
        maximum: 4
      order_tolerance: {description: "with expected_order: the observed order may fall below it by this much", type: number, minimum: 0, maximum: 2}
      averaging_fraction: {description: "the steady coefficients are the mean over this final fraction of the run", type: number, exclusiveMinimum: 0, maximum: 1}
  report:
    type: object
    additionalProperties: false
    required: [fit_points]
    properties:
      fit_points: {type: integer, minimum: 2}
$defs:
  positive_number: {type: number, exclusiveMinimum: 0}
