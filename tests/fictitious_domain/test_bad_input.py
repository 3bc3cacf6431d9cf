"""Bad input to fictitiousDomainFoam and the fictitious-domain fvOptions is
a fatal error whose message names the file and the value, before the time
loop where the error is known then (the moving_body box, 40 x 40 cells on
[0, 1]^2, with a square body of side 0.21 in the middle unless a test says
otherwise):

  - the body mesh file missing, inverted (clockwise triangles), overlapping
    itself (chi > 1: the square triangulated twice in one mesh), or entirely
    outside the fluid domain;
  - a body that leaves the domain during the run: fully inside at t = 0, it
    has left when its overlap with the fluid mesh (summed over the ranks)
    drops below (1 - 1e-9) of the initial overlap (a body only partly
    inside at t = 0 when the overlap reaches zero; the rule is in
    fictitiousDomainMesh.H). The square moving at 5 m/s along x touches the
    wall x = 1 during the step to t = 0.08 (edge at 0.605 + 5 t), the
    error names that time;
  - a missing field file (OpenFOAM's own message names it);
  - a non-positive viscosity nu or time step deltaT.
"""

import re
import shutil
from pathlib import Path

import pytest
from openfoam_testing import openfoam_environment, run_logged, write_rectangles  # noqa: F401 (fixture)

CASE_TEMPLATE = Path(__file__).resolve().parent / "moving_body"
BLOCK_MESH = "/usr/bin/blockMesh"
SQUARE = (0.395, 0.395, 0.21, 0.21)
BODY_MESH = "constant/body.msh"



def replace_once(path, old, new):
    text = path.read_text()
    assert text.count(old) == 1, (path, old)
    path.write_text(text.replace(old, new))


def write_square_triangles(path, triangles):
    """The square's four corners (counter-clockwise from (x0, y0)) and the
    given triangles of them (1-based), gmsh 2.2 ASCII."""
    x0, y0, width, height = SQUARE
    corners = [(x0, y0), (x0 + width, y0), (x0 + width, y0 + height), (x0, y0 + height)]
    nodes = "\n".join(f"{i + 1} {x} {y} 0" for i, (x, y) in enumerate(corners))
    elements = "\n".join(f"{i + 1} 2 2 1 1 {a} {b} {c}" for i, (a, b, c) in enumerate(triangles))
    path.write_text(
        "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
        f"$Nodes\n4\n{nodes}\n$EndNodes\n"
        f"$Elements\n{len(triangles)}\n{elements}\n$EndElements\n"
    )


CLOCKWISE = [(1, 3, 2), (1, 4, 3)]
# The square twice: every covered cell is covered twice (chi = 2).
DOUBLED = [(1, 2, 3), (1, 3, 4), (1, 2, 4), (2, 3, 4)]


def run_bad_case(case_directory, environment, solver_path, body=(SQUARE,), motion="", edit=None):
    shutil.copytree(CASE_TEMPLATE, case_directory)
    replace_once(case_directory / "system" / "fvOptions", "        MOTION", motion)
    replace_once(
        case_directory / "system" / "controlDict",
        "application     pimpleFoam;",
        "application     fictitiousDomainFoam;",
    )
    if body:
        write_rectangles(case_directory / BODY_MESH, list(body), 0.05)
    if edit:
        edit(case_directory)
    status, log = run_logged([BLOCK_MESH], case_directory, environment)
    assert status == 0, f"blockMesh failed:\n{log[-3000:]}"
    status, log = run_logged([str(solver_path)], case_directory, environment)
    assert status != 0, f"fictitiousDomainFoam accepted the case:\n{log[-2000:]}"
    assert "FOAM FATAL" in log, log[-2000:]
    return log


def assert_before_the_time_loop(log):
    assert "Starting time loop" not in log, log[-2000:]


