"""fictitiousDomainFoam's heat in rho c / k form with viscous dissipation:
plane Couette flow between two immersed walls held at the same temperature
T0, the lower wall fixed, the upper one sliding in its own plane at U.

Derivation. Steady, fully developed: u = U s/H e_x (s the distance from the
lower wall, H the gap), so u . grad(T) = 0 and the heat equation
rho c (dT/dt + u . grad(T)) - k laplacian(T) = sigma:grad(u) reduces to
    -k T'' = 2 mu D:D = mu (du/ds)^2 = mu U^2 / H^2,
with T(0) = T(H) = T0:
    T(s) = T0 + mu U^2 / (2 k) (s/H) (1 - s/H),
a parabola with the maximum mu U^2 / (8 k) in the middle.

The case is the heated_channel template (periodic in x, 4 x 60 cells of
h = 0.025) with the slabs y < 0.25 and y > 1.25 as fictitiousDomainSource
bodies for U (the upper one moving with velocity (U 0 0), a slab 100 long so
that it covers the periodic mesh during the whole run) and as
fictitiousDomainTemperatureSource bodies for T (the upper one moving with the
same motion block). As in test_poiseuille_immersed.py the fluid sees the
walls at the centres of the outermost covered cells, so H = 1 + h. On this
uniform mesh the discrete solution is the parabola sampled at the cell
centres (the finite-volume Laplacian is exact for a quadratic, the Gauss
gradient for the linear velocity), up to the penalty residual of T and the
multiplier's convergence: asserted to 1e-6 of the maximum rise
mu U^2 / (8 k) over the fluid cells (measured in the message), with
rho = 2, Cp = 3, k = 1.5, nu = 1 and U = 1 (mu = 2: a rise of 1/6 K). With
viscousDissipation off the same run stays at T0 to 1e-9. 200 steps of
dt = 0.05: 10 s, 24 decay times H^2 rho c / (pi^2 k) of the slowest thermal
mode (and more of the viscous one), so the run is steady.
"""

import shutil
from pathlib import Path

import numpy as np
from openfoam_testing import (  # noqa: F401 (fixture)
    openfoam_environment,
    read_internal_scalar_field,
    read_internal_vector_field,
    run_logged,
    write_rectangles,
)

CASE_TEMPLATE = Path(__file__).resolve().parent / "heated_channel"
BLOCK_MESH = "/usr/bin/blockMesh"

# Must match the case template.
CELLS_X, CELLS_Y = 4, 60
HEIGHT = 1.5
CELL_SIZE = HEIGHT / CELLS_Y
LOW_SURFACE, HIGH_SURFACE = 0.25, 1.25

WALL_SPEED = 1.0
DENSITY, HEAT_CAPACITY, CONDUCTIVITY, VISCOSITY = 2.0, 3.0, 1.5, 1.0
WALL_TEMPERATURE = 1.0
TIME_STEP, STEPS = 0.05, 200
SLAB_LENGTH = 100.0

TOLERANCE = 1e-6  # relative to the maximum rise mu U^2 / (8 k)


def write_long_slabs(path):
    """Slab y < LOW_SURFACE as physical group 1 and slab y > HIGH_SURFACE as
    group 2, from x = -SLAB_LENGTH/2 to SLAB_LENGTH/2, a few triangles each."""
    x0 = -SLAB_LENGTH / 2
    write_rectangles(
        path,
        [(x0, 0.0, SLAB_LENGTH, LOW_SURFACE), (x0, HIGH_SURFACE, SLAB_LENGTH, HEIGHT - HIGH_SURFACE)],
        5.0,
    )


def fv_options():
    motion = f"motion {{ velocity ({WALL_SPEED} 0 0); }}"
    entries = []
    for name, group, extra in (("lower", 1, ""), ("upper", 2, motion)):
        entries.append(
            f"""{name}
{{
    type            fictitiousDomainSource;
    bodyMesh        "constant/walls.msh";
    physicalGroup   {group};
    rho             {DENSITY};
    {extra}
}}
{name}Temperature
{{
    type            fictitiousDomainTemperatureSource;
    bodyMesh        "constant/walls.msh";
    physicalGroup   {group};
    temperature     {WALL_TEMPERATURE};
    {extra}
}}
"""
        )
    return "\n".join(entries)


