"""Study kind immersed_body (the shipped study: Schäfer–Turek 2D-1): its case specs, the drag
and lift coefficients of a force history, the Richardson order of the report, the report's
verdict, and one short real case on a coarse mesh through the driver (library from
$FSCI_BUILD_DIR/openfoam/lib; missing = failure)."""

import json
import math

import numpy as np
import pytest

import fluid_case
import fluid_immersed_body
import fluid_immersed_body_report

@pytest.fixture
def study(load_shipped_study):
    return load_shipped_study("immersed_body")


def test_the_shipped_study_is_schaefer_turek_2d1(study):
    assert study["channel"]["length"] == 2.2 and study["channel"]["height"] == 0.41
    assert study["body"]["shape"] == {"kind": "circle", "centre": [0.2, 0.2], "radius": 0.05}
    # Re = U_mean D / nu = 20 with U_mean = 2/3 U_max.
    mean = 2 / 3 * study["inflow"]["max_velocity"]
    assert study["references"]["reference_velocity"] == pytest.approx(mean)
    assert mean * 2 * 0.05 / study["fluid"]["nu"] == pytest.approx(20)
    assert len(fluid_immersed_body.cases(study)) >= 3


def test_case_spec_keeps_the_courant_number_and_divides_the_end_time(study):
    spec = fluid_case.normalise_spec(fluid_immersed_body.case_spec(study, "r0"))
    h = 0.41 / 41
    assert spec["mesh"]["cells"] == [220, 41, 1]
    courant = study["inflow"]["max_velocity"] * spec["time"]["delta_t"] / h
    assert courant <= study["numerics"]["courant"] + 1e-12
    steps = spec["time"]["end_time"] / spec["time"]["delta_t"]
    assert steps == pytest.approx(round(steps), abs=1e-9)
    assert spec["boundaries"]["xmin"] == {"kind": "inlet", "profile": "parabolic", "max_velocity": 0.3}
    assert spec["boundaries"]["xmax"]["kind"] == "outlet" and spec["boundaries"]["ymin"]["kind"] == "wall"
    body = spec["bodies"][0]
    assert body["shape"]["kind"] == "circle" and body["shape"]["mesh_size"] == pytest.approx(0.5 * h)


def test_coefficients_are_per_unit_depth(study):
    spec = fluid_immersed_body.case_spec(study, "r0")
    history = {"time": np.array([1.0, 2.0]), "force_x": np.array([0.001, 0.002]),
               "force_y": np.array([0.0, -0.001])}
    coefficient = fluid_immersed_body.coefficients(history, spec, study)
    # c = 2 F / (rho U^2 D depth) with U = 0.2, D = 0.1, depth = 0.01.
    scale = 0.5 * 1.0 * 0.2**2 * 0.1 * 0.01
    assert np.allclose(coefficient["drag"], [0.001 / scale, 0.002 / scale])
    assert np.allclose(coefficient["lift"], [0.0, -0.001 / scale])


def test_richardson_recovers_order_and_limit():
    h = [0.01, 0.0066, 0.005]
    values = [5.5 + 3.0 * x**1.3 for x in h]
    order, limit = fluid_immersed_body_report.richardson(h, values)
    assert order == pytest.approx(1.3, rel=1e-9) and limit == pytest.approx(5.5, rel=1e-12)
    assert fluid_immersed_body_report.richardson(h, [5.4, 5.7, 5.6]) == (None, None)


def synthetic_case(name, h, drag, lift, stable=True):
    case = {"case": name, "stable": stable, "reason": "completed" if stable else "timed out after 5 s",
            "wall_seconds": {"solver": 10.0 / h}, "cells": int(1 / h**2), "steps": 100}
    if stable:
        case.update(h=h, drag_coefficient=drag, lift_coefficient=lift,
                    drag_error=abs(drag - 5.57953) / 5.57953, lift_error=abs(lift - 0.010618),
                    coefficient_history={"time": [0.0, 1.0], "drag": [drag, drag], "lift": [lift, lift]})
    return case


def write_cases(tmp_path, cases):
    paths = []
    for case in cases:
        path = tmp_path / case["case"] / "metrics.json"
        path.parent.mkdir(parents=True)
        path.write_text(json.dumps(case))
        paths.append(path)
    vtk = path.parent.parent / "vtk.json"
    vtk.write_text(json.dumps({"files": [], "reason": "no mesh"}))
    return paths, [vtk]


def test_the_report_passes_a_converging_drag_and_fails_a_failed_case(tmp_path, study):
    h = [0.01, 0.0066, 0.005]
    cases = [synthetic_case(f"r{i}", x, 5.57953 + 2.0 * x, 0.0106) for i, x in enumerate(h)]
    paths, vtk = write_cases(tmp_path / "good", cases)
    page, rows, metrics, _ = fluid_immersed_body_report.build(paths, vtk, "st", study)
    assert metrics["verdict"]["passed"], metrics["verdict"]
    assert metrics["drag_coefficient"]["observed_order"] == pytest.approx(1.0, rel=1e-6)
    assert metrics["drag_coefficient"]["extrapolated"] == pytest.approx(5.57953, rel=1e-9)
    assert "Verdict: PASSED" in page and len(rows) == 3
    # With an expected order, a non-monotone c_D fails the check.
    study["references"].update(expected_order=0.8, order_tolerance=0.3)
    cases[1] = synthetic_case("r1", 0.0066, 5.7, 0.0106)
    paths, vtk = write_cases(tmp_path / "not_monotone", cases)
    _, _, metrics, _ = fluid_immersed_body_report.build(paths, vtk, "st", study)
    assert metrics["drag_coefficient"]["observed_order"] is None
    assert "c_D order None below 0.8" in metrics["verdict"]["summary"]
    del study["references"]["expected_order"]

    cases[-1] = synthetic_case("r2", 0.005, None, None, stable=False)
    paths, vtk = write_cases(tmp_path / "bad", cases)
    page, rows, metrics, _ = fluid_immersed_body_report.build(paths, vtk, "st", study)
    assert not metrics["verdict"]["passed"] and metrics["stable"] is False
    assert "1 of 3 cases are unstable or failed" in page


def test_a_coarse_case_runs_and_reports_its_coefficients(tmp_path, study, openfoam_tools):
    """Schäfer–Turek on a 16-cell-high mesh for 1 s: a real force history, turned into
    coefficients of the right sign and size (c_D of a developing flow around the cylinder)."""
    study["sweep"]["cells_across_height"] = [16]
    study["numerics"].update(end_time=1.0, courant=0.5)
    spec = fluid_immersed_body.case_spec(study, "r0")
    with (tmp_path / "log").open("w") as log:
        metrics = fluid_case.run_case(spec, tmp_path / "case", openfoam_tools, 1, 120, log)
    assert metrics["stable"], metrics["reason"]
    metrics["case"] = "r0"
    result = fluid_immersed_body.case_metrics(metrics["spec"], tmp_path / "case", metrics, study)
    assert result["h"] == pytest.approx(0.41 / 16)
    assert 2.0 < result["drag_coefficient"] < 20.0, result["drag_coefficient"]
    # 4 cells across the diameter: a lopsided staircase of covered cells, so some lift.
    assert abs(result["lift_coefficient"]) < result["drag_coefficient"]
    history = result["coefficient_history"]
    assert len(history["time"]) > 10 and all(math.isfinite(v) for v in history["drag"])
