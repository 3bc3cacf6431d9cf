# fracture_flow: pressure-driven flow between two immersed walls of a 2D fracture (seeds:
# channeling in a closing fracture). Water-like fluid, millimetre apertures, Re ~ 1.
#   smooth walls: flow rate against the cubic law Q = W w^3 / (12 mu) (-dp/dx), apertures x
#     resolutions; observed order of the error in h (the cell-wise wall sits at the centre of
#     the outermost covered cell: first order, Q ~ (w + h)^3 for surfaces on cell faces);
#   rough walls: seeded self-affine walls at decreasing mean aperture: flow rate against the
#     cubic law of the mean and of the hydraulic aperture <a^-3>^(-1/3), channeling map.
kind: fracture_flow
description: >
  Flow rate between smooth and self-affine rough immersed fracture walls against the cubic
  law, with channeling maps, as the mean aperture closes.

fluid:
  nu: 1.0e-6    # m^2/s
  rho: 1000.0   # kg/m^3

driving:
  pressure_gradient: -12.0   # dp/dx [Pa/m]: u_mean = w^2 (-dp/dx) / (12 mu) = 1 mm/s at w = 1 mm

geometry:
  box:
    length: 8.0e-3        # period along x of the rough cases [m]
    height: 3.0e-3        # the walls fill the box outside the fracture
    thickness_2d: 1.0e-4

time:
  # In units of the viscous time a_max^2 / nu of the case's widest local gap: the start-up
  # decays as exp(-pi^2 t nu / a^2), to ~5e-5 over the run (implicit Euler damps it by
  # 1 / (1 + pi^2 dt nu / a^2) per step). Rough cases also keep nu dt / h^2 below
  # sweep.rough.max_diffusion_number.
  delta_t_viscous: 0.01
  end_time_viscous: 1.0

sweep:
  smooth:
    # Wall surfaces at height / 2 +- w / 2 lie on cell faces at every resolution below.
    apertures: [0.5e-3, 1.0e-3, 1.5e-3]
    cells_across: [48, 96, 192, 384]
    cells_along: 4
  rough:
    mean_apertures: [1.5e-3, 1.2e-3, 0.9e-3, 0.7e-3]
    roughness: {hurst: 0.8, rms: 0.1e-3, correlation_length: 1.0e-3}
    seed: 2020
    profile_points: 256
    cells_across: 96
    cells_along: 256
    # Cells cut by the rough walls: measured unstable at nu dt / h^2 = 46, stable at 9.
    max_diffusion_number: 8.0

references:
  # Smooth walls: the error against the cubic law falls as O(h) (expected order 1, lower
  # bound expected - tolerance); a case whose error exceeds max_relative_error fails.
  expected_order: 1.0
  order_tolerance: 0.25
  max_relative_error: 0.5
  # Rough walls: the flow rate lies within this factor of the hydraulic-aperture cubic law
  # (the local cubic law ignores the walls' slopes; the cell-wise walls widen every gap by
  # about one cell).
  rough_flow_rate_factor: 1.5

report:
  fit_points: 3