def run_couette(case_directory, environment, solver_path, dissipation):
    shutil.copytree(CASE_TEMPLATE, case_directory)
    transport = case_directory / "constant" / "transportProperties"
    text = transport.read_text()
    for keyword, value in (("rho", DENSITY), ("Cp", HEAT_CAPACITY), ("k", CONDUCTIVITY)):
        entry = f"{keyword:<16}1;"
        assert text.count(entry) == 1
        text = text.replace(entry, f"{keyword:<16}{value};")
    text += f"\nviscousDissipation {'yes' if dissipation else 'no'};\n"
    transport.write_text(text)
    options = case_directory / "system" / "fvOptions"
    header = options.read_text().split("cold\n")[0]
    options.write_text(header + fv_options())
    control = case_directory / "system" / "controlDict"
    text = control.read_text()
    for old, new in (
        ("endTime         30;", f"endTime         {TIME_STEP * STEPS:g};"),
        ("deltaT          1;", f"deltaT          {TIME_STEP};"),
        ("writeInterval   30;", f"writeInterval   {STEPS};"),
    ):
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    control.write_text(text)
    temperature = case_directory / "0" / "T"
    temperature.write_text(
        temperature.read_text().replace(
            "internalField   uniform 0;", f"internalField   uniform {WALL_TEMPERATURE};"
        )
    )
    write_long_slabs(case_directory / "constant" / "walls.msh")

    status, log = run_logged([BLOCK_MESH], case_directory, environment)
    assert status == 0, f"blockMesh failed:\n{log[-3000:]}"
    status, log = run_logged([str(solver_path)], case_directory, environment)
    assert status == 0, f"fictitiousDomainFoam failed:\n{log[-3000:]}"
    assert f"viscous dissipation {'on' if dissipation else 'off'}" in log
    result = case_directory / f"{TIME_STEP * STEPS:g}"
    return read_internal_scalar_field(result / "T"), read_internal_vector_field(result / "U")


def fluid_coordinate():
    """s of every cell centre from the effective lower wall (the centre of
    the outermost covered cell), the gap H, and the fluid cells' mask."""
    y = (np.repeat(np.arange(CELLS_Y), CELLS_X) + 0.5) * CELL_SIZE
    lower_wall = LOW_SURFACE - CELL_SIZE / 2
    gap = HIGH_SURFACE + CELL_SIZE / 2 - lower_wall
    fluid = (y > LOW_SURFACE) & (y < HIGH_SURFACE)
    return y - lower_wall, gap, fluid



def test_couette_flow_heats_to_the_analytic_parabola(
    tmp_path, openfoam_environment, library_path, solver_path
):
    temperature, velocity = run_couette(tmp_path / "dissipation", openfoam_environment, solver_path, True)
    s, gap, fluid = fluid_coordinate()
    viscosity = DENSITY * VISCOSITY
    rise = viscosity * WALL_SPEED**2 / (8 * CONDUCTIVITY)

    velocity_error = np.abs(velocity[fluid, 0] - WALL_SPEED * s[fluid] / gap).max() / WALL_SPEED
    expected = WALL_TEMPERATURE + viscosity * WALL_SPEED**2 / (2 * CONDUCTIVITY) * (s / gap) * (1 - s / gap)
    temperature_error = np.abs(temperature[fluid] - expected[fluid]).max() / rise
    print(
        f"Couette: max |u - U s/H| / U = {velocity_error:.1e}, "
        f"max |T - T_exact| / (mu U^2 / 8k) = {temperature_error:.1e}"
    )
    assert velocity_error < TOLERANCE, velocity_error
    assert temperature_error < TOLERANCE, temperature_error
    assert abs(temperature.max() - WALL_TEMPERATURE - rise * (1 - (CELL_SIZE / gap) ** 2)) < 1e-3 * rise


def test_without_dissipation_the_couette_flow_stays_at_the_wall_temperature(
    tmp_path, openfoam_environment, library_path, solver_path
):
    temperature, _ = run_couette(tmp_path / "no_dissipation", openfoam_environment, solver_path, False)
    assert np.abs(temperature - WALL_TEMPERATURE).max() < 1e-9
