"""The case specs and analyses of taylor_couette and stokes_layer without OpenFOAM: the specs
pass the driver's checks, the errors of the exact fields are zero, a perturbed field gives
the expected error, and the time controls follow the study file."""


import numpy as np
import pytest

import fluid_case
import stokes_layer
import stokes_layer_analytic
import taylor_couette
import taylor_couette_analytic



@pytest.fixture(scope="module")
def couette(load_shipped_study):
    return load_shipped_study("taylor_couette")


@pytest.fixture(scope="module")
def layer(load_shipped_study):
    return load_shipped_study("stokes_layer")


def test_couette_specs_are_valid_and_rotate_the_cylinder_only(couette):
    for case in taylor_couette.cases(couette):
        spec = fluid_case.normalise_spec(taylor_couette.spec(couette, case))
        cylinder, outer = spec["bodies"]
        assert cylinder["motion"]["angular_velocity"][2] == couette["motion"]["angular_velocity"]
        assert "motion" not in outer
        # The annulus covers the box's corners.
        assert outer["shape"]["outer_radius"] > np.sqrt(2) * couette["geometry"]["box_width"] / 2
        h = taylor_couette.cell_size(couette, case)
        assert couette["fluid"]["nu"] * spec["time"]["delta_t"] / h**2 <= couette["time"]["max_diffusion_number"] + 1e-9


def test_couette_profile_errors_of_the_exact_and_a_perturbed_field(couette):
    geometry = couette["geometry"]
    omega = couette["motion"]["angular_velocity"]
    c = taylor_couette.centre(couette)
    rng = np.random.default_rng(0)
    radius = rng.uniform(0.0, 0.55, 2000)
    angle = rng.uniform(0, 2 * np.pi, 2000)
    points = np.stack([c[0] + radius * np.cos(angle), c[1] + radius * np.sin(angle), 0 * radius], axis=1)
    u_theta = taylor_couette_analytic.azimuthal_velocity(np.maximum(radius, 1e-9), geometry["inner_radius"],
                                                         geometry["outer_radius"], omega)
    velocity = np.stack([-u_theta * np.sin(angle), u_theta * np.cos(angle), 0 * radius], axis=1)
    free = np.ones(len(points), dtype=bool)
    exact = taylor_couette.profile_errors(points, velocity, free, couette)
    assert exact["profile_l2_error"] < 1e-12 and exact["radial_velocity_max"] < 1e-12
    assert len(exact["profile_radii"]) == 20
    perturbed = taylor_couette.profile_errors(points, velocity * 1.01, free, couette)
    gap = (radius > geometry["inner_radius"]) & (radius < geometry["outer_radius"])
    expected = 0.01 * np.sqrt(np.mean(u_theta[gap] ** 2)) / (omega * geometry["inner_radius"])
    assert perturbed["profile_l2_error"] == pytest.approx(expected, rel=1e-12)


def test_mean_torque_averages_the_end_of_the_history():
    history = {"time": np.linspace(0, 10, 11), "torque_z": np.arange(11.0)}
    assert taylor_couette.mean_torque(history, 0.2, 0.5) == pytest.approx(9.0 / 0.5)


def test_stokes_layer_specs_time_and_motion(layer):
    period = 2 * np.pi / layer["motion"]["angular_frequency"]
    for case in stokes_layer.cases(layer):
        spec = fluid_case.normalise_spec(stokes_layer.spec(layer, case))
        n = stokes_layer.resolution(layer, case)
        steps = spec["time"]["end_time"] / spec["time"]["delta_t"]
        assert steps == pytest.approx(layer["time"]["periods"] * layer["sweep"]["steps_per_period_per_cell"] * n)
        plate = spec["bodies"][0]["shape"]["boxes"][0]
        stroke = layer["motion"]["amplitude"] / layer["motion"]["angular_frequency"]
        assert plate[0] < -stroke and plate[2] > spec["mesh"]["upper"][0] + stroke
        assert plate[3] == pytest.approx(layer["geometry"]["plate_cells"] * stokes_layer.cell_size(layer, case))
    sine = stokes_layer.motion_entry({**layer, "motion": {**layer["motion"], "function": "sine"}})
    assert "type sine" in sine and f"t0 {-period / 4!r}" in sine


def test_tabulated_cosine_has_exact_zeros_and_the_amplitude(layer):
    motion = {**layer["motion"], "function": "table", "samples_per_period": 16}
    text = stokes_layer.motion_entry({**layer, "motion": motion})
    assert text.startswith("table (")
    rows = [row.strip("() ").split() for row in text[len("table ("):-1].split(") (")]
    times = np.array([float(row[0].strip("(")) for row in rows])
    values = np.array([float(row[1].strip("(")) for row in rows])
    period = 2 * np.pi / motion["angular_frequency"]
    assert len(rows) == layer["time"]["periods"] * 16 + 1 and times[-1] == pytest.approx(layer["time"]["periods"] * period)
    assert np.allclose(values, motion["amplitude"] * np.cos(2 * np.pi * times / period), atol=1e-15)
    assert np.all(values[4::8] == 0.0)  # the zeros of the cosine, exactly
    with pytest.raises(ValueError, match="samples_per_period = 18"):
        stokes_layer.motion_entry({**layer, "motion": {**motion, "samples_per_period": 18}})


def test_stokes_layer_profile_error_of_the_exact_and_a_shifted_solution(layer):
    delta = stokes_layer.depth(layer)
    y = 0.01 + np.linspace(0.1, 8, 200) * delta
    motion = layer["motion"]
    u = stokes_layer_analytic.velocity(y, 1.3, motion["amplitude"], layer["fluid"]["nu"],
                                       motion["angular_frequency"], 0.01)
    assert stokes_layer.profile_error(y, u, 1.3, layer, 0.01) == (0.0, 0.0)
    l2, largest = stokes_layer.profile_error(y, u + 0.001 * motion["amplitude"], 1.3, layer, 0.01)
    assert l2 == pytest.approx(0.001) and largest == pytest.approx(0.001)


def test_samples_must_divide_the_period(layer):
    bad = {**layer, "sweep": {**layer["sweep"], "samples_per_period": 7}}
    with pytest.raises(ValueError, match="samples_per_period = 7"):
        stokes_layer.time_control(bad, "r0")
