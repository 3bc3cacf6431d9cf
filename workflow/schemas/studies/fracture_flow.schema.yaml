$schema: "https://json-schema.org/draft/2020-12/schema"
title: study kind fracture_flow (config/studies/<study>.yaml)
type: object
additionalProperties: false
required: [kind, description, fluid, driving, geometry, time, sweep, references, report]
properties:
  kind: {const: fracture_flow}
  description: {type: string, minLength: 1}
  fluid:
    type: object
    additionalProperties: false
    required: [nu, rho]
    properties:
      nu: {description: "kinematic viscosity [m^2/s]", $ref: "#/$defs/positive_number"}
      rho: {description: "density [kg/m^3]", $ref: "#/$defs/positive_number"}
  driving:
    type: object
    additionalProperties: false
    required: [pressure_gradient]
    properties:
      pressure_gradient:
        description: mean dp/dx along the fracture [Pa/m], applied as the body force -dp/dx / rho
        type: number
        exclusiveMaximum: 0
  geometry:
    type: object
    additionalProperties: false
    required: [box]
    properties:
      box:
        description: >
          The periodic fluid box [0, length] x [0, height], one cell of thickness_2d thick; the
          fracture's mid-plane is y = height / 2. Smooth cases use a box cells_along cells long.
        type: object
        additionalProperties: false
        required: [length, height, thickness_2d]
        properties:
          length: {$ref: "#/$defs/positive_number"}
          height: {$ref: "#/$defs/positive_number"}
          thickness_2d: {$ref: "#/$defs/positive_number"}
  time:
    description: time step and end time in units of the viscous time w_max^2 / nu
    type: object
    additionalProperties: false
    required: [delta_t_viscous, end_time_viscous]
    properties:
      delta_t_viscous: {$ref: "#/$defs/positive_number"}
      end_time_viscous: {$ref: "#/$defs/positive_number"}
  sweep:
    type: object
    additionalProperties: false
    required: [smooth, rough]
    properties:
      smooth:
        type: object
        additionalProperties: false
        required: [apertures, cells_across, cells_along]
        properties:
          apertures: {$ref: "#/$defs/positive_list"}
          cells_across:
            description: cells across the box height, coarse to fine (>= 3 for an order)
            type: array
            minItems: 3
            items: {type: integer, minimum: 4}
          cells_along: {type: integer, minimum: 1}
      rough:
        type: object
        additionalProperties: false
        required: [mean_apertures, roughness, seed, profile_points, cells_across, cells_along, max_diffusion_number]
        properties:
          mean_apertures: {$ref: "#/$defs/positive_list"}
          roughness:
            description: statistics of each wall's self-affine profile (rough_surface.Roughness)
            type: object
            additionalProperties: false
            required: [hurst, rms, correlation_length]
            properties:
              hurst: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
              rms: {$ref: "#/$defs/positive_number"}
              correlation_length: {$ref: "#/$defs/positive_number"}
          seed: {description: "lower wall's seed; the upper wall's is seed + 1", type: integer, minimum: 0}
          profile_points: {type: integer, minimum: 8, multipleOf: 2}
          cells_across: {type: integer, minimum: 4}
          cells_along: {type: integer, minimum: 4}
          max_diffusion_number:
            description: upper bound of nu dt / h^2 for the rough cases
            $ref: "#/$defs/positive_number"
  references:
    type: object
    additionalProperties: false
    required: [expected_order, order_tolerance, max_relative_error, rough_flow_rate_factor]
    properties:
      expected_order: {type: number, minimum: 0, maximum: 4}
      order_tolerance: {type: number, minimum: 0, maximum: 2}
      max_relative_error: {$ref: "#/$defs/positive_number"}
      rough_flow_rate_factor: {type: number, exclusiveMinimum: 1}
  report:
    type: object
    additionalProperties: false
    required: [fit_points]
    properties:
      fit_points: {type: integer, minimum: 2}
$defs:
  positive_number: {type: number, exclusiveMinimum: 0}
  positive_list:
    type: array
    minItems: 1
    items: {$ref: "#/$defs/positive_number"}
