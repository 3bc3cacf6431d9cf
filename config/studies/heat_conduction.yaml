# heat_conduction: (a) the erfc half-space — a strip at T0 whose end x = 0 is held at T0 + ΔT
# from t = 0 — against T = T0 + ΔT erfc(x / (2 √(κ t))), κ = k / (ρ c), refined in space and
# time together; the strip is long enough that the far end stays at T0 (erfc(1 / (2 √(κ t_end)))
# ≈ 4e-6). The jump between the initial and the boundary temperature is non-smooth data:
# Crank–Nicolson does not damp its high modes and, with Δt ∝ h, converges at order 0.9 only
# (measured: relative L2 error 2.4e-3, 1.3e-3, 7.0e-4, 3.6e-4 for 50…400 cells). Implicit Euler
# (θ = 1) with Δt ∝ h² is second order in h: that is the series here. (b) A steady manufactured
# temperature on the unit square/cube with the heat source q = −k ΔT / ρ derived by sympy,
# Q1 and Q2. Errors from fsci-solid's Verification section.
kind: heat_conduction
description: >
  Transient conduction against the erfc half-space solution and a steady manufactured
  temperature, with the observed convergence orders.

material:
  youngs_modulus: 1.0e+9
  poisson_ratio: 0.3
  density: 1000.0
  specific_heat_capacity: 1.0
  thermal_conductivity: 10.0
  thermal_expansion_coefficient: 0.0

half_space:
  length: 1.0
  width: 0.02
  initial_temperature: 300.0
  temperature_rise: 100.0
  end_time: 0.25
  theta: 1.0
  # Cells along the strip, coarse to fine; the number of time steps grows as
  # (cells / cells of the coarsest)^time_step_order.
  cells_along: [50, 100, 200]
  steps_coarsest: 12
  time_step_order: 2

steady_manufactured:
  dims: [2, 3]
  degrees: [1, 2]
  temperature_2d: "300 + 10*sin(pi*x)*cos(pi*y/2) + 5*x*y"
  temperature_3d: "300 + 10*sin(pi*x)*cos(pi*y/2)*(1 + z**2)"
  refinements_2d: [2, 3, 4, 5]
  refinements_3d: [1, 2, 3]

numerics:
  linear_solver_tolerance: 1.0e-12

references:
  half_space_order: 2.0
  half_space_max_relative_error: 1.0e-2
  steady_expected_order:
    temperature_L2_error: {q1: 2.0, q2: 3.0}
    temperature_H1_seminorm_error: {q1: 1.0, q2: 2.0}
  order_tolerance: 0.2

report:
  fit_points: 3
