# heated_channel (seeds: the diffusive-to-convective transition of TFSI in a 2D channel): water
# flows between two immersed walls held at T_w = 350 K, entering the box at T_in = 300 K with a
# parabolic profile two gaps before the walls begin; all of it passes the gap. Developed decay Nusselt number (D_h = 2H, bulk
# temperature) against 7.5407 and against the Graetz eigenproblem with axial conduction, and a
# sweep of the inflow velocity over Peclet numbers Pe = u_m 2H / alpha from 0.5 to 200.
kind: heated_channel
description: >
  Heat transfer from immersed isothermal walls to a laminar channel flow: developed Nusselt
  number and the transition from diffusive to convective transfer with the Peclet number.

fluid:
  # m^2/s: Pr = nu / alpha = 1.0, so Re = Pe / 2 <= 100 and the step limit nu dt / h^2 below
  # does not bind the Courant-limited large-Pe cases.
  nu: 1.435e-7

heat:
  rho: 1000.0        # kg/m^3
  Cp: 4180.0         # J/(kg K)
  k: 0.6             # W/(m K): alpha = 1.44e-7 m^2/s
  wall_temperature: 350.0
  inlet_temperature: 300.0

geometry:
  gap: 1.0e-3             # H [m]; D_h = 2H
  length_gaps: 20         # L / H, the heated length
  upstream_gaps: 2        # inlet to the walls' start, in gaps
  wall_cells: 4           # wall (slab) thickness in cells on either side
  thickness_2d_cells: 1.0

time:
  # Every transient decays at least as exp(-pi^2 alpha t / H^2): to ~3e-9 after two thermal
  # times H^2 / alpha (7 s each; after one, the far, cold end of the fit, theta ~ 1e-4, was
  # still off by 20 % of its decay rate); the Courant number stays below max_courant and
  # nu dt / h^2 below max_diffusion_number (measured: the flow diverges at 36).
  thermal_times: 2.0
  max_step_thermal: 0.02
  max_courant: 4.0
  max_diffusion_number: 8.0

numerics:
  # Absolute tolerance of the T solve. The temperature source's penalty (~1e9 on the covered
  # cells' diagonal) dominates OpenFOAM's normalised residual: at 1e-10 the T solve stopped
  # with no iterations while the downstream bulk temperature was still far off.
  temperature_tolerance: 1.0e-18

analysis:
  # The decay is fitted from max(entrance_gaps, entrance_per_peclet Pe) gaps after the inlet
  # (the thermal entrance length grows with Pe) to outlet_gaps before the outlet, where
  # theta = (T_w - T_b) / (T_w - T_in) > theta_min (above the temperature source's residual).
  entrance_gaps: 1.0
  entrance_per_peclet: 0.04
  outlet_gaps: 2.0
  theta_min: 1.0e-4

sweep:
  nusselt:
    peclet: 50.0
    cells_across_gap: [8, 16, 32]
  peclet:
    values: [0.5, 1.0, 3.0, 10.0, 30.0, 100.0, 200.0]
    cells_across_gap: 16

references:
  # The walls sit at the centres of their outermost covered cells: the gap is H + h, Nu is
  # low by about h / H, a first-order error.
  expected_order: {nusselt_relative_error: 1.0}
  order_tolerance: 0.3
  max_relative_error: {nusselt_relative_error: 0.1}
  # The Pe sweep: the fitted decay rate against the Graetz eigenvalue at every Pe.
  max_decay_rate_error: 0.15

report:
  fit_points: 3
