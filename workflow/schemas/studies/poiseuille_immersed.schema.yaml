$schema: "https://json-schema.org/draft/2020-12/schema"
title: study kind poiseuille_immersed (config/studies/<study>.yaml)
description: >
  Plane Poiseuille flow in a 2D channel periodic in x and driven by a uniform body force,
  computed two ways at the same resolutions: the walls as immersed solid slabs
  (fictitiousDomainSource, the slabs meshed by gmsh) in a taller mesh, and plain pimpleFoam on a
  body-fitted mesh of the gap. Both against the analytic profile and flow rate.
type: object
additionalProperties: false
required: [kind, description, geometry, fluid, drive, numerics, sweep, references, report]
properties:
  kind: {const: poiseuille_immersed}
  description: {type: string, minLength: 1}
  geometry:
    type: object
    additionalProperties: false
    required: [gap, slab_thickness, length, thickness_2d]
    properties:
      gap: {description: "distance between the walls H [m]", $ref: "#/$defs/positive_number"}
      slab_thickness:
        description: >
          Thickness of each immersed slab [m]; a whole number of cells at every resolution, so
          that the slab surfaces lie on cell faces.
        $ref: "#/$defs/positive_number"
      length: {description: "periodic length of the mesh in x [m]", $ref: "#/$defs/positive_number"}
      thickness_2d: {description: "thickness of the one-cell 2D mesh in z [m]", $ref: "#/$defs/positive_number"}
  fluid:
    type: object
    additionalProperties: false
    required: [nu]
    properties:
      nu: {$ref: "#/$defs/positive_number"}
  drive:
    type: object
    additionalProperties: false
    required: [acceleration]
    properties:
      acceleration: {description: "G = -dp/dx / rho [m/s^2]", $ref: "#/$defs/positive_number"}
  numerics:
    type: object
    additionalProperties: false
    required: [end_time, delta_t, cells_along, tolerance]
    properties:
      end_time: {description: "long enough for the steady state: many viscous times H^2/(pi^2 nu)", $ref: "#/$defs/positive_number"}
      delta_t: {$ref: "#/$defs/positive_number"}
      cells_along: {description: cells along the periodic length, type: integer, minimum: 1}
      tolerance: {description: linear solver tolerance, type: number, exclusiveMinimum: 0, maximum: 1.0e-6}
      penalty_factor: {$ref: "#/$defs/positive_number"}
  sweep:
    type: object
    additionalProperties: false
    required: [cells_across_gap, methods]
    properties:
      cells_across_gap:
        description: coarse to fine; the index is the r<N> of the case id
        type: array
        minItems: 3
        uniqueItems: true
        items: {type: integer, minimum: 2}
      methods:
        type: array
        minItems: 1
        uniqueItems: true
        items: {$ref: "#/$defs/method"}
  references:
    type: object
    additionalProperties: false
    required: [expected_order, order_tolerance, max_relative_error]
    properties:
      expected_order:
        description: expected observed order of the profile and flow-rate errors, per method
        type: object
        additionalProperties: false
        properties:
          immersed: {$ref: "#/$defs/order"}
          immersed_centred: {$ref: "#/$defs/order"}
          body_fitted: {$ref: "#/$defs/order"}
      order_tolerance: {type: number, minimum: 0, maximum: 2}
      max_relative_error:
        description: largest accepted relative profile error (max norm) at the finest resolution, per method
        type: object
        additionalProperties: false
        properties:
          immersed: {type: number, exclusiveMinimum: 0}
          immersed_centred: {type: number, exclusiveMinimum: 0}
          body_fitted: {type: number, exclusiveMinimum: 0}
  report:
    type: object
    additionalProperties: false
    required: [fit_points]
    properties:
      fit_points: {description: the observed order is fitted over this many finest resolutions, type: integer, minimum: 2}
$defs:
  positive_number: {type: number, exclusiveMinimum: 0}
  method:
    description: >
      immersed: slab surfaces on cell faces; immersed_centred: the mesh shifted by h/2 so that
      the slab surfaces pass through cell centres; body_fitted: pimpleFoam on a mesh of the gap.
    enum: [immersed, immersed_centred, body_fitted]
  order: {type: number, minimum: 0, maximum: 4}
