"""Circular Couette flow between an inner cylinder of radius R1 turning at
Omega and a fixed outer cylinder of radius R2 (Stokes or Navier-Stokes: the
azimuthal flow is exact for both, the centrifugal term only sets the
pressure).

    u_theta(r) = A r + B / r,   A = -Omega R1^2 / (R2^2 - R1^2),
                                B =  Omega R1^2 R2^2 / (R2^2 - R1^2)

The shear stress tau_r_theta = mu r d/dr(u_theta / r) = -2 mu B / r^2, so
the torque per unit length that the fluid exerts on the inner cylinder is
    T = 2 pi R1 * R1 * tau(R1) = -4 pi mu B = -4 pi mu R1^2 R2^2 Omega / (R2^2 - R1^2),
opposing the rotation; the outer wall feels +4 pi mu B (the same torque at
every radius: the angular momentum flux is constant across the gap).
"""

import numpy as np


def coefficients(inner_radius: float, outer_radius: float, angular_velocity: float) -> tuple[float, float]:
    if not 0 < inner_radius < outer_radius:
        raise ValueError(f"radii R1 = {inner_radius}, R2 = {outer_radius}: need 0 < R1 < R2")
    gap = outer_radius**2 - inner_radius**2
    return (-angular_velocity * inner_radius**2 / gap,
            angular_velocity * inner_radius**2 * outer_radius**2 / gap)


def azimuthal_velocity(r, inner_radius: float, outer_radius: float, angular_velocity: float):
    a, b = coefficients(inner_radius, outer_radius, angular_velocity)
    r = np.asarray(r, dtype=float)
    return a * r + b / r


def torque_magnitude_per_length(viscosity: float, inner_radius: float, outer_radius: float,
                                angular_velocity: float) -> float:
    """|T| = 4 pi mu R1^2 R2^2 |Omega| / (R2^2 - R1^2); the fluid's torque on the
    inner cylinder has the sign opposite to Omega. mu is the dynamic viscosity
    (rho nu)."""
    _, b = coefficients(inner_radius, outer_radius, angular_velocity)
    return 4.0 * np.pi * viscosity * abs(b)


def polar_components(points: np.ndarray, velocity: np.ndarray, centre) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """r, u_r, u_theta of 2D velocities (the first two columns) at points,
    about centre."""
    dx = points[:, 0] - centre[0]
    dy = points[:, 1] - centre[1]
    r = np.hypot(dx, dy)
    u_r = (velocity[:, 0] * dx + velocity[:, 1] * dy) / r
    u_theta = (velocity[:, 1] * dx - velocity[:, 0] * dy) / r
    return r, u_r, u_theta
