# thermal_fsi: thermo-FSI through the coupler against closed forms (issue 8, study 4 (a) and
# (c); the Peclet sweep (b) is still to come). Fluid fictitiousDomainFoam with heat, solid
# fsci-coupled-solid with heat and thermal strain, exchanging temperatures and heat.
kind: thermal_fsi
description: >
  Conduction through a solid slab between two fluid layers at rest against the series
  resistance, and a block heated through the fluid against its free thermal expansion.

slab:
  length: 0.04
  height: 0.1
  below: 0.03       # fluid under the slab [m]
  slab: 0.04        # slab thickness [m]
  hot_temperature: 350.0
  cold_temperature: 300.0
  fluid: {nu: 1.0e-3, rho: 1000.0, cp: 1.0, k: 1.0}
  solid: {rho: 2000.0, cp: 1.0, k: 5.0, youngs_modulus: 1.0e+9}
  time_step: 0.5    # s; diffusion time of the layers 10 s
  end_time: 40.0
  cells_across: [10, 20, 40]

block:
  width: 0.1
  side: 0.04
  hot_temperature: 350.0
  cold_temperature: 300.0
  fluid: {nu: 1.0e-3, rho: 1000.0, cp: 1.0, k: 1.0}
  solid: {rho: 2000.0, cp: 1.0, k: 5.0, youngs_modulus: 1.0e+7, poisson_ratio: 0.3, thermal_expansion: 1.0e-5}
  time_step: 0.5
  end_time: 30.0
  cells_across: [20]

coupling:
  transport: files
  timeout_seconds: 120
  acceleration: {scheme: iqn-ils}
  convergence: {relative_tolerance: 1.0e-8, absolute_tolerance: 1.0e-9, maximum_iterations: 30}

references:
  # Measured: surface temperatures 1.8 / 0.93 / 0.47 % of the drop (first order), the
  # mid-plane within 1e-4 K, the block's expansion within 1e-3 of (1 + nu) alpha dT.
  expected_order: {surface_temperature_error: 1.0}
  order_tolerance: 0.2
  max_relative_error: {surface_temperature_error: 0.006, mid_slab_temperature_error: 1.0e-5,
                       expansion_error: 1.0e-3, block_temperature_error: 1.0e-5}

report:
  fit_points: 3
