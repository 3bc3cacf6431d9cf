"""The study report from synthetic metrics.json files with known orders: the
HTML holds the observed and expected orders and the plots, unstable cases are
marked and left out of the fits, summary.csv and metrics.json agree."""

import base64
import copy
import csv
import json
import re

import pytest

import studies
from transfer_report import case_size, write_report

KNOWN_ORDERS = {"nodal_to_cellwise": 1.1, "round_trip": 0.9, "cellwise_to_nodal": 1.0, "nodal_to_nodal": 2.0}


def synthetic_case(study, case, order_scale=1.0, **overrides):
    parameters = studies.case_parameters(study, case)
    h = parameters["solid_mesh_size"]
    error_order = KNOWN_ORDERS[case.direction] * order_scale
    metrics = {
        "direction": case.direction, "dim": case.dim, "field": "smooth", "threads": 2, "repeat": 3,
        "source": {"path": "a", "cells": int(10 / h ** case.dim), "dofs": 1, "h": h},
        "target": {"path": "b", "cells": int(12 / h ** case.dim), "dofs": 1, "h": 0.9 * h},
        "candidates": 10, "pairs": 5, "nnz": 20,
        "assembly_seconds": 1e-3 * h ** -case.dim, "broad_phase_seconds": 1e-4, "apply_seconds": 1e-6 * h ** -case.dim,
        "l2_error": 0.3 * h ** error_order, "relative_l2_error": 0.6 * h ** error_order,
        "round_trip_l2_error": 0.5 * h ** KNOWN_ORDERS["round_trip"] if case.direction == "nodal_to_cellwise" else None,
        "conservation_defect": 1e-16, "partition_of_unity_defect": 1e-16, "warnings": [],
        "study": "synthetic", "case": case.case_id, "parameters": parameters, "wall_seconds": 0.5,
        "stable": True, "reason": "all errors finite, conservation within tolerance",
    }
    metrics.update(overrides)
    return metrics


@pytest.fixture(scope="module")
def report(tmp_path_factory, shipped_study):
    tmp_path = tmp_path_factory.mktemp("report")
    study = copy.deepcopy(shipped_study)
    paths = []
    for case in studies.transfer_cases(study):
        if case.case_id == "d3_r4_nodal_to_nodal":
            # Unstable with a wild error: it would wreck the fitted order if it were used.
            metrics = synthetic_case(study, case, l2_error=1e3, stable=False,
                                     reason="conservation_defect 1.000e-06 exceeds 1.0e-10")
        elif case.case_id == "d2_r2_cellwise_to_nodal":
            metrics = {"study": "synthetic", "case": case.case_id,
                       "parameters": studies.case_parameters(study, case), "wall_seconds": 0.0,
                       "stable": False, "reason": "exit code 2: target.msh: cell 3 is inverted"}
        else:
            metrics = synthetic_case(study, case)
        path = tmp_path / case.case_id / "metrics.json"
        path.parent.mkdir()
        path.write_text(json.dumps(metrics))
        paths.append(path)
    outputs = {"html": tmp_path / "report.html", "csv": tmp_path / "summary.csv",
               "metrics": tmp_path / "metrics.json"}
    summary = write_report(paths, "synthetic", study, outputs["html"], outputs["csv"], outputs["metrics"])
    return summary, outputs, study


