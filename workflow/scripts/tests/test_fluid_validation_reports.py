"""The reports of fracture_flow, taylor_couette and stokes_layer on small synthetic case
metrics: observed orders of made-up first-order errors, verdicts, a failed case kept and
named, every study-level key there."""

import numpy as np
import pytest

import fracture_flow
import fracture_flow_report
import stokes_layer
import stokes_layer_report
import taylor_couette
import taylor_couette_report

def base(case, stable=True, seconds=1.0):
    return {"case": case, "stable": stable, "reason": "completed" if stable else "FOAM FATAL ERROR: x",
            "cells": 100, "steps": 10, "wall_seconds": {"solver": seconds, "total": seconds + 1}}


def test_resolution_sweep_reports_find_the_order_and_keep_failed_cases(tmp_path, write_case_metrics,
                                                                       load_shipped_study):
    for kind, module, report, errors in (
        ("taylor_couette", taylor_couette, taylor_couette_report, taylor_couette_report.ERRORS),
        ("stokes_layer", stokes_layer, stokes_layer_report, stokes_layer_report.ERRORS),
    ):
        study = load_shipped_study(kind)
        cases = []
        for case in module.cases(study):
            h = module.cell_size(study, case)
            cases.append({**base(case, seconds=1 / h), "cell_size": h,
                          **{error: 0.5 * h / module.cell_size(study, "r0") * 0.04 for error in errors}})
        page, rows, metrics = report.build(write_case_metrics(tmp_path, cases), kind, study)
        for error in errors:
            assert metrics["convergence"][error]["observed_order"] == pytest.approx(1.0, abs=1e-9)
        assert metrics["verdict"]["passed"] and metrics["stable"]
        assert "PASSED" in page and len(rows) == len(cases)

        cases[-1] = base(cases[-1]["case"], stable=False)
        page, rows, metrics = report.build(write_case_metrics(tmp_path, cases), kind, study)
        assert not metrics["stable"] and not metrics["verdict"]["passed"]
        assert cases[-1]["case"] in metrics["reason"]
        assert "FAILED" in page and "1 of" in page


def test_fracture_flow_report_orders_ratios_and_channeling_map(tmp_path, write_case_metrics, load_shipped_study):
    study = load_shipped_study("fracture_flow")
    cases = []
    for case in fracture_flow.cases(study):
        parameters = fracture_flow.parse_case(study, case)
        h = study["geometry"]["box"]["height"] / parameters["cells"][1]
        metrics = {**base(case, seconds=1e-4 / h), "apertures": {"mean": parameters["aperture"],
                                                               "hydraulic": 0.9 * parameters["aperture"]}}
        if parameters["walls"] == "smooth":
            error = 3 * h / parameters["aperture"]
            metrics.update({"relative_error": error, "flow_rate": 1.0 + error, "cubic_law_flow_rate": 1.0})
        else:
            channeling = tmp_path / f"{case}.npz"
            np.savez(channeling, speed=np.ones((4, 8)), length=8e-3, height=3e-3,
                     y_low=np.zeros(16), y_up=np.ones(16) * 1e-3, column_flow_rate=np.ones(8))
            metrics.update({"flow_rate": 0.9, "cubic_law_flow_rate": 1.0,
                            "cubic_law_flow_rate_mean_aperture": 1.3,
                            "flow_rate_over_hydraulic_cubic_law": 0.9,
                            "flow_rate_over_mean_cubic_law": 0.9 / 1.3,
                            "channeling_map": str(channeling)})
        cases.append(metrics)
    page, rows, metrics = fracture_flow_report.build(write_case_metrics(tmp_path, cases), "fracture_flow", study)
    assert all(s["observed_order"] == pytest.approx(1.0, abs=1e-9) for s in metrics["smooth"])
    assert metrics["rough"]["passed"] and metrics["verdict"]["passed"]
    assert "Channeling maps" in page

    # A rough case far above the hydraulic cubic law fails the verdict and is named.
    cases[-1]["flow_rate_over_hydraulic_cubic_law"] = 3.0
    _, _, metrics = fracture_flow_report.build(write_case_metrics(tmp_path, cases), "fracture_flow", study)
    assert not metrics["verdict"]["passed"]
    assert cases[-1]["case"] in metrics["verdict"]["summary"]
