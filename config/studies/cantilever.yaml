# cantilever: a slender plane-strain beam, L/H = 20, ν = 0 (so plane strain is the
# Euler–Bernoulli beam of modulus E), clamped at x = 0, with a shear traction on x = L.
# static: the tip deflection against δ = P L³ / (3 E I) (P = traction × H, I = H³/12) on refined
#   meshes; the remaining difference is the beam's shear deformation, 3EI/(κGAL²) ≈ 1.5e-3.
# vibration: released from the static deflection at t = 0, free vibration with Newmark
#   (β = 1/4, γ = 1/2: no numerical damping); the period from the tip's zero crossings against
#   1/f₁ = 2π / ((1.8751)² √(EI/(ρAL⁴))) at several steps per period, over `periods` periods
#   (Newmark's own period elongation is (ωΔt)²/12: 3.3e-4 at 100 steps per period).
# energy: the drift max |E_n/E_1 − 1| over 100 periods from the solver's summary (value
#   energy_drift, E = kinetic + elastic energy).
# large_deflection: the end load ramped up in load steps with a finite-strain law, against the
#   elastica θ'' = −k cos θ, k = P L²/(E I) (computed by shooting; k = 1: deflection 0.30172 L,
#   shortening 0.05643 L, Bisshopp & Drucker 1945). The probe is at mid-height of the tip, so
#   the beam's thickness adds O(H/L) to the difference.
kind: cantilever
description: >
  Small-deflection tip displacement against Euler–Bernoulli, the first natural frequency of
  free vibration, and the Newmark energy drift over 100 periods.

material:
  youngs_modulus: 200.0e+9
  poisson_ratio: 0.0
  density: 7800.0

geometry:
  length: 1.0
  height: 0.05

load:
  tip_traction: -1.0e+5

numerics:
  linear_solver_tolerance: 1.0e-12
  newmark_beta: 0.25
  newmark_gamma: 0.5

static:
  degree: 2
  cells: [[10, 1], [20, 1], [40, 2], [80, 4]]

vibration:
  degree: 2
  cells: [40, 2]
  steps_per_period: [25, 50, 100]
  periods: 5

# The energy over 100 periods: a coarser beam and fewer steps, since the trapezoidal rule
# conserves the energy of the linear system at any step (its drift is round-off).
energy:
  degree: 2
  cells: [20, 1]
  steps_per_period: 20
  periods: 100

large_deflection:
  material_law: St. Venant-Kirchhoff
  degree: 2
  cells: [40, 2]
  load_parameters: [1, 3]
  load_steps: 10

references:
  tolerances:
    elastica_tip_error: 1.0e-2
    tip_deflection_relative_error: 5.0e-3
    period_relative_error: 5.0e-3
    energy_drift: 1.0e-8
  order_tolerance: 0.0

report:
  fit_points: 2
