"""A tiny manufactured_elasticity study through the whole pipeline with the real
fsci-solid on 2 MPI ranks, in a workflow copy: .prm generation, the runs, the
per-case and study metrics.json and the report, with the observed orders."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

# The C++ tool: $FSCI_SOLID, else where `make` builds it ($FSCI_BUILD_DIR, default build/).
REAL_TOOL = Path(os.environ.get("FSCI_SOLID") or Path(
    os.environ.get("FSCI_BUILD_DIR") or Path(__file__).parents[3] / "build") / "solid_dealii/fsci-solid")


@pytest.mark.skipif(not REAL_TOOL.exists(), reason=f"{REAL_TOOL} is not built")
def test_small_manufactured_study_runs_end_to_end(workflow_copy):
    studies_dir = workflow_copy / "config" / "studies"
    study = yaml.safe_load((studies_dir / "manufactured_elasticity.yaml").read_text())
    for path in studies_dir.glob("*.yaml"):
        path.unlink()
    study["sweep"].update(dims=[2], degrees=[1], refinements_2d=[2, 3, 4])
    (studies_dir / "small_mms.yaml").write_text(yaml.safe_dump(study))
    overrides = workflow_copy / "overrides.yaml"
    overrides.write_text(yaml.safe_dump({
        "studies": ["small_mms"], "tools": {"fsci_solid": str(REAL_TOOL.resolve())},
        "ranks": {"fluid": 1, "solid": 2}}))
    completed = subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "2", "--configfile", str(overrides)],
        cwd=workflow_copy, capture_output=True, text=True, timeout=300)
    assert completed.returncode == 0, completed.stderr[-3000:]

    results = workflow_copy / "results" / "small_mms"
    for refinements in (2, 3, 4):
        case = results / f"d2_q1_r{refinements}"
        metrics = json.loads((case / "metrics.json").read_text())
        assert metrics["stable"] is True, metrics["reason"]
        assert metrics["command"][0] == "mpirun" and metrics["ranks"] == 2
        assert metrics["wall_seconds"] > 0
        assert "set Global refinements = %d" % refinements in (case / "case.prm").read_text()
        assert (case / "solid_summary.json").exists()
        assert (results / "logs" / "cases" / f"d2_q1_r{refinements}.log").exists()
    summary = json.loads((results / "metrics.json").read_text())
    assert summary["passed"] is True, summary["reason"]
    orders = {entry["error"]: entry["observed_order"] for entry in summary["orders"]}
    # Q1: L2 order 2, H1-seminorm order 1 (study tolerance 0.15).
    assert orders["displacement_L2_error"] == pytest.approx(2.0, abs=0.15)
    assert orders["displacement_H1_seminorm_error"] == pytest.approx(1.0, abs=0.15)
    assert "passed" in (results / "report.html").read_text()
