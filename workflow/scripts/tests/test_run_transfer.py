"""Wrapping of the tool's output into a case's metrics.json, and the verdict:
a failing, missing or hanging tool gives stable: false with the reason and
never an exception; NaN errors and a conservation defect are unstable."""

import json
import os
import shutil
import stat
from pathlib import Path

import pytest

import studies
from fluid_mesh import box_placeholders, prepare_case, run_blockmesh
from run_transfer import build_command, run_case, stability_verdict, wrap_metrics
from solid_mesh import generate_solid_mesh

PARAMETERS = {
    "case": "d2_r1_nodal_to_cellwise", "dim": 2, "resolution": 1, "direction": "nodal_to_cellwise",
    "field": "smooth", "repeat": 2, "solid_mesh_size": 0.05, "fluid_cell_size": 0.05,
    "second_solid_mesh_size": 0.0385,
}


def tool_output(**overrides):
    """A complete tool JSON object as the contract of fsci-transfer defines it."""
    output = {
        "direction": "nodal_to_cellwise", "dim": 2, "field": "smooth", "threads": 2, "repeat": 2,
        "source": {"path": "s.msh", "cells": 246, "dofs": 144, "h": 0.05},
        "target": {"path": "fluid", "cells": 400, "dofs": 400, "h": 0.0707},
        "candidates": 2100, "pairs": 900, "nnz": 2400, "assembly_seconds": 1.5e-3,
        "broad_phase_seconds": 2e-4, "apply_seconds": 3e-6, "l2_error": 1.2e-2,
        "l2_norm_exact": 0.5, "relative_l2_error": 2.4e-2, "round_trip_l2_error": 2.0e-2,
        "conservation_defect": 3e-16, "partition_of_unity_defect": 1e-15, "overlap_measure": 0.25,
        "uncovered_source_measure": 0.0, "uncovered_target_dofs": 0, "warnings": [],
    }
    output.update(overrides)
    return output


def test_sound_output_is_stable():
    stable, reason = stability_verdict(tool_output(), 1e-10)
    assert stable is True
    assert reason == "all errors finite, conservation within tolerance"


@pytest.mark.parametrize("key, value, reason", [
    ("l2_error", float("nan"), "l2_error is nan"),
    ("relative_l2_error", float("inf"), "relative_l2_error is inf"),
    ("round_trip_l2_error", float("nan"), "round_trip_l2_error is nan"),
    ("conservation_defect", 2.5e-9, "conservation_defect 2.500e-09 exceeds 1.0e-10"),
    ("round_trip_l2_error", None, "round_trip_l2_error is null (NaN or undefined in the tool)"),
    ("partition_of_unity_defect", "small", "partition_of_unity_defect is not a number: 'small'"),
])
def test_bad_numbers_are_unstable_with_the_reason(key, value, reason):
    assert stability_verdict(tool_output(**{key: value}), 1e-10) == (False, reason)


def test_missing_key_is_unstable():
    output = tool_output()
    del output["conservation_defect"]
    assert stability_verdict(output, 1e-10) == (False, "tool output has no 'conservation_defect'")


def test_wrapped_metrics_keep_tool_keys_and_add_the_case():
    command = ["fsci-transfer", "--source", "s.msh"]
    metrics = wrap_metrics(tool_output(l2_error=float("nan")), None, "transfer_convergence",
                           PARAMETERS, 0.25, command, 1e-10)
    assert metrics["stable"] is False and metrics["reason"] == "l2_error is nan"
    assert metrics["l2_error"] is None  # strict JSON: NaN becomes null, the reason keeps it
    assert metrics["nnz"] == 2400 and metrics["source"]["h"] == 0.05
    assert metrics["case"] == PARAMETERS["case"] and metrics["parameters"] == PARAMETERS
    assert metrics["wall_seconds"] == 0.25 and metrics["command"] == command
    json.dumps(metrics, allow_nan=False)


def test_failure_overrides_everything():
    metrics = wrap_metrics(None, "exit code 2: bad mesh", "s", PARAMETERS, 0.1, ["x"], 1e-10)
    assert (metrics["stable"], metrics["reason"]) == (False, "exit code 2: bad mesh")
    assert "l2_error" not in metrics


def test_command_passes_threads_and_fields():
    command = build_command("tool", "a.msh", "fluid", "nodal_to_nodal", "linear", 3, 4, "m.json", "f.h5")
    assert command == ["tool", "--source", "a.msh", "--target", "fluid", "--direction", "nodal_to_nodal",
                       "--field", "linear", "--threads", "3", "--repeat", "4", "--output", "m.json",
                       "--fields", "f.h5"]


def executable(path, text):
    path.write_text(text)
    path.chmod(path.stat().st_mode | stat.S_IXUSR)
    return str(path)


def run(tmp_path, tool, timeout=30.0):
    with open(tmp_path / "case.log", "w") as log:
        return run_case(tool, "s.msh", "fluid", PARAMETERS, "transfer_convergence", tmp_path / "case",
                        threads=2, timeout=timeout, max_conservation_defect=1e-10, log=log)


