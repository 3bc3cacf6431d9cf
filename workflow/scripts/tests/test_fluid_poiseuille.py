"""Study kind poiseuille_immersed: its case specs, and the whole DAG (cases, VTK conversion,
report) on a smoke variant of the shipped study in a workflow copy, with the project's library
($FSCI_BUILD_DIR/openfoam/lib; a missing library fails the test): immersed slabs first order
with the walls half a cell inside the slabs, the body-fitted channel second order. Then the
same sweep without the library: the immersed cases fail, the sweep goes on and the report
says so."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest
import yaml

import fluid_case
import fluid_poiseuille

# Measured on 4, 8, 16 cells across the gap: 1.06-1.08 (immersed: the error 2h/H + (h/H)^2 is
# first order with a second-order part) and 2.000 (body-fitted).
ORDER_TOLERANCE = 0.1


@pytest.fixture
def study(load_shipped_study):
    return load_shipped_study("poiseuille_immersed")


def test_cases_are_methods_times_resolutions(study):
    assert fluid_poiseuille.cases(study) == [
        f"{method}_r{index}" for method in ("immersed", "immersed_centred", "body_fitted")
        for index in range(4)]


def test_immersed_mesh_holds_the_slabs_on_cell_faces(study):
    spec = fluid_case.normalise_spec(fluid_poiseuille.case_spec(study, "immersed_r1"))
    # 16 cells across the gap H = 1, 4 across each slab 0.25 thick.
    assert spec["mesh"]["cells"] == [2, 24, 1]
    assert spec["mesh"]["upper"][1] == pytest.approx(1.5)
    assert np.allclose(spec["bodies"][0]["shape"]["boxes"], [[-0.05, 0.0, 0.15, 0.25], [-0.05, 1.25, 0.15, 1.5]])
    centred = fluid_case.normalise_spec(fluid_poiseuille.case_spec(study, "immersed_centred_r1"))
    # Shifted by h/2 with one more cell: the slab surfaces 0.25 and 1.25 are cell centres.
    assert centred["mesh"]["cells"] == [2, 25, 1]
    assert centred["mesh"]["lower"][1] == pytest.approx(-1 / 32)
    assert centred["mesh"]["upper"][1] == pytest.approx(1.5 + 1 / 32)
    fitted = fluid_case.normalise_spec(fluid_poiseuille.case_spec(study, "body_fitted_r1"))
    assert fitted["mesh"]["cells"] == [2, 16, 1] and fitted["bodies"] == []


def test_slabs_that_are_not_whole_cells_are_an_error_naming_the_key(study):
    study["sweep"]["cells_across_gap"] = [8, 10, 16]
    with pytest.raises(fluid_case.CaseSpecError, match="key 'geometry.slab_thickness'"):
        fluid_poiseuille.case_spec(study, "immersed_r1")


def test_effective_gap_is_the_distance_between_the_roots():
    y = np.linspace(0.3, 1.2, 9)
    assert fluid_poiseuille.effective_gap(y, 3.0 * (y - 0.2) * (1.3 - y)) == pytest.approx(1.1, rel=1e-12)


def run_snakemake(workflow_copy, overrides, build_dir):
    path = workflow_copy / "overrides.yaml"
    path.write_text(yaml.safe_dump(overrides))
    completed = subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "2", "--configfile", str(path)],
        cwd=workflow_copy, capture_output=True, text=True, timeout=600,
        env=dict(os.environ, FSCI_BUILD_DIR=str(build_dir)),
    )
    assert completed.returncode == 0, completed.stderr[-4000:]


def test_smoke_sweep_reports_orders_and_survives_a_failing_case(workflow_copy, study, build_dir):
    library = build_dir / "openfoam" / "lib" / "libfictitiousDomain.so"
    assert library.is_file(), f"{library} does not exist: run 'make build' first"
    for path in (workflow_copy / "config" / "studies").glob("*.yaml"):
        path.unlink()
    study["sweep"]["cells_across_gap"] = [4, 8, 16]
    # The accepted finest errors of 16 cells across: 2/16 + 1/256 and 1/256.
    study["references"]["max_relative_error"] = {"immersed": 0.13, "immersed_centred": 1e-5,
                                                 "body_fitted": 0.004}
    (workflow_copy / "config" / "studies" / "smoke.yaml").write_text(yaml.safe_dump(study))
    run_snakemake(workflow_copy, {"studies": ["smoke"]}, build_dir)

    results = workflow_copy / "results" / "smoke"
    summary = json.loads((results / "metrics.json").read_text())
    assert summary["stable"] is True and summary["cases"] == 9
    immersed, fitted = summary["methods"]["immersed"], summary["methods"]["body_fitted"]
    for key in ("profile_error", "flow_rate_error"):
        assert abs(immersed[key]["observed_order"] - 1.0) < ORDER_TOLERANCE, immersed[key]
        assert abs(fitted[key]["observed_order"] - 2.0) < ORDER_TOLERANCE, fitted[key]
    assert summary["verdict"]["passed"] is True
    for index, cells in enumerate([4, 8, 16]):
        case = json.loads((results / f"immersed_r{index}" / "metrics.json").read_text())
        assert case["stable"] and case["steps"] == 200
        # The fluid sees the walls at the centres of the outermost covered cells.
        assert case["wall_offset_cells"] == pytest.approx(0.5, abs=1e-4)
        assert case["effective_gap"] == pytest.approx(1 + 1 / cells, rel=1e-6)
        # So the profile is off by the constant G/(2 nu) (h H / 2 + h^2 / 4): relative to the
        # centreline velocity 2 h/H + (h/H)^2, to the remaining transient (measured 6e-6).
        assert case["profile_error"] == pytest.approx(2 / cells + 1 / cells**2, abs=1e-4)
        # The body-fitted profile error is (h / H)^2 of the centreline velocity.
        fitted_case = json.loads((results / f"body_fitted_r{index}" / "metrics.json").read_text())
        assert fitted_case["profile_error"] == pytest.approx(1 / cells**2, abs=1e-4)
        # Surfaces through cell centres: the true walls, the profile exact to the transient.
        centred = json.loads((results / f"immersed_centred_r{index}" / "metrics.json").read_text())
        assert centred["profile_error"] < 1e-5 and abs(centred["wall_offset_cells"]) < 1e-4
        vtk = json.loads((results / f"immersed_r{index}" / "vtk.json").read_text())
        assert any(name.endswith(".vtu") for name in vtk["files"])
        for log in (f"cases/immersed_r{index}.log", f"vtk/body_fitted_r{index}.log"):
            assert (results / "logs" / log).stat().st_size > 0
    report = (results / "report.html").read_text()
    assert "Verdict: PASSED" in report and "data:image/png;base64" in report
    assert (results / "summary.csv").read_text().count("\n") == 10

    # Without the library the immersed cases fail; the body-fitted ones and the report do not.
    (workflow_copy / "config" / "studies" / "smoke.yaml").unlink()
    study["sweep"]["methods"] = ["immersed", "body_fitted"]
    (workflow_copy / "config" / "studies" / "broken.yaml").write_text(yaml.safe_dump(study))
    run_snakemake(workflow_copy, {"studies": ["broken"],
                                  "tools": {"openfoam_user_lib_dir": str(workflow_copy / "nowhere")}},
                  build_dir)
    results = workflow_copy / "results" / "broken"
    for index in range(3):
        case = json.loads((results / f"immersed_r{index}" / "metrics.json").read_text())
        assert case["stable"] is False
        assert case["reason"].startswith(f"library not found: {workflow_copy / 'nowhere'}")
        assert json.loads((results / f"body_fitted_r{index}" / "metrics.json").read_text())["stable"]
    summary = json.loads((results / "metrics.json").read_text())
    assert summary["stable"] is False and summary["stable_cases"] == 3
    assert summary["verdict"]["passed"] is False
    assert summary["methods"]["body_fitted"]["passed"] is True
    assert "3 of 6 cases are unstable or failed" in (results / "report.html").read_text()
