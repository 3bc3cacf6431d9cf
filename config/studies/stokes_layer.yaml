# stokes_layer: Stokes' second problem. An immersed plate oscillates in its own plane with
# velocity U cos(omega t) e_x under fluid at rest; after the start-up the velocity is
# U exp(-eta) cos(omega t - eta), eta = (y - y_plate) / delta, delta = sqrt(2 nu / omega)
# (here 5.6 mm, Re_delta = U delta / nu = 0.56). >= 3 resolutions, observed order.
kind: stokes_layer
description: >
  Oscillating shear layer above an immersed plate moving in its own plane, against Stokes'
  second problem.

fluid:
  nu: 1.0e-4    # m^2/s
  rho: 1000.0   # kg/m^3

motion:
  amplitude: 0.01                     # U [m/s]; stroke U / omega = 1.6 mm
  angular_frequency: 6.283185307179586   # omega [rad/s] (1 Hz)
  # The velocity as a Function1: `table` (the cosine sampled samples_per_period times per
  # period, exact zeros, linear in between: relative error 3e-4 at 128) or `sine`. With the
  # 04:10 library a `sine` plate hangs in the position quadrature at fine time steps (reported
  # to fluid-sources); the table integrates to round-off.
  function: table
  samples_per_period: 128

geometry:
  plate_cells: 4          # plate thickness in cells, from the bottom of the box
  height_depths: 8.0      # fluid above the plate, in deltas (exp(-8) = 3e-4: the slip top does not matter)
  cells_along: 4          # the flow is parallel: a few cells along the periodic x suffice
  thickness_2d_cells: 1.0
  body_mesh_size_cells: 1.0

time:
  # The start-up transient (from rest) decays as t^(-5/2) here (the first two moments of the
  # initial difference vanish): negligible after three periods; the last period is compared.
  periods: 4

sweep:
  cells_per_depth: [4, 8, 16, 32]
  # Implicit Euler is first order in time: the time step shrinks with h.
  steps_per_period_per_cell: 10
  samples_per_period: 8

references:
  # The plate's cell-wise constraint puts the wall half a cell inside the plate, the time
  # stepping is first order: first-order errors.
  expected_order: {velocity_l2_error: 1.0, velocity_max_error: 1.0}
  order_tolerance: 0.3
  max_relative_error: {velocity_l2_error: 0.05, velocity_max_error: 0.1}

report:
  fit_points: 3
