# taylor_couette: an immersed cylinder of radius R1 turning at Omega inside a fixed immersed
# outer wall of inner radius R2, in a square 2D box (Re = Omega R1 (R2 - R1) / nu = 2.5):
# u_theta(r) = A r + B / r and the torque per unit length 4 pi mu R1^2 R2^2 Omega / (R2^2 - R1^2)
# against the analytic solution at >= 3 resolutions, observed orders.
kind: taylor_couette
description: >
  Circular Couette flow between an immersed rotating cylinder and an immersed fixed outer
  wall: velocity profile and torque against the analytic solution.

fluid:
  nu: 1.0e-2    # m^2/s
  rho: 1000.0   # kg/m^3

geometry:
  inner_radius: 0.25     # R1 [m]
  outer_radius: 0.5      # R2 [m]
  box_width: 1.1         # square fluid box [m], centred on the cylinders
  thickness_2d: 0.01

motion:
  angular_velocity: 0.4  # Omega [rad/s], about z

time:
  # In units of the viscous time (R2 - R1)^2 / nu = 6.25 s: the start-up decays as
  # exp(-pi^2 t nu / (R2 - R1)^2), to ~5e-5 at the end. The step is also kept below
  # max_diffusion_number h^2 / nu (cells cut by moving bodies).
  end_time_viscous: 1.0
  # 200 steps: the multiplier takes one Uzawa step per time step, and the turning polygon's
  # rim cells change every step.
  delta_t_viscous: 0.005
  max_diffusion_number: 8.0

numerics:
  # Cylinder polygon edge in fluid cells (a finer polygon turns through the rim cells with
  # smaller changes of chi per step).
  body_mesh_size_cells: 0.5
  # The torque is averaged over this last fraction of the run (the turning polygon makes it
  # flicker from step to step).
  torque_average_fraction: 0.2

sweep:
  cells_across: [44, 88, 176]

references:
  # The cell-wise constraint moves each wall by about half a cell: first-order errors.
  expected_order: {profile_l2_error: 1.0, torque_relative_error: 1.0}
  order_tolerance: 0.3
  max_relative_error: {profile_l2_error: 0.05, torque_relative_error: 0.1}

report:
  fit_points: 3