def test_a_missing_body_mesh_is_named(tmp_path, openfoam_environment, library_path, solver_path):
    log = run_bad_case(tmp_path / "missing", openfoam_environment, solver_path, body=())
    assert "bodyMesh" in log and str(tmp_path / "missing" / BODY_MESH) in log, log[-2000:]
    assert_before_the_time_loop(log)


def test_an_inverted_body_mesh_is_named(tmp_path, openfoam_environment, library_path, solver_path):
    log = run_bad_case(
        tmp_path / "inverted",
        openfoam_environment,
        solver_path,
        body=(),
        edit=lambda case: write_square_triangles(case / BODY_MESH, CLOCKWISE),
    )
    assert str(tmp_path / "inverted" / BODY_MESH) in log, log[-2000:]
    assert re.search(r"invert|orientation|negative", log), log[-2000:]
    assert_before_the_time_loop(log)


def test_an_overlapping_body_mesh_gives_chi_above_one(
    tmp_path, openfoam_environment, library_path, solver_path
):
    log = run_bad_case(
        tmp_path / "overlapping",
        openfoam_environment,
        solver_path,
        body=(),
        edit=lambda case: write_square_triangles(case / BODY_MESH, DOUBLED),
    )
    assert str(tmp_path / "overlapping" / BODY_MESH) in log, log[-2000:]
    assert re.search(r"covered fraction \S+ of fluid cell \d+ is outside \[0, 1\]", log), log[-2000:]
    assert_before_the_time_loop(log)


def test_a_body_outside_the_domain_is_named(tmp_path, openfoam_environment, library_path, solver_path):
    log = run_bad_case(
        tmp_path / "outside", openfoam_environment, solver_path, body=((5.0, 5.0, 0.21, 0.21),)
    )
    assert "lies entirely outside the fluid domain at t = 0" in log, log[-2000:]
    assert str(tmp_path / "outside" / BODY_MESH) in log
    assert_before_the_time_loop(log)


def test_a_body_that_leaves_the_domain_stops_the_run_naming_the_time(
    tmp_path, openfoam_environment, library_path, solver_path
):
    log = run_bad_case(
        tmp_path / "leaving",
        openfoam_environment,
        solver_path,
        motion="        velocity        (5 0 0);",
    )
    match = re.search(r"the body (\S+) leaves the fluid domain at t = (\S+) \(overlap", log)
    assert match, log[-2000:]
    assert match.group(1).strip('"') == str(tmp_path / "leaving" / BODY_MESH)
    assert float(match.group(2)) == pytest.approx(0.08)
    assert "fully inside then" in log


def test_a_missing_field_file_is_named(tmp_path, openfoam_environment, library_path, solver_path):
    log = run_bad_case(
        tmp_path / "no_U",
        openfoam_environment,
        solver_path,
        edit=lambda case: (case / "0" / "U").unlink(),
    )
    assert "cannot find file" in log and str(tmp_path / "no_U" / "0" / "U") in log, log[-2000:]
    assert_before_the_time_loop(log)


def test_a_non_positive_viscosity_is_named(tmp_path, openfoam_environment, library_path, solver_path):
    log = run_bad_case(
        tmp_path / "nu",
        openfoam_environment,
        solver_path,
        edit=lambda case: replace_once(
            case / "constant" / "transportProperties", "nu              0.01;", "nu              0;"
        ),
    )
    assert "'nu' must be positive" in log and "transportProperties" in log, log[-2000:]
    assert_before_the_time_loop(log)


@pytest.mark.parametrize("time_step", ["0", "-0.01"])
def test_a_non_positive_time_step_is_named(
    time_step, tmp_path, openfoam_environment, library_path, solver_path
):
    log = run_bad_case(
        tmp_path / "dt",
        openfoam_environment,
        solver_path,
        edit=lambda case: replace_once(
            case / "system" / "controlDict", "deltaT          0.01;", f"deltaT          {time_step};"
        ),
    )
    assert "'deltaT' must be positive" in log and "controlDict" in log, log[-2000:]
    assert_before_the_time_loop(log)