def test_observed_orders_are_the_known_ones(report):
    summary, outputs, study = report
    on_disk = json.loads(outputs["metrics"].read_text())
    assert on_disk == json.loads(json.dumps(summary))
    by_series = {(entry["dim"], entry["series"]): entry for entry in on_disk["series"]}
    assert len(by_series) == 8  # 2 dims x (3 directions + round trip)
    for (dim, name), entry in by_series.items():
        assert entry["observed_order"] == pytest.approx(KNOWN_ORDERS[name], abs=1e-9), (dim, name)
        assert entry["expected_order"] == study["references"]["expected_order"][name]
        assert all(order == pytest.approx(KNOWN_ORDERS[name], abs=1e-9) for order in entry["pairwise_orders"])
    assert by_series[(3, "nodal_to_nodal")]["unstable_cases"] == ["d3_r4_nodal_to_nodal"]
    assert len(by_series[(3, "nodal_to_nodal")]["points"]) == 4
    assert len(by_series[(2, "cellwise_to_nodal")]["pairwise_orders"]) == 3
    # 1.1 >= 1 - 0.25, 0.9 >= 0.75, 2.0 >= 1.75: all meet the expectation.
    assert on_disk["orders_meet_expectation"] is True
    assert on_disk["cases"] == 30 and on_disk["stable_cases"] == 28 and on_disk["all_stable"] is False
    assert set(on_disk["unstable_cases"]) == {"d3_r4_nodal_to_nodal", "d2_r2_cellwise_to_nodal"}


def test_html_states_orders_marks_failures_and_embeds_plots(report):
    _, outputs, _ = report
    text = outputs["html"].read_text()
    assert "2 of 30 cases are unstable or failed" in text
    assert "d2_r2_cellwise_to_nodal" in text and "cell 3 is inverted" in text
    assert text.count("<tr class='unstable'>") == 2
    # Expected beside observed: the row of the 3D P1 -> P1 series.
    assert re.search(r"<td>3</td><td class='text'>solid P1 → solid P1</td><td>2</td><td>2.00</td>", text)
    assert re.search(r"<td>2</td><td class='text'>solid P1 → fluid P0</td><td>1</td><td>1.10</td>", text)
    assert re.search(r"round trip P1 → P0 → P1</td><td>1</td><td>0.90</td>", text)
    images = re.findall(r"src='data:image/png;base64,([A-Za-z0-9+/=]+)'", text)
    assert len(images) == 2
    for image in images:
        assert base64.b64decode(image)[:8] == b"\x89PNG\r\n\x1a\n"
    assert "error against run time" in text
    assert "src='http" not in text and "<link" not in text  # self-contained


def test_summary_csv_has_one_row_per_case(report):
    _, outputs, _ = report
    with open(outputs["csv"]) as stream:
        rows = list(csv.DictReader(stream))
    assert len(rows) == 30
    failed = next(row for row in rows if row["case"] == "d2_r2_cellwise_to_nodal")
    assert failed["stable"] == "False" and failed["l2_error"] == ""
    assert failed["reason"] == "exit code 2: target.msh: cell 3 is inverted"
    good = next(row for row in rows if row["case"] == "d2_r0_nodal_to_nodal")
    assert float(good["transfer_seconds"]) == pytest.approx(1e-3 / 0.01 + 1e-6 / 0.01, rel=1e-12)


def test_orders_below_expectation_are_flagged(tmp_path, study):
    paths = []
    for case in studies.transfer_cases(study):
        path = tmp_path / f"{case.case_id}.json"
        path.write_text(json.dumps(synthetic_case(study, case, order_scale=0.5)))
        paths.append(path)
    summary = write_report(paths, "synthetic", study, tmp_path / "r.html", tmp_path / "s.csv", tmp_path / "m.json")
    verdicts = {(entry["dim"], entry["series"]): entry["meets_expectation"] for entry in summary["series"]}
    # Half the known orders: 0.55, 0.5 and 1.0 are all more than 0.25 below; the round trip
    # keeps its order 0.9 (it does not scale) and passes.
    assert verdicts[(2, "nodal_to_nodal")] is False and verdicts[(3, "cellwise_to_nodal")] is False
    assert verdicts[(2, "round_trip")] is True
    assert summary["orders_meet_expectation"] is False
    assert "below expectation" in (tmp_path / "r.html").read_text()


def test_case_size_falls_back_to_the_study_for_failed_cases(study):
    case = studies.parse_case_id("d2_r3_nodal_to_nodal")
    failed = {"parameters": studies.case_parameters(study, case)}
    resolution = study["sweep"]["resolutions"][3]
    assert case_size(failed) == max(resolution["solid_mesh_size"], resolution["fluid_cell_size"])
    assert case_size(synthetic_case(study, case)) == resolution["solid_mesh_size"]
