"""The fictitious-domain temperature source
(openfoam_cases/src/fictitiousDomain/fictitiousDomainTemperatureSource)
turns immersed solid slabs into walls of fixed temperature: steady
conduction in the fluid at rest between a cold slab (y < 0.25, T1 = 1) and a
hot one (y > 1.25, T2 = 3) in the 2D channel of test_poiseuille_immersed.py
(periodic in x, adiabatic mesh walls), run by Debian's
/usr/bin/scalarTransportFoam with libfictitiousDomain.so as one
steady-state step.

The source holds T = T_s in every cell a body covers (chi > 0), so the
fluid sees walls at the centres of the outermost covered cells, as for the
velocity. On a uniform mesh the finite-volume Laplacian is exact for a
linear profile, so the steady cell values are
    T(y) = T1 + (T2 - T1) (y - y_low) / (y_high - y_low)
between those centres and T_s in the covered cells, up to the plain
penalty's residual (about 1/penaltyFactor of the temperature difference
across a cell, 1e-6 by default; twice that in a half-covered cell, whose
penalty is r chi) and the solver tolerance. Asserted to 1e-6 of T2 - T1 over
all cells (measured: 2.4e-8 for the slab surfaces on cell faces, chi 0 or 1,
and 4.9e-8 for surfaces through cell centres, chi 1/2 in one row: the
estimate h |grad T| / (penaltyFactor chi) of the wall cell's residual,
0.0488 / 1e6 / chi, over T2 - T1 = 2). With penaltyFactor 1e4 the
error is 100 times larger (measured 99.99): the plain penalty's residual is
the whole error. Bad input (a missing temperature) stops the run naming it.

The project's solver fictitiousDomainFoam (pimpleFoam plus a temperature
equation in rho c / k form, rho = Cp = k = 1 here) gives the same steady
profile with solveTemperature on, in transient steps (case template
heated_channel; a zero or missing rho, Cp or k stops it before the time
loop, naming the file and the key), and with it off reproduces
Debian's pimpleFoam on the immersed Poiseuille case of
test_poiseuille_immersed.py (template periodic_channel) to 1e-10 of the
centreline velocity.

The library and the solver are built by `make build` into
$FSCI_BUILD_DIR/openfoam/{lib,bin}; these tests fail, not skip, when they
are missing.
"""

import re
import shutil
from pathlib import Path

import gmsh
import numpy as np
import pytest
from openfoam_testing import (  # noqa: F401 (fixture)
    openfoam_environment,
    read_internal_scalar_field,
    read_internal_vector_field,
    run_logged,
)

CASE_TEMPLATE = Path(__file__).resolve().parent / "conduction_channel"
SOLVER_CASE_TEMPLATE = Path(__file__).resolve().parent / "heated_channel"
POISEUILLE_CASE_TEMPLATE = Path(__file__).resolve().parent / "periodic_channel"
SCALAR_TRANSPORT_FOAM = "/usr/bin/scalarTransportFoam"
BLOCK_MESH = "/usr/bin/blockMesh"
PIMPLE_FOAM = "/usr/bin/pimpleFoam"

# Must match the case template (blockMeshDict, fvOptions).
CELLS_X, CELLS_Y = 4, 60
HEIGHT = 1.5
CELL_SIZE = HEIGHT / CELLS_Y
COLD_TEMPERATURE, HOT_TEMPERATURE = 1.0, 3.0
LOW_SURFACE, HIGH_SURFACE = 0.25, 1.25

TEMPERATURE_TOLERANCE = 1e-6  # relative to T2 - T1
CHI_TOLERANCE = 1e-12


