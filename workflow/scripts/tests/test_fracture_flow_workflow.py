"""fracture_flow end to end on a smoke variant of the shipped study in a workflow copy: the
wall meshes, the OpenFOAM cases (with the project's library, $FSCI_BUILD_DIR/openfoam/lib; a
missing library fails the test) and the report. Smooth walls 1 mm apart at 24, 48, 96 cells
across the box: the flow rate is that of a gap about one cell wider (measured offsets 0.961,
0.979, 0.989 cells: the shortfall halves with h), so the error against the cubic law is first
order (measured 1.04); one rough
case: stable, within the study's factor of the hydraulic cubic law, with its channeling map."""

import json
import os
import subprocess
import sys

import pytest
import yaml




def test_smoke_fracture_flow_through_snakemake(workflow_copy, build_dir, load_shipped_study):
    library = build_dir / "openfoam" / "lib" / "libfictitiousDomain.so"
    assert library.is_file(), f"{library} does not exist: run 'make build' first"
    study = load_shipped_study("fracture_flow")
    for path in (workflow_copy / "config" / "studies").glob("*.yaml"):
        path.unlink()
    study["sweep"]["smooth"].update({"apertures": [1.0e-3], "cells_across": [24, 48, 96]})
    study["sweep"]["rough"].update({"mean_apertures": [1.2e-3], "cells_across": 24, "cells_along": 32,
                                    "profile_points": 32})
    study["references"]["max_relative_error"] = 0.12  # 3 h / w at 96 cells: 0.094
    (workflow_copy / "config" / "studies" / "smoke.yaml").write_text(yaml.safe_dump(study))
    (workflow_copy / "overrides.yaml").write_text(yaml.safe_dump({"studies": ["smoke"]}))
    completed = subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "2", "--configfile", "overrides.yaml"],
        cwd=workflow_copy, capture_output=True, text=True, timeout=600,
        env=dict(os.environ, FSCI_BUILD_DIR=str(build_dir)),
    )
    assert completed.returncode == 0, completed.stderr[-4000:]

    results = workflow_copy / "results" / "smoke"
    summary = json.loads((results / "metrics.json").read_text())
    assert summary["stable"] is True and summary["cases"] == 4
    smooth = summary["smooth"][0]
    assert smooth["observed_order"] == pytest.approx(1.0, abs=0.1)
    shortfalls = []
    for index in range(3):
        case = json.loads((results / f"smooth_a0_r{index}" / "metrics.json").read_text())
        assert case["stable"] and case["inlet_outlet_flux_mismatch"] < 1e-10
        shortfalls.append(1.0 - case["aperture_offset_cells"])
    # The offset approaches one cell, itself at first order.
    assert 0 < shortfalls[0] < 0.05
    for coarse, fine in zip(shortfalls, shortfalls[1:]):
        assert 1.7 < coarse / fine < 2.3, shortfalls
    rough = json.loads((results / "rough_a0" / "metrics.json").read_text())
    assert rough["stable"], rough["reason"]
    assert 1 / 1.5 < rough["flow_rate_over_hydraulic_cubic_law"] < 1.5
    assert rough["flow_rate_over_mean_cubic_law"] < rough["flow_rate_over_hydraulic_cubic_law"]
    assert (workflow_copy / rough["channeling_map"]).is_file()
    assert (results / "walls" / "rough_a0.msh").stat().st_size > 0
    report = (results / "report.html").read_text()
    assert "Verdict: PASSED" in report and "Channeling maps" in report
    assert (results / "logs" / "report.log").exists()


def test_walls_that_touch_stop_the_workflow_naming_the_study_file(workflow_copy, build_dir, load_shipped_study):
    study = load_shipped_study("fracture_flow")
    for path in (workflow_copy / "config" / "studies").glob("*.yaml"):
        path.unlink()
    study["sweep"]["rough"]["mean_apertures"] = [0.2e-3]  # twice the walls' RMS roughness
    (workflow_copy / "config" / "studies" / "closed.yaml").write_text(yaml.safe_dump(study))
    (workflow_copy / "overrides.yaml").write_text(yaml.safe_dump({"studies": ["closed"]}))
    completed = subprocess.run(
        [sys.executable, "-m", "snakemake", "-n", "--cores", "1", "--configfile", "overrides.yaml"],
        cwd=workflow_copy, capture_output=True, text=True, timeout=300,
        env=dict(os.environ, FSCI_BUILD_DIR=str(build_dir)),
    )
    assert completed.returncode != 0
    output = completed.stdout + completed.stderr
    assert "config/studies/closed.yaml: mean aperture 0.0002: the walls touch" in output, output[-2000:]
