# cook_membrane: Cook's tapered panel, the trapezoid (0,0), (48,44), (48,60), (0,44) mm clamped on
# x = 0, a dead shear traction of 6.25 MPa (100 N/mm over the 16 mm edge) on x = 48 mm, ramped
# over the load steps; nearly incompressible neo-Hookean, μ = 80.194 MPa, ν = 0.4999 (κ/μ ≈ 5000).
# The vertical displacement of the top right corner on N × N quadrilateral meshes (gmsh,
# transfinite) against the converged value 6.9083 mm of Elguedj, Bazilevs, Calo & Hughes, CMAME
# 197 (2008) 2732–2762 (128 × 128). mixed_q2: fsci-solid's nearly incompressible element (Q2 with
# the dilatation projected on P1); displacement_q1: compressible neo-Hookean with pure-displacement
# Q1, which locks (shown beside it, not held to the tolerance).
kind: cook_membrane
description: >
  Nearly incompressible Cook's membrane: tip displacement converging to the published reference
  without locking, beside pure-displacement Q1.

material:
  shear_modulus: 80.194e+6
  poisson_ratio: 0.4999
  density: 1000.0

geometry:
  corners: [[0.0, 0.0], [0.048, 0.044], [0.048, 0.060], [0.0, 0.044]]
  probe: [0.048, 0.060]

load:
  traction: 6.25e+6
  # 20: with 10 steps Newton on the Q2 16 × 16 mesh leaves the basin of convergence at t = 0.9
  # (a first increment 40 × the previous step's, residual growing to 2e8 N, on 1 and 2 ranks).
  load_steps: 20

formulations:
  # direct: CG + ML AMG does not converge on the Q2 tangent at κ/μ ≈ 5000 from 16 × 16 on
  # (residual 3e3 after 2000 iterations); the meshes are small enough for a sparse LU.
  mixed_q2: {material_law: nearly incompressible neo-Hookean, degree: 2, linear_solver: direct}
  displacement_q1: {material_law: neo-Hookean, degree: 1}

numerics:
  linear_solver_tolerance: 1.0e-10

sweep:
  elements_per_edge: [2, 4, 8, 16]

references:
  tip_displacement: 6.9083e-3
  tip_relative_tolerance: 1.0e-2
  checked_formulations: [mixed_q2]
  order_tolerance: 0.0

report:
  fit_points: 2
