#!/usr/bin/env python3
"""Runs fsci-transfer on the io/ fixture meshes and checks metrics.json.

usage: check_fsci_transfer.py FSCI_TRANSFER IO_TEST_DATA_DIR

Every check states its tolerance; the script exits 1 listing the failures.
The fixtures: gmsh/box_mixed ([0,1]^2 x [0,0.5], hexahedra and prisms) holds
gmsh/box_tet and openfoam/box3d_* ([0,1] x [0,0.5] x [0,0.25]);
openfoam/channel2d_* ([0,2] x [0,1]) holds gmsh/square_tri ([0,1]^2) and
gmsh/square_quad ([0,2] x [0,1], the same rectangle).
"""

import json
import os
import subprocess
import sys
import tempfile

CONTRACT_KEYS = [
    "direction", "dim", "field", "threads", "repeat", "source", "target",
    "candidates", "pairs", "nnz", "assembly_seconds", "broad_phase_seconds",
    "apply_seconds", "l2_error", "l2_norm_exact", "relative_l2_error",
    "round_trip_l2_error", "conservation_defect", "partition_of_unity_defect",
    "overlap_measure", "uncovered_source_measure", "uncovered_target_dofs",
    "warnings",
]
SIDE_KEYS = ["path", "cells", "dofs", "h"]

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def run(tool, arguments):
    return subprocess.run([tool] + arguments, capture_output=True, text=True,
                          timeout=300)


def metrics_of(tool, scratch, name, arguments):
    """Runs the tool with --output and returns the parsed metrics."""
    output = os.path.join(scratch, name + ".json")
    result = run(tool, arguments + ["--output", output])
    if result.returncode != 0:
        failures.append(f"{name}: exit code {result.returncode}, stderr: "
                        f"{result.stderr.strip()}")
        return None
    with open(output) as file:
        metrics = json.load(file)
    check(list(metrics.keys()) == CONTRACT_KEYS,
          f"{name}: keys {list(metrics.keys())} differ from the contract")
    for side in ("source", "target"):
        check(list(metrics[side].keys()) == SIDE_KEYS,
              f"{name}: {side} keys {list(metrics[side].keys())}")
    return metrics


def expect_below(name, metrics, key, bound):
    value = metrics[key]
    check(value is not None and abs(value) < bound,
          f"{name}: {key} = {value}, expected below {bound}")


def expect_near(name, metrics, key, expected, tolerance):
    value = metrics[key]
    check(value is not None and abs(value - expected) <= tolerance,
          f"{name}: {key} = {value}, expected {expected} +- {tolerance}")


def expect_equal(name, value, expected, what):
    check(value == expected, f"{name}: {what} = {value!r}, expected {expected!r}")


