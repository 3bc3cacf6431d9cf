"""A run restarted from a written time continues as if it had not stopped:
fictitiousDomainSource writes its multiplier lambda as the field
<name>:multiplier and reads it back at the start time (READ_IF_PRESENT), and
the moving body's pose is the motion integrated from 0 to the start time.

The case: the moving_body box with the square of side 0.21 oscillating with
u = cos(2 pi t) e_x (OpenFOAM's sine, as in test_prescribed_motion.py), run
by fictitiousDomainFoam, 50 steps of dt = 0.01 at once (0 -> 0.5), and as
0 -> 0.25, then a restart (startFrom latestTime) 0.25 -> 0.5. Fields are
written with 17 digits, so the restart reads exactly what it wrote.

Asserted: force.csv has one row per completed step, the last step's
included and none twice (the run to 0.25 ends with the row of 0.25, the
restart's starts with 0.26); U at 0.5 and the force history after 0.25 agree
to 1e-10 of their largest values (the linear solvers' tolerance; measured in the message). A
restart without the multiplier file (the control) differs by far more than
that (> 1e-4), which shows the multiplier is what carries the state.
"""

import csv
import shutil
from pathlib import Path

import numpy as np
from openfoam_testing import (  # noqa: F401 (fixture)
    openfoam_environment,
    read_internal_vector_field,
    run_logged,
    write_rectangles,
)

CASE_TEMPLATE = Path(__file__).resolve().parent / "moving_body"
BLOCK_MESH = "/usr/bin/blockMesh"
AGREEMENT = 1e-10
TIME_STEP = 0.01  # the moving_body template's deltaT
MOTION = """
        rotationCentre  (0.5 0.5 0);
        velocity
        {
            type        sine;
            frequency   1;
            amplitude   1;
            scale       (1 0 0);
            level       (0 0 0);
            t0          -0.25;
        }"""



def prepare(case_directory, environment):
    shutil.copytree(CASE_TEMPLATE, case_directory)
    fv_options = case_directory / "system" / "fvOptions"
    fv_options.write_text(fv_options.read_text().replace("        MOTION", MOTION))
    control = case_directory / "system" / "controlDict"
    control.write_text(
        control.read_text()
        .replace("application     pimpleFoam;", "application     fictitiousDomainFoam;")
        .replace("writeInterval   10;", "writeInterval   25;")
    )
    write_rectangles(case_directory / "constant" / "body.msh", [(0.395, 0.395, 0.21, 0.21)], 0.05)
    status, log = run_logged([BLOCK_MESH], case_directory, environment)
    assert status == 0, f"blockMesh failed:\n{log[-3000:]}"


def run_to(case_directory, environment, solver_path, end_time):
    control = case_directory / "system" / "controlDict"
    text = control.read_text()
    start = text.index("endTime ")
    stop = text.index(";", start)
    control.write_text(text[:start] + f"endTime         {end_time:g}" + text[stop:])
    status, log = run_logged([str(solver_path)], case_directory, environment)
    assert status == 0, f"fictitiousDomainFoam failed:\n{log[-3000:]}"


def force_rows(case_directory, start_time):
    with open(case_directory / "postProcessing" / "body" / f"{start_time:g}" / "force.csv") as table:
        rows = list(csv.reader(table))[1:]
    return np.array([[float(x) for x in row] for row in rows])


def assert_one_row_per_step(rows, start_time, end_time):
    """The rows' times are the steps' t_k = start + k dt, k = 1 .. n, once each."""
    steps = round((end_time - start_time) / TIME_STEP)
    expected = start_time + TIME_STEP * np.arange(1, steps + 1)
    assert rows.shape[0] == steps, (rows.shape[0], steps)
    assert np.allclose(rows[:, 0], expected, rtol=0, atol=1e-12), rows[:, 0]


def restarted_run(tmp_path, environment, solver_path, name, keep_multiplier):
    case_directory = tmp_path / name
    prepare(case_directory, environment)
    run_to(case_directory, environment, solver_path, 0.25)
    assert_one_row_per_step(force_rows(case_directory, 0), 0, 0.25)
    multiplier = case_directory / "0.25" / "body:multiplier"
    assert multiplier.is_file()
    if not keep_multiplier:
        multiplier.unlink()
    run_to(case_directory, environment, solver_path, 0.5)
    restarted_rows = force_rows(case_directory, 0.25)
    assert_one_row_per_step(restarted_rows, 0.25, 0.5)
    return read_internal_vector_field(case_directory / "0.5" / "U"), restarted_rows


def test_a_restart_continues_the_run_to_solver_tolerance(
    tmp_path, openfoam_environment, library_path, solver_path
):
    whole = tmp_path / "whole"
    prepare(whole, openfoam_environment)
    run_to(whole, openfoam_environment, solver_path, 0.5)
    velocity = read_internal_vector_field(whole / "0.5" / "U")
    forces = force_rows(whole, 0)
    assert_one_row_per_step(forces, 0, 0.5)
    forces_after = forces[forces[:, 0] > 0.25 + 1e-9]

    def differences(restarted_velocity, restarted_forces):
        assert restarted_forces.shape == forces_after.shape
        velocity_difference = np.abs(restarted_velocity - velocity).max() / np.abs(velocity).max()
        force_difference = np.abs(restarted_forces[:, 1:4] - forces_after[:, 1:4]).max() / np.abs(
            forces_after[:, 1:4]
        ).max()
        return velocity_difference, force_difference

    restarted = differences(*restarted_run(tmp_path, openfoam_environment, solver_path, "restarted", True))
    control = differences(*restarted_run(tmp_path, openfoam_environment, solver_path, "control", False))
    print(
        f"restart vs whole run: |dU|/|U| = {restarted[0]:.1e}, |dF|/|F| = {restarted[1]:.1e}; "
        f"without the multiplier: {control[0]:.1e}, {control[1]:.1e}"
    )
    assert max(restarted) < AGREEMENT, restarted
    assert max(control) > 1e-4, control