def write_slabs(path, low_surface, high_surface):
    """The cold slab y < low_surface as physical group 1 and the hot slab
    y > high_surface as group 2, triangles, longer than the mesh in x."""
    gmsh.initialize(["-noenv"])
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("slabs")
        bottom = gmsh.model.occ.addRectangle(-0.05, 0.0, 0.0, 0.2, low_surface)
        top = gmsh.model.occ.addRectangle(-0.05, high_surface, 0.0, 0.2, HEIGHT - high_surface)
        gmsh.model.occ.synchronize()
        gmsh.model.addPhysicalGroup(2, [bottom], 1)
        gmsh.model.addPhysicalGroup(2, [top], 2)
        gmsh.option.setNumber("Mesh.MeshSizeMax", 0.04)
        gmsh.model.mesh.generate(2)
        gmsh.write(str(path))
    finally:
        gmsh.finalize()


def run_case(case_directory, environment, solver=SCALAR_TRANSPORT_FOAM):
    status, log = run_logged([BLOCK_MESH], case_directory, environment)
    assert status == 0, f"blockMesh failed:\n{log[-3000:]}"
    return run_logged([solver], case_directory, environment)



def cell_centres_y():
    """blockMesh numbers the cells x fastest: row j has centre (j + 1/2) h."""
    return (np.repeat(np.arange(CELLS_Y), CELLS_X) + 0.5) * CELL_SIZE


def linear_profile_error(temperature):
    """max |T - T_exact| / (T2 - T1) over all cells, T_exact linear between
    the centres of the outermost covered cells and T_s beyond them."""
    y = cell_centres_y()
    wall_low, wall_high = LOW_SURFACE - CELL_SIZE / 2, HIGH_SURFACE + CELL_SIZE / 2
    difference = HOT_TEMPERATURE - COLD_TEMPERATURE
    expected = COLD_TEMPERATURE + difference * np.clip(
        (y - wall_low) / (wall_high - wall_low), 0, 1
    )
    return np.abs(temperature - expected).max() / difference


# name: (low surface, high surface); in both the effective walls are the
# centres of the outermost covered cells, LOW_SURFACE - h/2 and
# HIGH_SURFACE + h/2.
BODIES = {
    "surfaces_on_cell_faces": (LOW_SURFACE, HIGH_SURFACE),
    "surfaces_through_cell_centres": (
        LOW_SURFACE - CELL_SIZE / 2,
        HIGH_SURFACE + CELL_SIZE / 2,
    ),
}


@pytest.mark.parametrize("body", sorted(BODIES))
def test_immersed_slabs_give_linear_conduction_between_the_effective_walls(
    body, tmp_path, openfoam_environment, library_path
):
    low_surface, high_surface = BODIES[body]
    case_directory = tmp_path / body
    shutil.copytree(CASE_TEMPLATE, case_directory)
    write_slabs(case_directory / "constant" / "slabs.msh", low_surface, high_surface)

    status, log = run_case(case_directory, openfoam_environment)
    assert status == 0, f"scalarTransportFoam failed:\n{log[-3000:]}"
    assert "Selecting finite volume options type fictitiousDomainTemperatureSource" in log
    assert "temperature 1, penalty factor 1000000" in log
    assert "temperature 3, penalty factor 1000000" in log

    result = case_directory / "1"
    y = cell_centres_y()
    temperature = read_internal_scalar_field(result / "T")
    chi_cold = read_internal_scalar_field(result / "cold:chi")
    chi_hot = read_internal_scalar_field(result / "hot:chi")

    # Each body's chi is the exact covered fraction of every cell.
    expected_cold = np.clip((low_surface - (y - CELL_SIZE / 2)) / CELL_SIZE, 0, 1)
    expected_hot = np.clip(((y + CELL_SIZE / 2) - high_surface) / CELL_SIZE, 0, 1)
    assert np.abs(chi_cold - expected_cold).max() < CHI_TOLERANCE
    assert np.abs(chi_hot - expected_hot).max() < CHI_TOLERANCE

    error = linear_profile_error(temperature)
    assert error < TEMPERATURE_TOLERANCE, (body, error)
    print(f"{body}: max |T - T_exact| / (T2 - T1) = {error:.2e}")


