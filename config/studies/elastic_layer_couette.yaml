# elastic_layer_couette: the coupler's first validation (issue 8, study 1). An elastic layer
# bonded to the lower wall of a periodic channel under plane Couette flow: at steady state the
# fluid shear stress is tau = rho nu U / (H - h_s) and the layer is in simple shear,
# u_x(y) = tau y / mu_s. Fluid fictitiousDomainFoam, solid fsci-coupled-solid (linear elastic,
# quasi-static), joined by the coupler (IQN-ILS). Four resolutions, observed order.
kind: elastic_layer_couette
description: >
  Elastic layer on the lower wall of a periodic channel whose upper wall moves: fluid shear
  stress and the layer's simple-shear displacement against the closed form, two-way coupled.

geometry:
  length: 0.4          # m (periodic)
  height: 0.1          # H [m]
  layer_thickness: 0.03  # h_s [m]: the surface lies on a fluid cell face at every resolution
  wall_velocity: 0.1   # U [m/s]

fluid:
  nu: 0.01             # m^2/s (Re = U (H - h_s) / nu = 0.7)
  rho: 1000.0          # kg/m^3

solid:
  youngs_modulus: 3.7e+4 # Pa: shear strain tau / mu_s = 1e-3
  poisson_ratio: 0.3
  density: 2000.0        # kg/m^3 (quasi-static: the layer is at rest at steady state)

time:
  viscous_number: 8.0    # nu dt / h^2
  diffusion_times: 1.5   # (H - h_s)^2 / nu: the slowest mode decays as exp(-pi^2 t nu / (H - h_s)^2), to 4e-7

sweep:
  cells_across: [10, 20, 40]

coupling:
  transport: files
  timeout_seconds: 120
  acceleration: {scheme: iqn-ils}
  # The residual is the RMS change of the layer's nodal velocities over an iteration, relative
  # to the wall velocity: at steady state the layer is at rest, so the absolute test decides.
  convergence: {relative_tolerance: 1.0e-6, absolute_tolerance: 1.0e-6, maximum_iterations: 30}

references:
  # The layer's surface lies on a cell face: the cell-wise constraint puts the fluid's wall
  # half a cell off, and the traction enters the solid over the band of one fluid cell under
  # the surface: first order.
  # Measured (h = 10, 5, 2.5 mm): mid-height 4.0 / 2.7 / 1.5 %, surface 20 / 11 / 5.7 %;
  # pairwise orders 0.58, 0.83 and 0.91, 0.94: the coarsest case (3 fluid cells across the
  # layer) is not yet asymptotic for the mid-height value, so the order is fitted on the finest
  # two.
  expected_order: {mid_height_displacement_error: 1.0, surface_displacement_error: 1.0}
  order_tolerance: 0.3
  max_relative_error: {mid_height_displacement_error: 0.02, surface_displacement_error: 0.07}

report:
  fit_points: 2
