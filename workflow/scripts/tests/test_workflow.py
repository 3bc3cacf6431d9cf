"""The whole DAG on a small 2D study with a tool that does not exist: every
mesh is made, every case records its failure, and the report is still
written and shows them (a failed case never stops the sweep)."""

import json
import subprocess
import sys

import yaml


def test_sweep_with_a_missing_tool_still_reports(workflow_copy, study):
    for path in (workflow_copy / "config" / "studies").glob("*.yaml"):
        path.unlink()
    study["sweep"]["dims"] = [2]
    study["sweep"]["directions"] = ["nodal_to_cellwise", "nodal_to_nodal"]
    study["sweep"]["resolutions"] = study["sweep"]["resolutions"][:4]
    (workflow_copy / "config" / "studies" / "small.yaml").write_text(yaml.safe_dump(study))
    overrides = workflow_copy / "overrides.yaml"
    overrides.write_text(yaml.safe_dump({"studies": ["small"], "tools": {"fsci_transfer": "no/such/fsci-transfer"}}))
    completed = subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "2", "--configfile", str(overrides)],
        cwd=workflow_copy, capture_output=True, text=True, timeout=300,
    )
    assert completed.returncode == 0, completed.stderr[-3000:]

    results = workflow_copy / "results" / "small"
    for resolution in range(4):
        assert (results / "meshes" / f"solid_d2_r{resolution}.msh").stat().st_size > 0
        assert (results / "meshes" / f"second_solid_d2_r{resolution}.msh").stat().st_size > 0
        assert (results / "meshes" / f"fluid_d2_r{resolution}" / "constant" / "polyMesh" / "owner").exists()
        assert (results / "logs" / "meshes" / f"fluid_d2_r{resolution}.log").exists()
    cases = sorted(path.parent.name for path in results.glob("d*/metrics.json"))
    assert len(cases) == 8
    for case in cases:
        metrics = json.loads((results / case / "metrics.json").read_text())
        assert metrics["stable"] is False
        assert metrics["reason"].startswith("tool not found: no/such/fsci-transfer")
        assert "--threads" in metrics["command"]
        assert metrics["command"][metrics["command"].index("--threads") + 1] == "2"
    summary = json.loads((results / "metrics.json").read_text())
    assert summary["cases"] == 8 and summary["stable_cases"] == 0
    assert all(entry["observed_order"] is None for entry in summary["series"])
    assert "8 of 8 cases are unstable or failed" in (results / "report.html").read_text()
    assert (results / "logs" / "report.log").exists()
