"""Stokes' second problem: a plate at y = y_p oscillating in its own plane
with velocity U cos(omega t) along x under a semi-infinite fluid at rest
far away. The periodic (after the start-up) solution is

    u(y, t) = U exp(-eta) cos(omega t - eta),   eta = (y - y_p) / delta,
    delta = sqrt(2 nu / omega),

a shear wave damped by e per delta.
"""

import numpy as np


def penetration_depth(viscosity: float, angular_frequency: float) -> float:
    if not viscosity > 0 or not angular_frequency > 0:
        raise ValueError(f"nu = {viscosity}, omega = {angular_frequency}: both must be positive")
    return float(np.sqrt(2.0 * viscosity / angular_frequency))


def velocity(y, t, amplitude: float, viscosity: float, angular_frequency: float, plate_position: float = 0.0):
    delta = penetration_depth(viscosity, angular_frequency)
    eta = (np.asarray(y, dtype=float) - plate_position) / delta
    return amplitude * np.exp(-eta) * np.cos(angular_frequency * np.asarray(t, dtype=float) - eta)
