"""The fictitious-domain temperature source's reaction and moving bodies
(fictitiousDomainTemperatureSource with fictitiousDomainFoam):

  - heat flow: the cold (T1 = 1) and hot (T2 = 3) slabs of
    test_conduction_immersed.py in the fluid at rest, heated_channel
    template (rho = Cp = k = 1, 30 steps of dt = 1, steady): the penalty
    source integrated, written per step to
    postProcessing/<name>/0/heatFlow.csv, is at steady state the conducted
    heat k (T2 - T1) / H A between the effective walls (H = 1 + h, the
    centres of the outermost covered cells; A = 0.1 x 0.025 the slab
    face), into the fluid from the hot slab and out of it into the cold
    one: asserted to 1e-5 (measured in the message);
  - a moving body with a temperature that changes in time: the square of
    test_prescribed_motion.py (moving_body box, 40 x 40 cells) oscillating
    with u = cos(2 pi t) e_x, as the momentum body and, with the same
    motion block, as a temperature body at T_s(t) = 1 + t (a `table`), in a
    fluid at T = 0 with k/(rho c) = 1e-3: at every written time the
    temperature body's chi equals the momentum body's (the same motion
    read by the same code) to 1e-14, and the fully covered cells hold
    T_s(t) to 1e-5 (the penalty residual, here T_s/penaltyFactor times the
    diffusive leak).
"""

import csv
import shutil
from pathlib import Path

import numpy as np
from openfoam_testing import (  # noqa: F401 (fixture)
    openfoam_environment,
    read_internal_scalar_field,
    run_logged,
    write_rectangles,
)

HERE = Path(__file__).resolve().parent
BLOCK_MESH = "/usr/bin/blockMesh"

# heated_channel: must match its blockMeshDict and fvOptions.
CELLS_Y, HEIGHT = 60, 1.5
CELL_SIZE = HEIGHT / CELLS_Y
LOW_SURFACE, HIGH_SURFACE = 0.25, 1.25
COLD, HOT = 1.0, 3.0
FACE_AREA = 0.1 * 0.025

MOTION = """
    motion
    {
        rotationCentre  (0.5 0.5 0);
        velocity
        {
            type        sine;
            frequency   1;
            amplitude   1;
            scale       (1 0 0);
            level       (0 0 0);
            t0          -0.25;
        }
    }"""



def run(case_directory, environment, solver_path):
    status, log = run_logged([BLOCK_MESH], case_directory, environment)
    assert status == 0, f"blockMesh failed:\n{log[-3000:]}"
    status, log = run_logged([str(solver_path)], case_directory, environment)
    assert status == 0, f"fictitiousDomainFoam failed:\n{log[-3000:]}"
    return log


def heat_flow(case_directory, name):
    with open(case_directory / "postProcessing" / name / "0" / "heatFlow.csv") as table:
        rows = list(csv.DictReader(table))
    return np.array([float(row["time"]) for row in rows]), np.array([float(row["heat_flow"]) for row in rows])


def test_the_heat_flow_of_the_slabs_is_the_conducted_heat(
    tmp_path, openfoam_environment, library_path, solver_path
):
    case_directory = tmp_path / "slabs"
    shutil.copytree(HERE / "heated_channel", case_directory)
    write_rectangles(
        case_directory / "constant" / "slabs.msh",
        [(-0.05, 0.0, 0.2, LOW_SURFACE), (-0.05, HIGH_SURFACE, 0.2, HEIGHT - HIGH_SURFACE)],
        0.04,
    )
    run(case_directory, openfoam_environment, solver_path)
    gap = HIGH_SURFACE - LOW_SURFACE + CELL_SIZE
    conducted = (HOT - COLD) / gap * FACE_AREA  # k = 1
    times, hot = heat_flow(case_directory, "hot")
    _, cold = heat_flow(case_directory, "cold")
    # One row per step of dt = 1, the last one (t = endTime = 30) included.
    assert np.array_equal(times, np.arange(1, 31)), times
    hot_error = abs(hot[-1] / conducted - 1)
    cold_error = abs(-cold[-1] / conducted - 1)
    print(
        f"heat flow: hot {hot[-1]:.6e} W, cold {cold[-1]:.6e} W, conducted {conducted:.6e} W "
        f"(relative errors {hot_error:.1e}, {cold_error:.1e})"
    )
    assert hot_error < 1e-5 and cold_error < 1e-5, (hot_error, cold_error)


def test_a_moving_body_carries_its_time_dependent_temperature(
    tmp_path, openfoam_environment, library_path, solver_path
):
    case_directory = tmp_path / "moving"
    shutil.copytree(HERE / "moving_body", case_directory)
    (case_directory / "0" / "T").write_text(
        (case_directory / "0" / "p")
        .read_text()
        .replace("object      p;", "object      T;")
        .replace("dimensions      [0 2 -2 0 0 0 0];", "dimensions      [0 0 0 1 0 0 0];")
    )
    control = case_directory / "system" / "controlDict"
    control.write_text(
        control.read_text().replace("application     pimpleFoam;", "application     fictitiousDomainFoam;")
    )
    transport = case_directory / "constant" / "transportProperties"
    transport.write_text(transport.read_text() + "\nsolveTemperature yes;\nrho 1;\nCp 1000;\nk 1;\n")
    fv_options = case_directory / "system" / "fvOptions"
    text = fv_options.read_text().replace("    motion\n    {\n        MOTION\n    }", MOTION)
    fv_options.write_text(
        text
        + f"""
hotBody
{{
    type            fictitiousDomainTemperatureSource;
    bodyMesh        "constant/body.msh";
    temperature     table ((0 1) (1 2));
    {MOTION}
}}
"""
    )
    fv_solution = case_directory / "system" / "fvSolution"
    fv_solution.write_text(fv_solution.read_text().replace('"(U|UFinal)"', '"(U|UFinal|T|TFinal)"'))
    fv_schemes = case_directory / "system" / "fvSchemes"
    fv_schemes.write_text(
        fv_schemes.read_text().replace(
            "div(phi,U)      Gauss linear;", "div(phi,U)      Gauss linear;\n    div(phi,T)      Gauss linear;"
        )
    )
    write_rectangles(case_directory / "constant" / "body.msh", [(0.395, 0.395, 0.21, 0.21)], 0.05)
    log = run(case_directory, openfoam_environment, solver_path)
    assert "temperature 1, penalty factor 1000000, moving" in log

    for time in (0.1, 0.2, 0.3, 0.4, 0.5):
        directory = case_directory / f"{time:g}"
        chi = read_internal_scalar_field(directory / "hotBody:chi")
        assert np.abs(chi - read_internal_scalar_field(directory / "body:chi")).max() < 1e-14
        full = chi > 1 - 1e-12
        assert full.sum() >= 36  # the square covers 6 x 6 cells or more whole
        temperature = read_internal_scalar_field(directory / "T")
        error = np.abs(temperature[full] - (1 + time)).max()
        assert error < 1e-5, (time, error)
    times, flow = heat_flow(case_directory, "hotBody")
    # One row per step, the last one (t = 0.5) included.
    assert np.allclose(times, np.arange(1, 51) * 0.01) and np.isfinite(flow).all()
    # The body heats the colder fluid: the heat it has given, int Q dt.
    assert np.sum(flow) * 0.01 > 0
