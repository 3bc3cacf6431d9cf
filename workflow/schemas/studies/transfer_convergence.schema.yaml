$schema: "https://json-schema.org/draft/2020-12/schema"
title: study kind transfer_convergence (config/studies/<study>.yaml)
type: object
additionalProperties: false
required: [kind, description, geometry, numerics, sweep, references, report]
properties:
  kind: {const: transfer_convergence}
  description: {type: string, minLength: 1}

  geometry:
    type: object
    additionalProperties: false
    required: [fluid_box, solid, second_solid]
    properties:
      fluid_box:
        description: >
          Axis-aligned fluid box meshed by blockMesh. In 2D the box spans
          x and y and is one cell of `thickness_2d` thick from lower[2].
        type: object
        additionalProperties: false
        required: [lower, upper, thickness_2d]
        properties:
          lower: {$ref: "#/$defs/point3"}
          upper: {$ref: "#/$defs/point3"}
          thickness_2d: {$ref: "#/$defs/positive_number"}
      solid:
        description: >
          A square (2D) or cube (3D) of edge `edge_length` centred at
          `center`, rotated by `rotation_degrees` about z (2D) or about
          `rotation_axis` through the centre (3D).
        type: object
        additionalProperties: false
        required: [center, edge_length, rotation_degrees, rotation_axis]
        properties:
          center: {$ref: "#/$defs/point3"}
          edge_length: {$ref: "#/$defs/positive_number"}
          rotation_degrees: {type: number, minimum: -360, maximum: 360}
          rotation_axis:
            allOf:
              - {$ref: "#/$defs/point3"}
              - not: {const: [0, 0, 0]}
      second_solid:
        description: >
          The target mesh of nodal_to_nodal: the same region meshed with
          size `mesh_size_ratio` times the first, so the meshes do not match.
        type: object
        additionalProperties: false
        required: [mesh_size_ratio]
        properties:
          mesh_size_ratio:
            type: number
            exclusiveMinimum: 0.2
            maximum: 5
            not: {const: 1}

  numerics:
    type: object
    additionalProperties: false
    required: [field, repeat]
    properties:
      field:
        description: analytic field the tool projects and compares with
        enum: [smooth, linear, constant]
      repeat:
        description: assemblies/applies per case; the tool reports the mean time
        type: integer
        minimum: 1
        maximum: 100

  sweep:
    type: object
    additionalProperties: false
    required: [dims, directions, resolutions]
    properties:
      dims:
        type: array
        items: {enum: [2, 3]}
        minItems: 1
        uniqueItems: true
      directions:
        type: array
        items: {$ref: "#/$defs/direction"}
        minItems: 1
        uniqueItems: true
      resolutions:
        description: coarse to fine; the index is the r<N> of the case id
        type: array
        minItems: 4
        items:
          type: object
          additionalProperties: false
          required: [solid_mesh_size, fluid_cell_size]
          properties:
            solid_mesh_size: {$ref: "#/$defs/positive_number"}
            fluid_cell_size: {$ref: "#/$defs/positive_number"}

  references:
    type: object
    additionalProperties: false
    required: [expected_order, order_tolerance, max_conservation_defect]
    properties:
      expected_order:
        description: >
          Expected L2 convergence order per series; round_trip is the
          P1 -> P0 -> P1 error reported by the nodal_to_cellwise cases.
        type: object
        additionalProperties: false
        required: [nodal_to_cellwise, cellwise_to_nodal, nodal_to_nodal, round_trip]
        properties:
          nodal_to_cellwise: {$ref: "#/$defs/order"}
          cellwise_to_nodal: {$ref: "#/$defs/order"}
          nodal_to_nodal: {$ref: "#/$defs/order"}
          round_trip: {$ref: "#/$defs/order"}
      order_tolerance:
        description: observed order may fall below the expectation by this much
        type: number
        minimum: 0
        maximum: 2
      max_conservation_defect:
        description: a case with a larger conservation defect is unstable
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e-3

  report:
    type: object
    additionalProperties: false
    required: [fit_points]
    properties:
      fit_points:
        description: the observed order is fitted over this many finest resolutions
        type: integer
        minimum: 2

$defs:
  positive_number: {type: number, exclusiveMinimum: 0}
  point3:
    description: x, y, z (2D cases use x and y)
    type: array
    items: {type: number}
    minItems: 3
    maxItems: 3
  direction:
    enum: [nodal_to_cellwise, cellwise_to_nodal, nodal_to_nodal]
  order:
    type: number
    minimum: 0
    maximum: 4