def test_missing_tool_is_a_failed_case(tmp_path):
    metrics = run(tmp_path, str(tmp_path / "no-such-tool"))
    assert metrics["stable"] is False
    assert metrics["reason"].startswith(f"tool not found: {tmp_path / 'no-such-tool'}")
    assert metrics["fields"] == {"h5": None, "xdmf": None}


def test_tool_exiting_2_is_a_failed_case_with_the_stderr_tail(tmp_path):
    # A program that rejects its input the way fsci-transfer does: message on stderr, exit code 2.
    tool = executable(tmp_path / "rejecting-tool", "#!/bin/sh\n"
                      "echo 'reading mesh' >&2\n"
                      "echo 's.msh: cell 17 is inverted (volume -1.0e-3)' >&2\nexit 2\n")
    metrics = run(tmp_path, tool)
    assert metrics["stable"] is False
    assert metrics["reason"] == "exit code 2: reading mesh\ns.msh: cell 17 is inverted (volume -1.0e-3)"
    assert metrics["wall_seconds"] > 0
    log = (tmp_path / "case.log").read_text()
    assert "--threads 2" in log and "exit code 2" in log


def test_long_stderr_is_cut_to_its_tail(tmp_path):
    tool = executable(tmp_path / "chatty-tool", "#!/bin/sh\n"
                      "i=0; while [ $i -lt 500 ]; do echo \"line $i\" >&2; i=$((i+1)); done; exit 1\n")
    reason = run(tmp_path, tool)["reason"]
    assert reason.startswith("exit code 1: ...") and reason.endswith("line 499")
    assert len(reason) < 1600


def test_hanging_tool_is_stopped(tmp_path):
    tool = executable(tmp_path / "hanging-tool", "#!/bin/sh\nexec sleep 30\n")
    metrics = run(tmp_path, tool, timeout=0.5)
    assert metrics["stable"] is False and metrics["reason"].startswith("timed out after 0.5 s")


def test_exit_0_without_output_is_a_failed_case(tmp_path):
    tool = executable(tmp_path / "silent-tool", "#!/bin/sh\nexit 0\n")
    metrics = run(tmp_path, tool)
    assert metrics["stable"] is False and "no " in metrics["reason"] and "tool_metrics.json" in metrics["reason"]


# The C++ tool: $FSCI_TRANSFER, else where `make` builds it ($FSCI_BUILD_DIR, default build/).
# The test below runs only once it exists.
REAL_TOOL = Path(os.environ.get("FSCI_TRANSFER") or Path(
    os.environ.get("FSCI_BUILD_DIR") or Path(__file__).parents[3] / "build") / "transfer_lib/cli/fsci-transfer")


@pytest.mark.skipif(not REAL_TOOL.exists(), reason=f"{REAL_TOOL} is not built")
@pytest.mark.skipif(shutil.which("/usr/bin/blockMesh") is None, reason="Debian's openfoam is not installed")
def test_real_tool_on_the_coarsest_2d_meshes(tmp_path, repository, shipped_study):
    geometry = shipped_study["geometry"]
    resolution = shipped_study["sweep"]["resolutions"][0]
    solid = geometry["solid"]
    solid_path = tmp_path / "solid.msh"
    generate_solid_mesh(solid_path, 2, solid["center"], solid["edge_length"], solid["rotation_degrees"],
                        solid["rotation_axis"], resolution["solid_mesh_size"])
    box = geometry["fluid_box"]
    fluid = prepare_case(repository / "openfoam_cases/cases/box", tmp_path / "fluid",
                         box_placeholders(2, box["lower"], box["upper"], box["thickness_2d"],
                                          resolution["fluid_cell_size"]))
    with open(tmp_path / "blockMesh.log", "w") as log:
        run_blockmesh(fluid, "/usr/bin/blockMesh", "/usr/share/openfoam", log)

    parameters = studies.case_parameters(shipped_study, studies.parse_case_id("d2_r0_nodal_to_cellwise"))
    with open(tmp_path / "case.log", "w") as log:
        metrics = run_case(str(REAL_TOOL), str(solid_path), str(fluid), parameters, "transfer_convergence",
                           tmp_path / "case", threads=2, timeout=120, max_conservation_defect=1e-10, log=log)
    assert metrics["stable"] is True, metrics["reason"]
    assert metrics["dim"] == 2 and metrics["threads"] == 2
    assert metrics["target"]["cells"] == 100  # 10 x 10 fluid cells of size 0.1
    # The solid square covers a quarter of the unit box, exactly.
    assert metrics["overlap_measure"] == pytest.approx(solid["edge_length"] ** 2, rel=1e-12)
    assert metrics["conservation_defect"] < 1e-12
    assert metrics["partition_of_unity_defect"] < 1e-12
    # P0 on cells of 0.1 for a field of wavelength 1: a few per cent (measured 0.061).
    assert 0.01 < metrics["l2_error"] < 0.1
    assert metrics["fields"]["h5"] and metrics["fields"]["xdmf"]
    json.dumps(metrics, allow_nan=False)
