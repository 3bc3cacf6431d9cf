# poiseuille_immersed (fsci issue 3, validation 1): plane Poiseuille flow between two walls
# H = 1 apart, periodic in x, driven by a uniform body force G, steady state
#   u(y) = G / (2 nu) y (H - y),   Q = G H^3 / (12 nu) per unit depth.
# Two methods at the same cells across the gap:
#   immersed     the walls are immersed solid slabs 0.25 thick (gmsh triangles, written by
#                the pipeline) in a mesh 1.5 high, held by fictitiousDomainSource in pimpleFoam;
#   body_fitted  plain Debian pimpleFoam on a mesh of the gap with no-slip walls.
# The slab surfaces lie on cell faces at every resolution. The cell-wise constraint u = 0 in
# every covered cell puts the wall at the centre of the outermost covered cell, h/2 inside the
# slab: the immersed channel is H + h wide, which makes the error first order in h. The
# immersed_centred cases shift the mesh by h/2 so that the slab surfaces pass through cell
# centres: the outermost covered cells are then centred on the surfaces and the channel has its
# true width.
kind: poiseuille_immersed
description: >
  Immersed-slab walls against a body-fitted channel for plane Poiseuille flow: velocity profile
  and flow rate against the analytic solution, observed order, error against run time.

geometry:
  gap: 1.0
  slab_thickness: 0.25
  length: 0.1
  thickness_2d: 0.025

fluid:
  nu: 1.0

drive:
  acceleration: 8.0

numerics:
  # 20 viscous times H^2 / (pi^2 nu): steady to exp(-20) ~ 2e-9 of the centreline velocity.
  end_time: 2.0
  # pimpleFoam's periodic channel grows a round-off mode of U_y when nu dt / dx^2 is large:
  # measured stable at 4 (dx = length / cells_along = 0.05), unstable at 8 on the coarsest mesh.
  delta_t: 0.01
  cells_along: 2
  tolerance: 1.0e-12

sweep:
  # h = 1/8 ... 1/64; 0.25 / h is whole at every resolution.
  cells_across_gap: [8, 16, 32, 64]
  methods: [immersed, immersed_centred, body_fitted]

references:
  # immersed: first order, the wall-position error h/2 at each wall (see above).
  # body_fitted: second order, the finite-volume scheme with the half-cell wall gradient.
  # immersed_centred: exact to the solver tolerance, no order expected (its flow rate, summed
  # over the cells of the gap, is the trapezoidal rule: second order).
  expected_order:
    immersed: 1.0
    body_fitted: 2.0
  order_tolerance: 0.2
  # Largest accepted max-norm profile error relative to the centreline velocity, finest mesh:
  # immersed ~ 2 h/H = 3 % at h = 1/64; body-fitted well below 1e-3.
  max_relative_error:
    immersed: 0.05
    immersed_centred: 1.0e-5
    body_fitted: 1.0e-3

report:
  fit_points: 3