def test_penalty_residual_falls_as_one_over_the_penalty_factor(
    tmp_path, openfoam_environment, library_path
):
    """The plain penalty's error is its residual |T - T_s| ~ 1/penaltyFactor:
    with penaltyFactor 1e4 instead of the default 1e6 the profile error is
    100 times larger, to 10 % (surfaces on cell faces)."""
    errors = {}
    for penalty_factor in (1e4, 1e6):
        case_directory = tmp_path / f"penalty_{penalty_factor:g}"
        shutil.copytree(CASE_TEMPLATE, case_directory)
        fv_options = case_directory / "system" / "fvOptions"
        text = fv_options.read_text()
        assert text.count("    temperature     ") == 2
        fv_options.write_text(
            text.replace(
                "    temperature     ",
                f"    penaltyFactor   {penalty_factor:g};\n    temperature     ",
            )
        )
        write_slabs(case_directory / "constant" / "slabs.msh", LOW_SURFACE, HIGH_SURFACE)
        status, log = run_case(case_directory, openfoam_environment)
        assert status == 0, f"scalarTransportFoam failed:\n{log[-3000:]}"
        temperature = read_internal_scalar_field(case_directory / "1" / "T")
        errors[penalty_factor] = linear_profile_error(temperature)
    ratio = errors[1e4] / errors[1e6]
    assert abs(ratio / 100 - 1) < 0.1, (errors, ratio)
    print(f"penalty 1e4 / 1e6: error ratio {ratio:.2f}")


def test_missing_temperature_is_a_fatal_error_naming_it(
    tmp_path, openfoam_environment, library_path
):
    case_directory = tmp_path / "no_temperature"
    shutil.copytree(CASE_TEMPLATE, case_directory)
    fv_options = case_directory / "system" / "fvOptions"
    text = fv_options.read_text()
    assert text.count("    temperature     3;\n") == 1
    fv_options.write_text(text.replace("    temperature     3;\n", ""))
    write_slabs(case_directory / "constant" / "slabs.msh", LOW_SURFACE, HIGH_SURFACE)
    status, log = run_case(case_directory, openfoam_environment)
    assert status != 0, "scalarTransportFoam accepted a body without a temperature"
    assert "FOAM FATAL IO ERROR" in log
    assert "'temperature'" in log, log[-2000:]


def test_fictitious_domain_foam_conducts_between_the_slabs(
    tmp_path, openfoam_environment, library_path, solver_path
):
    """fictitiousDomainFoam with solveTemperature on: the same slabs (surfaces
    on cell faces) in the fluid at rest, 30 transient steps of dt = W^2/DT,
    give the steady linear profile to the same 1e-6 (measured in the
    message), and the fluid stays at rest (|U| < 1e-12)."""
    case_directory = tmp_path / "solver"
    shutil.copytree(SOLVER_CASE_TEMPLATE, case_directory)
    write_slabs(case_directory / "constant" / "slabs.msh", LOW_SURFACE, HIGH_SURFACE)
    status, log = run_case(case_directory, openfoam_environment, str(solver_path))
    assert status == 0, f"fictitiousDomainFoam failed:\n{log[-3000:]}"
    assert "Reading field T" in log
    assert "Selecting finite volume options type fictitiousDomainTemperatureSource" in log

    result = case_directory / "30"
    error = linear_profile_error(read_internal_scalar_field(result / "T"))
    assert error < TEMPERATURE_TOLERANCE, error
    print(f"fictitiousDomainFoam: max |T - T_exact| / (T2 - T1) = {error:.2e}")
    velocity = result / "U"
    if "nonuniform" in velocity.read_text():
        assert np.abs(read_internal_vector_field(velocity)).max() < 1e-12
    else:
        assert re.search(r"internalField\s+uniform\s+\(0 0 0\)", velocity.read_text())


