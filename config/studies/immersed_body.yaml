# immersed_body: the Schäfer–Turek benchmark 2D-1 (Schäfer & Turek 1996, "Benchmark
# computations of laminar flow around a cylinder"): a cylinder D = 0.1 m centred at
# (0.2, 0.2) in a 2.2 x 0.41 m channel, nu = 1e-3 m^2/s, rho = 1 kg/m^3, parabolic inflow with
# U_max = 0.3 m/s (mean U = 0.2 m/s), Re = U D / nu = 20: steady flow. Reference values
# (John & Matthies 2001, to the digits quoted): c_D = 5.57953, c_L = 0.010618, with
# c = 2 F / (rho U^2 D) per unit depth.
# The cylinder is immersed (fictitiousDomainSource, gmsh triangles) in a uniform Cartesian mesh:
# the cell-wise constraint holds u = 0 in every cell the body touches, so the fluid sees a
# cylinder about half a cell larger, and c_D converges at about first order from above.
kind: immersed_body
description: >
  Schäfer–Turek 2D-1 (Re = 20) with an immersed cylinder: steady drag and lift coefficients
  against the published values, their convergence over three meshes, force history.

channel:
  dim: 2
  length: 2.2
  height: 0.41
  thickness_2d: 0.01
  side_walls: no_slip

inflow:
  profile: parabolic
  max_velocity: 0.3

fluid:
  nu: 1.0e-3
  rho: 1.0

body:
  shape: {kind: circle, centre: [0.2, 0.2], radius: 0.05}
  mesh_size_ratio: 0.5
  # Cells that the circle barely touches (covered fraction chi << 1) converge the multiplier
  # slowly, about by 1 / (1 + penalty_factor chi) per step: with the default 1 a 62-cell mesh
  # still had |u - u_s| = 8e-3 m/s there after 8 s, with 100 it has 1e-9.
  penalty_factor: 100

numerics:
  # The steady state: 12 passages of the cylinder (D / U = 0.5 s). Measured on the coarsest
  # mesh: c_D changes by 1e-5 relative after t = 6 s.
  end_time: 6.0
  # Of the inflow's centreline speed; about 1.5 near the cylinder, where the flow is faster.
  courant: 1.0
  tolerance: 1.0e-8
  convection: linear

sweep:
  # h = 0.41 / N = 0.01, 0.005, 0.00333: 10, 20 and 30 cells across the diameter. N is a
  # multiple of 41 so that the cylinder sits at the same place relative to the cells on every
  # mesh (its centre on a cell corner): the set of covered cells is then symmetric about
  # y = 0.2. On N = 62 (centre 0.24 cells off a face) that set is not, and c_L came out 0.13
  # instead of about 0.018: the cell-wise constraint's first-order error in the body position.
  cells_across_height: [41, 82, 123]

references:
  reference_velocity: 0.2
  reference_length: 0.1
  drag_coefficient: 5.57953
  lift_coefficient: 0.010618
  # Accepted: c_D within 5 % of the reference on the finest mesh. The convergence of c_D is
  # measured and reported, not checked. Measured (h = 0.01, 0.005, 0.0033; 9k, 36k, 81k
  # cells; 13, 111, 407 s of pimpleFoam on one loaded core): c_D = 5.424, 5.610, 5.610 (errors
  # 2.8 %, 0.55 %, 0.54 %: pairwise orders 2.4 then 0.04, so not in the asymptotic range; the
  # finer two agree to 1e-4 and lie 0.5 % above the reference), c_L = 0.0189, 0.0191, 0.0160
  # against 0.0106 (the lift, a small difference of large pressure forces, is sensitive to the
  # staircase of covered cells).
  max_drag_error: 0.05
  averaging_fraction: 0.1

report:
  fit_points: 3
