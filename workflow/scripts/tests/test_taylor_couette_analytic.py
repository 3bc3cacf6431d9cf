"""The Couette solution: boundary values, the axisymmetric Stokes equation
(checked by finite differences), and the torque formula derived again from
the profile's shear stress."""

import numpy as np
import pytest

import taylor_couette_analytic as tc

R1, R2, OMEGA, MU = 0.25, 0.5, 2.0, 0.3


def test_profile_meets_the_cylinders():
    assert tc.azimuthal_velocity(R1, R1, R2, OMEGA) == pytest.approx(OMEGA * R1, rel=1e-14)
    assert abs(tc.azimuthal_velocity(R2, R1, R2, OMEGA)) < 1e-14


def test_profile_solves_the_azimuthal_stokes_equation():
    """d/dr (1/r d/dr (r u)) = 0, by central differences (error O(dr^2))."""
    r = np.linspace(R1, R2, 2001)
    dr = r[1] - r[0]
    u = tc.azimuthal_velocity(r, R1, R2, OMEGA)
    inner = np.gradient(r * u, dr) / r
    residual = np.gradient(inner, dr)[5:-5]
    assert np.abs(residual).max() < 1e-5 * OMEGA / R1


def test_torque_equals_the_shear_stress_of_the_profile_at_every_radius():
    r = np.linspace(R1, R2, 4001)
    u = tc.azimuthal_velocity(r, R1, R2, OMEGA)
    shear = MU * r * np.gradient(u / r, r[1] - r[0])
    torque = 2 * np.pi * r**2 * shear
    expected = tc.torque_magnitude_per_length(MU, R1, R2, OMEGA)
    assert expected == pytest.approx(4 * np.pi * MU * R1**2 * R2**2 * OMEGA / (R2**2 - R1**2))
    assert np.abs(torque[5:-5] + expected).max() < 1e-6 * expected


def test_polar_components_of_a_rigid_rotation():
    points = np.array([[1.0, 0.5, 0.0], [0.5, 1.5, 0.0]])
    centre = (0.5, 0.5)
    velocity = OMEGA * np.stack([-(points[:, 1] - 0.5), points[:, 0] - 0.5, 0 * points[:, 0]], axis=1)
    r, u_r, u_theta = tc.polar_components(points, velocity, centre)
    assert np.allclose(r, [0.5, 1.0]) and np.allclose(u_r, 0) and np.allclose(u_theta, OMEGA * r)


def test_bad_radii_are_named():
    with pytest.raises(ValueError, match="R1 = 0.6, R2 = 0.5"):
        tc.coefficients(0.6, 0.5, OMEGA)
