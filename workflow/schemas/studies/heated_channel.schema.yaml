$schema: "https://json-schema.org/draft/2020-12/schema"
title: study kind heated_channel (config/studies/<study>.yaml)
type: object
additionalProperties: false
required: [kind, description, fluid, heat, geometry, time, numerics, analysis, sweep, references, report]
properties:
  kind: {const: heated_channel}
  description: {type: string, minLength: 1}
  fluid:
    type: object
    additionalProperties: false
    required: [nu]
    properties:
      nu: {description: "kinematic viscosity [m^2/s]", $ref: "#/$defs/positive_number"}
  heat:
    type: object
    additionalProperties: false
    required: [rho, Cp, k, wall_temperature, inlet_temperature]
    properties:
      rho: {description: "density [kg/m^3]", $ref: "#/$defs/positive_number"}
      Cp: {description: "specific heat [J/(kg K)]", $ref: "#/$defs/positive_number"}
      k: {description: "thermal conductivity [W/(m K)]", $ref: "#/$defs/positive_number"}
      wall_temperature: {description: "T_w of the immersed walls [K]", $ref: "#/$defs/positive_number"}
      inlet_temperature: {description: "T_in of the inflow [K]", $ref: "#/$defs/positive_number"}
  geometry:
    type: object
    additionalProperties: false
    required: [gap, length_gaps, upstream_gaps, wall_cells, thickness_2d_cells]
    properties:
      gap: {description: "H between the walls [m]", $ref: "#/$defs/positive_number"}
      length_gaps: {description: "heated length L / H", type: number, minimum: 5}
      upstream_gaps: {description: "from the inlet to the walls' start, in gaps", type: number, minimum: 0}
      wall_cells: {type: integer, minimum: 1}
      thickness_2d_cells: {$ref: "#/$defs/positive_number"}
  time:
    type: object
    additionalProperties: false
    required: [thermal_times, max_step_thermal, max_courant, max_diffusion_number]
    properties:
      thermal_times: {description: "end time / (H^2 / alpha)", $ref: "#/$defs/positive_number"}
      max_step_thermal: {description: "largest step / (H^2 / alpha)", $ref: "#/$defs/positive_number"}
      max_courant: {$ref: "#/$defs/positive_number"}
      max_diffusion_number: {description: "largest nu dt / h^2", $ref: "#/$defs/positive_number"}
  numerics:
    type: object
    additionalProperties: false
    required: [temperature_tolerance]
    properties:
      temperature_tolerance: {description: "absolute tolerance of the T solve", type: number, exclusiveMinimum: 0, maximum: 1.0e-6}
  analysis:
    type: object
    additionalProperties: false
    required: [entrance_gaps, entrance_per_peclet, outlet_gaps, theta_min]
    properties:
      entrance_gaps: {type: number, minimum: 0}
      entrance_per_peclet: {type: number, minimum: 0}
      outlet_gaps: {type: number, minimum: 0}
      theta_min: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  sweep:
    type: object
    additionalProperties: false
    required: [nusselt, peclet]
    properties:
      nusselt:
        type: object
        additionalProperties: false
        required: [peclet, cells_across_gap]
        properties:
          peclet: {$ref: "#/$defs/positive_number"}
          cells_across_gap:
            description: coarse to fine; case nu_r<j> is entry j
            type: array
            minItems: 3
            items: {type: integer, minimum: 2}
      peclet:
        type: object
        additionalProperties: false
        required: [values, cells_across_gap]
        properties:
          values:
            description: Peclet numbers u_m 2H / alpha; case pe_<i> is entry i
            type: array
            minItems: 2
            items: {$ref: "#/$defs/positive_number"}
          cells_across_gap: {type: integer, minimum: 2}
  references:
    type: object
    additionalProperties: false
    required: [expected_order, order_tolerance, max_relative_error, max_decay_rate_error]
    properties:
      expected_order:
        type: object
        additionalProperties: false
        required: [nusselt_relative_error]
        properties: {nusselt_relative_error: {type: number, minimum: 0, maximum: 4}}
      order_tolerance: {type: number, minimum: 0, maximum: 2}
      max_relative_error:
        type: object
        additionalProperties: false
        required: [nusselt_relative_error]
        properties: {nusselt_relative_error: {$ref: "#/$defs/positive_number"}}
      max_decay_rate_error: {$ref: "#/$defs/positive_number"}
  report:
    type: object
    additionalProperties: false
    required: [fit_points]
    properties:
      fit_points: {type: integer, minimum: 2}
$defs:
  positive_number: {type: number, exclusiveMinimum: 0}