def main():
    tool, data = sys.argv[1], sys.argv[2]
    gmsh = lambda stem: os.path.join(data, "gmsh", stem)
    foam = lambda case: os.path.join(data, "openfoam", case)

    with tempfile.TemporaryDirectory() as scratch:
        # Linear field, P1/Q1 -> P1, target inside the source: reproduced.
        name = "linear nodal_to_nodal 3D"
        m = metrics_of(tool, scratch, name, [
            "--source", gmsh("box_mixed_v41.msh"),
            "--target", gmsh("box_tet_v41_binary.msh"),
            "--direction", "nodal_to_nodal", "--field", "linear",
            "--threads", "2", "--repeat", "3"])
        if m:
            expect_below(name, m, "l2_error", 1e-12)
            expect_below(name, m, "relative_l2_error", 1e-12)
            expect_near(name, m, "overlap_measure", 0.125, 1e-12)
            expect_near(name, m, "uncovered_source_measure", 0.375, 1e-12)
            expect_equal(name, m["uncovered_target_dofs"], 0, "uncovered dofs")
            expect_below(name, m, "conservation_defect", 1e-12)
            expect_equal(name, m["dim"], 3, "dim")
            expect_equal(name, m["threads"], 2, "threads")
            expect_equal(name, m["repeat"], 3, "repeat")
            expect_equal(name, m["source"]["cells"], 24, "source cells")
            expect_equal(name, m["source"]["dofs"], 45, "source dofs")
            expect_equal(name, m["target"]["cells"], 109, "target cells")
            # h = (measure / cells)^(1/dim).
            expect_near(name, m["source"], "h", (0.5 / 24) ** (1 / 3), 1e-12)
            expect_near(name, m["target"], "h", (0.125 / 109) ** (1 / 3), 1e-12)
            check(m["nnz"] > 0 and m["pairs"] > 0
                  and m["candidates"] >= m["pairs"],
                  f"{name}: candidates {m['candidates']}, pairs {m['pairs']}, "
                  f"nnz {m['nnz']}")
            # The reverse operator covers a few source nodes but no whole
            # source cell: the round-trip error is undefined, said so.
            expect_equal(name, m["round_trip_l2_error"], None, "round trip")
            check(any("round_trip_l2_error is undefined" in warning
                      for warning in m["warnings"]),
                  f"{name}: no warning about the round trip: {m['warnings']}")
            check(m["assembly_seconds"] > 0 and m["apply_seconds"] > 0,
                  f"{name}: timings {m['assembly_seconds']} "
                  f"{m['apply_seconds']}")

        # Constant field onto an OpenFOAM mesh (gzipped binary) inside the
        # source: partition of unity and conservation to round-off.
        name = "constant nodal_to_cellwise 3D OpenFOAM target"
        m = metrics_of(tool, scratch, name, [
            "--source", gmsh("box_mixed_v22.msh"),
            "--target", foam("box3d_binary_gz"),
            "--direction", "nodal_to_cellwise", "--field", "constant"])
        if m:
            expect_below(name, m, "partition_of_unity_defect", 1e-12)
            expect_below(name, m, "conservation_defect", 1e-12)
            expect_below(name, m, "l2_error", 1e-12)
            expect_near(name, m, "l2_norm_exact", 0.125 ** 0.5, 1e-12)
            expect_near(name, m, "overlap_measure", 0.125, 1e-12)
            expect_equal(name, m["target"]["cells"], 16, "target cells")
            expect_equal(name, m["target"]["dofs"], 16, "target dofs")

        # Linear field from OpenFOAM cells onto P1 nodes: the error is that of
        # the P0 source (cell width 0.17-0.33), bounded but not small.
        name = "linear cellwise_to_nodal 3D OpenFOAM source"
        m = metrics_of(tool, scratch, name, [
            "--source", foam("box3d_ascii"),
            "--target", gmsh("box_tet_v41.msh"),
            "--direction", "cellwise_to_nodal", "--field", "linear"])
        if m:
            check(0.01 < m["relative_l2_error"] < 0.3,
                  f"{name}: relative_l2_error {m['relative_l2_error']} "
                  "outside (0.01, 0.3)")
            expect_below(name, m, "partition_of_unity_defect", 1e-12)
            expect_below(name, m, "conservation_defect", 1e-12)
            expect_equal(name, m["uncovered_target_dofs"], 0, "uncovered dofs")

        # 2D: polygons of a one-cell-thick OpenFOAM mesh onto quadrilaterals
        # of the same rectangle; the constant field is reproduced.
        name = "constant cellwise_to_nodal 2D"
        m = metrics_of(tool, scratch, name, [
            "--source", foam("channel2d_binary"),
            "--target", gmsh("square_quad_v41_binary.msh"),
            "--direction", "cellwise_to_nodal", "--field", "constant"])
        if m:
            expect_equal(name, m["dim"], 2, "dim")
            expect_below(name, m, "l2_error", 1e-12)
            expect_below(name, m, "round_trip_l2_error", 1e-12)
            expect_below(name, m, "partition_of_unity_defect", 1e-12)
            expect_near(name, m, "overlap_measure", 2.0, 1e-12)
            expect_near(name, m["source"], "h", (2.0 / 12) ** 0.5, 1e-12)

        # 2D smooth field onto a larger OpenFOAM mesh: a partial cover.
        name = "smooth nodal_to_cellwise 2D partial cover"
        fields = os.path.join(scratch, "fields.h5")
        m = metrics_of(tool, scratch, name, [
            "--source", gmsh("square_tri_v41.msh"),
            "--target", foam("channel2d_ascii_gz"),
            "--direction", "nodal_to_cellwise", "--field", "smooth",
            "--fields", fields])
        if m:
            expect_near(name, m, "overlap_measure", 1.0, 1e-12)
            expect_near(name, m, "uncovered_source_measure", 0.0, 1e-12)
            # The cells right of x = 1: grading 2 over 4 columns puts the
            # last column (3 cells) at x > 1.32.
            expect_equal(name, m["uncovered_target_dofs"], 3, "uncovered dofs")
            expect_below(name, m, "partition_of_unity_defect", 1e-12)
            expect_below(name, m, "conservation_defect", 1e-12)
            check(m["l2_norm_exact"] > 0 and m["l2_error"] > 0,
                  f"{name}: norms {m['l2_norm_exact']} {m['l2_error']}")
            check(os.path.getsize(fields) > 0, f"{name}: {fields} is empty")
            with open(fields, "rb") as file:
                check(file.read(8) == b"\x89HDF\r\n\x1a\n",
                      f"{name}: {fields} is not an HDF5 file")
            with open(os.path.join(scratch, "fields.xdmf")) as file:
                xdmf = file.read()
            for item in ("fields.h5:/source/points", "fields.h5:/source/cells",
                         "fields.h5:/source/smooth", "fields.h5:/target/points",
                         "fields.h5:/target/cells", "fields.h5:/target/smooth"):
                check(item in xdmf, f"{name}: the XDMF file lacks {item}")

        # Metrics on standard output without --output.
        result = run(tool, ["--source", gmsh("square_quad_v41.msh"),
                            "--target", gmsh("square_tri_v22.msh"),
                            "--direction", "nodal_to_nodal",
                            "--field=linear"])
        check(result.returncode == 0, f"stdout run: {result.stderr}")
        if result.returncode == 0:
            m = json.loads(result.stdout)
            expect_below("stdout run", m, "l2_error", 1e-12)
            expect_equal("stdout run", m["field"], "linear", "field")

        # Bad input: exit code 2 and a message naming the option or file.
        good = ["--source", gmsh("box_tet_v41.msh"),
                "--target", foam("box3d_ascii"),
                "--direction", "nodal_to_cellwise", "--field", "smooth"]
        truncated = os.path.join(scratch, "truncated.msh")
        with open(gmsh("box_tet_v41.msh")) as file:
            text = file.read()
        with open(truncated, "w") as file:
            file.write(text[: len(text) // 2])
        bad_cases = [
            (good[2:], "--source"),
            (good + ["--colour", "red"], "--colour"),
            (good + ["--threads", "0"], "--threads"),
            (good + ["--repeat", "many"], "--repeat"),
            (good + ["--field", "smooth"], "--field"),
            (good[:5] + ["sideways"] + good[6:], "sideways"),
            (good[:9] + ["quadratic"], "quadratic"),
            (good + ["stray"], "stray"),
            (good + ["--output"], "--output"),
            (["--source", gmsh("missing.msh")] + good[2:], "missing.msh"),
            (["--source", truncated] + good[2:], "truncated.msh"),
            (["--source", foam("box3d_ascii")] + good[2:], "OpenFOAM"),
            (["--source", gmsh("square_tri_v41.msh")] + good[2:], "2D"),
            (["--source", gmsh("square_tri_order2_v41.msh")] + good[2:],
             "second order"),
            (good[:2] + ["--target", foam("thick2d")] + good[4:],
             "not one cell thick"),
            (good + ["--output", "/nonexistent_directory/metrics.json"],
             "/nonexistent_directory/metrics.json"),
            (good + ["--fields", "/nonexistent_directory/fields.h5"],
             "/nonexistent_directory/fields.h5"),
        ]
        for arguments, fragment in bad_cases:
            result = run(tool, arguments)
            label = " ".join(os.path.basename(a) for a in arguments)
            check(result.returncode == 2,
                  f"bad input [{label}]: exit code {result.returncode}, "
                  f"expected 2 (stderr: {result.stderr.strip()})")
            check(fragment in result.stderr,
                  f"bad input [{label}]: stderr {result.stderr.strip()!r} "
                  f"lacks {fragment!r}")

        result = run(tool, ["--help"])
        check(result.returncode == 0 and "--direction" in result.stdout,
              "--help: exit code or text")

    for failure in failures:
        print("FAILED:", failure)
    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
