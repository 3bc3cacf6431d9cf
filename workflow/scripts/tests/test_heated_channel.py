"""heated_channel without OpenFOAM: case specs the driver accepts (the whole inflow passes
the gap, walls from the channel's start), time controls, the bulk temperature and the decay
fit on synthetic fields, and the report on synthetic case metrics."""

import json

import numpy as np
import pytest

import fluid_case
import heated_channel
import heated_channel_analytic as analytic
import heated_channel_report



@pytest.fixture(scope="module")
def study(load_shipped_study):
    return load_shipped_study("heated_channel")


def test_specs_carry_the_inflow_through_the_gap(study):
    for case in heated_channel.cases(study):
        spec = fluid_case.normalise_spec(heated_channel.spec(study, case))
        cells = heated_channel.layout(study, case)
        inlet = spec["boundaries"]["xmin"]
        # (2/3) u_max over the box height is the gap's mean velocity times H.
        flow = 2 / 3 * inlet["max_velocity"] * cells["height"]
        assert flow == pytest.approx(cells["mean_velocity"] * cells["gap"], rel=1e-12)
        assert analytic.peclet(cells["mean_velocity"], cells["gap"], heated_channel.diffusivity(study)) == \
            pytest.approx(cells["peclet"])
        lower, upper = spec["bodies"][0]["shape"]["boxes"]
        assert lower[0] == pytest.approx(cells["upstream"]) and lower[3] == pytest.approx(cells["wall"])
        assert upper[1] == pytest.approx(cells["height"] - cells["wall"])
        timing, h = spec["time"], cells["h"]
        assert study["fluid"]["nu"] * timing["delta_t"] / h**2 <= study["time"]["max_diffusion_number"] + 1e-9
        assert 1.5 * cells["mean_velocity"] * timing["delta_t"] / h <= study["time"]["max_courant"] + 1e-9


def test_bulk_temperature_and_decay_fit():
    grid = [5, 3, 1]
    u = np.tile([0.0, 2.0, 0.0], (5, 1)).T.ravel()  # rows of 5 columns: only the middle row flows
    t = np.arange(15.0)
    assert np.allclose(heated_channel.bulk_profile(u, t, grid), t[5:10])
    x = np.linspace(0, 0.02, 200)
    theta = 0.7 * np.exp(-150.0 * x)
    rate, points = heated_channel.fit_decay(x, theta, 0.001, 0.018, 1e-4)
    assert rate == pytest.approx(150.0, rel=1e-10) and 0 < points < 200
    with pytest.raises(ValueError, match="fewer than 3 columns"):
        heated_channel.fit_decay(x, theta, 0.0190, 0.01915, 1e-4)


def test_report_on_synthetic_cases(tmp_path, study):
    paths = []
    for case in heated_channel.cases(study):
        cells = heated_channel.layout(study, case)
        reference = analytic.decay_rate(cells["peclet"])
        # A first-order low bias in h, as the wider effective gap gives.
        rate = reference * (1 - cells["h"] / cells["gap"])
        x = np.linspace(0, cells["length"], 50)
        metrics = {"case": case, "stable": True, "reason": "completed", "cells": 10, "steps": 10,
                   "wall_seconds": {"solver": 1.0 / cells["h"], "total": 1.0},
                   "parameters": {"peclet": cells["peclet"]}, "x": x.tolist(),
                   "theta_bulk": np.exp(-rate * x / cells["gap"]).tolist(),
                   "decay_rate_times_gap": rate, "nusselt": rate * cells["peclet"] / 2,
                   "reference_nusselt": reference * cells["peclet"] / 2,
                   "nusselt_relative_error": cells["h"] / cells["gap"],
                   "outlet_effectiveness": 1 - np.exp(-rate * 20), "heat_flow_per_depth": 1.0}
        path = tmp_path / f"{case}.json"
        path.write_text(json.dumps(metrics))
        paths.append(path)
    page, rows, metrics = heated_channel_report.build(paths, "heated_channel", study)
    assert metrics["convergence"]["nusselt_relative_error"]["observed_order"] == pytest.approx(1.0)
    assert metrics["peclet_sweep"]["passed"] and metrics["verdict"]["passed"]
    assert "From diffusive to convective transfer" in page and len(rows) == len(paths)
