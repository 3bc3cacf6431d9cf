"""Stokes' second problem: the solution satisfies u_t = nu u_yy (finite
differences) and the plate condition; bad parameters are named."""

import numpy as np
import pytest

import stokes_layer_analytic as sl

U, NU, OMEGA, Y_PLATE = 0.2, 1e-3, 4.0, 0.1


def test_velocity_solves_the_diffusion_equation():
    delta = sl.penetration_depth(NU, OMEGA)
    y = Y_PLATE + np.linspace(0, 6 * delta, 601)
    t = np.linspace(0, 2 * np.pi / OMEGA, 401)
    yy, tt = np.meshgrid(y, t, indexing="ij")
    u = sl.velocity(yy, tt, U, NU, OMEGA, Y_PLATE)
    u_t = np.gradient(u, t[1] - t[0], axis=1)
    u_yy = np.gradient(np.gradient(u, y[1] - y[0], axis=0), y[1] - y[0], axis=0)
    residual = (u_t - NU * u_yy)[3:-3, 3:-3]
    assert np.abs(residual).max() < 1e-3 * U * OMEGA


def test_plate_condition_and_decay():
    delta = sl.penetration_depth(NU, OMEGA)
    assert delta == pytest.approx(np.sqrt(2 * NU / OMEGA))
    t = np.linspace(0, 3, 50)
    assert np.allclose(sl.velocity(Y_PLATE, t, U, NU, OMEGA, Y_PLATE), U * np.cos(OMEGA * t), atol=1e-15)
    envelope = max(abs(sl.velocity(Y_PLATE + 3 * delta, tt, U, NU, OMEGA, Y_PLATE)) for tt in np.linspace(0, 2 * np.pi / OMEGA, 400))
    assert envelope == pytest.approx(U * np.exp(-3), rel=1e-3)


def test_bad_parameters_are_named():
    with pytest.raises(ValueError, match="omega = -1"):
        sl.penetration_depth(NU, -1)
