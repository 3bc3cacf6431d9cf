# manufactured_elasticity: convergence of fsci-solid's small-strain elasticity to a manufactured
# displacement on the unit square (plane strain) and cube, Q1 and Q2. The displacement is
# prescribed on the whole boundary; the body force f = −∇·σ(u) is derived from the expressions
# below by workflow/scripts/solid_manufactured.py (sympy) and written into each case's .prm, and
# fsci-solid's Verification section integrates the L2 and H1-seminorm errors at the end.
kind: manufactured_elasticity
description: >
  Observed L2 and H1-seminorm convergence orders of the displacement against a manufactured
  solution, 2D (plane strain) and 3D, Q1 and Q2 Lagrange elements.

material:
  youngs_modulus: 1.0e+9
  poisson_ratio: 0.3

# sympy syntax in x, y (, z); not zero on the boundary, so the Dirichlet data are exercised.
manufactured_solution:
  displacement_2d:
    - "1e-3*sin(pi*x)*cos(pi*y/2) + 1e-4*x*y"
    - "1e-3*exp(x)*sin(pi*y) - 2e-4*x**2"
  displacement_3d:
    - "1e-3*sin(pi*x)*cos(pi*y/2)*cos(pi*z/2)"
    - "1e-3*exp(x)*sin(pi*y)*(1 + z**2)"
    - "1e-3*cos(pi*x/2)*sin(pi*z)*(1 + y)"

numerics:
  linear_solver_tolerance: 1.0e-12

sweep:
  dims: [2, 3]
  degrees: [1, 2]
  # Global refinements of the unit square/cube: h = 2^-r.
  refinements_2d: [2, 3, 4, 5, 6]
  # 3D stops at 8³ cells: the 16³ Q2 case alone takes a minute here.
  refinements_3d: [1, 2, 3]

references:
  # Q_p: ‖u − u_h‖_L2 = O(h^(p+1)), |u − u_h|_H1 = O(h^p).
  expected_order:
    displacement_L2_error: {q1: 2.0, q2: 3.0}
    displacement_H1_seminorm_error: {q1: 1.0, q2: 2.0}
  order_tolerance: 0.15

report:
  fit_points: 3