def test_fictitious_domain_foam_without_temperature_reproduces_pimple_foam(
    tmp_path, openfoam_environment, library_path, solver_path
):
    """fictitiousDomainFoam with solveTemperature off (the default) on the
    immersed Poiseuille case: the velocity at the end time equals
    pimpleFoam's cell by cell to 1e-10 of the centreline velocity (measured
    in the message), and so does the force history of the walls."""
    results = {}
    for name, solver in (("pimpleFoam", PIMPLE_FOAM), ("fictitiousDomainFoam", str(solver_path))):
        case_directory = tmp_path / name
        shutil.copytree(POISEUILLE_CASE_TEMPLATE, case_directory)
        # The slabs of test_poiseuille_immersed.py; its walls fvOption reads
        # every cell of the file, both physical groups.
        write_slabs(case_directory / "constant" / "walls.msh", LOW_SURFACE, HIGH_SURFACE)
        status, log = run_case(case_directory, openfoam_environment, solver)
        assert status == 0, f"{name} failed:\n{log[-3000:]}"
        assert "Reading field T" not in log
        velocity = read_internal_vector_field(case_directory / "1.5" / "U")
        force = (case_directory / "postProcessing" / "walls" / "0" / "force.csv").read_text()
        force_rows = np.array(
            [[float(x) for x in line.split(",")] for line in force.splitlines()[1:]]
        )
        results[name] = (velocity, force_rows)

    reference_velocity, reference_force = results["pimpleFoam"]
    velocity, force = results["fictitiousDomainFoam"]
    centreline = np.abs(reference_velocity[:, 0]).max()
    assert centreline > 1.0  # the immersed channel's 1.05
    difference = np.abs(velocity - reference_velocity).max() / centreline
    assert difference < 1e-10, difference
    print(f"fictitiousDomainFoam vs pimpleFoam: max |dU| / U_max = {difference:.2e}")
    assert force.shape == reference_force.shape
    assert np.abs(force - reference_force).max() < 1e-10 * np.abs(reference_force[:, 1]).max()


@pytest.mark.parametrize("keyword", ["rho", "Cp", "k"])
def test_fictitious_domain_foam_rejects_a_non_positive_heat_coefficient(
    keyword, tmp_path, openfoam_environment, library_path, solver_path
):
    """rho, Cp and k of constant/transportProperties: zero is an error naming
    the file and the key, before the time loop."""
    case_directory = tmp_path / f"bad_{keyword}"
    shutil.copytree(SOLVER_CASE_TEMPLATE, case_directory)
    transport = case_directory / "constant" / "transportProperties"
    text = transport.read_text()
    entry = f"{keyword:<16}1;"
    assert text.count(entry) == 1
    transport.write_text(text.replace(entry, f"{keyword:<16}0;"))
    write_slabs(case_directory / "constant" / "slabs.msh", LOW_SURFACE, HIGH_SURFACE)
    status, log = run_case(case_directory, openfoam_environment, str(solver_path))
    assert status != 0, f"fictitiousDomainFoam accepted {keyword} = 0"
    assert "FOAM FATAL IO ERROR" in log
    assert f"'{keyword}'" in log and "must be positive" in log, log[-2000:]
    assert "transportProperties" in log and "Starting time loop" not in log


def test_fictitious_domain_foam_names_a_missing_heat_coefficient(
    tmp_path, openfoam_environment, library_path, solver_path
):
    case_directory = tmp_path / "no_k"
    shutil.copytree(SOLVER_CASE_TEMPLATE, case_directory)
    transport = case_directory / "constant" / "transportProperties"
    text = transport.read_text()
    assert text.count("k               1;\n") == 1
    transport.write_text(text.replace("k               1;\n", ""))
    write_slabs(case_directory / "constant" / "slabs.msh", LOW_SURFACE, HIGH_SURFACE)
    status, log = run_case(case_directory, openfoam_environment, str(solver_path))
    assert status != 0, "fictitiousDomainFoam ran without k"
    assert "'k' (thermal conductivity, W/(m K)) is missing" in log, log[-2000:]
    assert "transportProperties" in log and "Starting time loop" not in log
