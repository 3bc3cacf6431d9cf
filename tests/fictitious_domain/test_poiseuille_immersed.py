"""The fictitious-domain momentum source (openfoam_cases/src/fictitiousDomain)
turns immersed solid slabs into channel walls: plane Poiseuille flow in a 2D
channel, periodic in x and driven by a uniform body force G = -dp/dx / rho,
run by Debian's /usr/bin/pimpleFoam with libfictitiousDomain.so.

The mesh is 1.5 high and 60 cells across (h = 0.025); the slabs cover the
bottom and the top of it, leaving 40 cells of fluid between them. The
source sets u = u_s in every cell the body covers (chi > 0), so the fluid sees
walls at the centres of the outermost covered cells: the effective width is
the distance between those centres. On a uniform mesh the finite-volume
Laplacian is exact for a parabola, so the steady cell values equal the
analytic profile
    u(y) = u_s + G / (2 nu) (y - y_low) (y_high - y),
at the cell centres, up to the solver tolerance and the remaining transient
(exp(-14) after 14 viscous time scales). That is what is asserted, with a
relative tolerance of 1e-4 of the centreline velocity (measured: ~1e-6),
for three bodies:
  - slab surfaces on cell faces (chi is 0 or 1): effective width H + h
    = 1.025 for the nominal gap H = 1 (2.5 % wider, 5 % more centreline
    velocity than the nominal channel: the first-order wall position of a
    cell-wise constraint);
  - slab surfaces through cell centres (chi = 1/2 in one row of cells): the
    effective width is the true gap, 1.025;
  - the same slabs translating along x at V: the profile is shifted by V
    (the body is moved and projected again at every time step).
The reaction is checked too: at steady state the bodies hold the whole
driving force, G times the volume of the whole mesh (the body force acts in
the solid cells as well), less the drag of the mesh's no-slip walls on a
translating body's fluid, to 1e-5 (measured: 6e-7), and the torque is
that of this force at the slabs' centre line. The same channel as a
3D mesh (polyhedra instead of polygons, a body of tetrahedra) gives the 2D
solution cell by cell. The control run without the source flows through the
whole mesh, twice as fast. Bad input (a missing keyword or file, a
non-positive penalty factor, a body outside the fluid) stops the run with an
error naming it.

The library is built by `make build` into $FSCI_BUILD_DIR/openfoam/lib;
these tests fail, not skip, when it is missing.
"""

import csv
import re
import shutil
from pathlib import Path

import gmsh
import numpy as np
import pytest
from openfoam_testing import openfoam_environment, run_logged  # noqa: F401 (fixture)

CASE_TEMPLATE = Path(__file__).resolve().parent / "periodic_channel"
PIMPLE_FOAM = "/usr/bin/pimpleFoam"
BLOCK_MESH = "/usr/bin/blockMesh"

# Must match the case template (blockMeshDict, transportProperties,
# fvOptions, controlDict).
CELLS_X, CELLS_Y = 4, 60
LENGTH, HEIGHT, THICKNESS = 0.1, 1.5, 0.025
CELL_SIZE = HEIGHT / CELLS_Y
VISCOSITY = 1.0
DRIVING_ACCELERATION = 8.0
END_TIME = 1.5
TIME_STEP = 0.005

# The 3D variant: cubic cells (as high in z as in x and y), so that the
# penalty, which scales with the cell size, is the same as in 2D. (With
# cells half as high, nu dt / h_z^2 = 32, this periodic channel is unstable
# in plain pimpleFoam, with or without the source: a round-off mode of Uz
# grows about tenfold per step.)
CELLS_Z_3D = 2
THICKNESS_3D = CELLS_Z_3D * CELL_SIZE

# The rotating disk: centred in a square box HEIGHT wide.
DISK_CENTRE, DISK_RADIUS = 0.75, 0.3
ANGULAR_VELOCITY = 2.0
DISK_STEPS = 100

# Nominal slab surfaces (gap H = 1, 40 cells across).
LOW_SURFACE, HIGH_SURFACE = 0.25, 1.25

PROFILE_TOLERANCE = 1e-4  # relative to the centreline velocity
FORCE_TOLERANCE = 1e-5  # relative to G times the mesh volume
CHI_TOLERANCE = 1e-12


def write_slabs(path, low_surface, high_surface, x_range=(-0.05, 0.15), dim=2):
    """Two slabs, y < low_surface and y > high_surface, longer than the
    periodic mesh in x (and thicker in z in 3D), as one gmsh physical group:
    rectangles of triangles in 2D, boxes of tetrahedra in 3D."""
    gmsh.initialize(["-noenv"])
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("slabs")
        x_min, x_max = x_range
        if dim == 2:
            bottom = gmsh.model.occ.addRectangle(x_min, 0.0, 0.0, x_max - x_min, low_surface)
            top = gmsh.model.occ.addRectangle(
                x_min, high_surface, 0.0, x_max - x_min, HEIGHT - high_surface
            )
        else:
            z_min, z_max = -0.01, THICKNESS_3D + 0.01
            bottom = gmsh.model.occ.addBox(
                x_min, 0.0, z_min, x_max - x_min, low_surface, z_max - z_min
            )
            top = gmsh.model.occ.addBox(
                x_min, high_surface, z_min, x_max - x_min, HEIGHT - high_surface, z_max - z_min
            )
        gmsh.model.occ.synchronize()
        gmsh.model.addPhysicalGroup(dim, [bottom, top], 1)
        gmsh.model.setPhysicalName(dim, 1, "walls")
        gmsh.option.setNumber("Mesh.MeshSizeMax", 0.04)
        gmsh.model.mesh.generate(dim)
        gmsh.write(str(path))
    finally:
        gmsh.finalize()


def replace_once(path, old, new):
    text = path.read_text()
    assert text.count(old) == 1, f"{path}: expected one '{old}'"
    path.write_text(text.replace(old, new))


def make_three_dimensional(case_directory):
    """The same channel as a 3D mesh: CELLS_Z_3D cubic cells in z, periodic
    in z instead of empty, so the source sees polyhedra, not polygons."""
    replace_once(
        case_directory / "system" / "blockMeshDict",
        "(0   0   0.025) (0.1 0   0.025) (0.1 1.5 0.025) (0   1.5 0.025)",
        " ".join(
            f"({x} {y} {THICKNESS_3D:g})" for x, y in [(0, 0), (0.1, 0), (0.1, 1.5), (0, 1.5)]
        ),
    )
    replace_once(
        case_directory / "system" / "blockMeshDict",
        "(4 60 1)",
        f"({CELLS_X} {CELLS_Y} {CELLS_Z_3D})",
    )
    replace_once(
        case_directory / "system" / "blockMeshDict",
        """    frontAndBack
    {
        type            empty;
        faces           ((0 3 2 1) (4 5 6 7));
    }""",
        """    front
    {
        type            cyclic;
        neighbourPatch  back;
        faces           ((0 3 2 1));
    }
    back
    {
        type            cyclic;
        neighbourPatch  front;
        faces           ((4 5 6 7));
    }""",
    )
    for field in ["U", "p"]:
        replace_once(
            case_directory / "0" / field,
            """    frontAndBack
    {
        type            empty;
    }""",
            """    "(front|back)"
    {
        type            cyclic;
    }""",
        )


def prepare_case(destination, walls_entry=None, with_walls=True):
    """The template with `walls_entry` replacing the walls fvOption, or
    without the walls and the library for the control run."""
    shutil.copytree(CASE_TEMPLATE, destination)
    fv_options = destination / "system" / "fvOptions"
    text = fv_options.read_text()
    walls = re.search(r"^walls\n\{.*?^\}\n", text, flags=re.MULTILINE | re.DOTALL)
    assert walls, "no walls entry in the template's fvOptions"
    if with_walls:
        if walls_entry is not None:
            text = text.replace(walls.group(0), walls_entry)
    else:
        text = text.replace(walls.group(0), "")
        control_dict = destination / "system" / "controlDict"
        control = control_dict.read_text()
        without_libs = re.sub(r"^libs\s.*$", "", control, flags=re.MULTILINE)
        assert without_libs != control
        control_dict.write_text(without_libs)
    fv_options.write_text(text)
    return destination


def run_case(case_directory, environment):
    status, log = run_logged([BLOCK_MESH], case_directory, environment)
    assert status == 0, f"blockMesh failed:\n{log[-3000:]}"
    return run_logged([PIMPLE_FOAM], case_directory, environment)


def read_internal_field(path, components):
    """The cell values of an ASCII volScalarField or volVectorField."""
    text = path.read_text()
    kind = "vector" if components == 3 else "scalar"
    listed = re.search(
        rf"internalField\s+nonuniform\s+List<{kind}>\s*(\d+)\s*\((.*?)\)\s*;",
        text,
        flags=re.DOTALL,
    )
    assert listed, f"no nonuniform internalField in {path}"
    count = int(listed.group(1))
    if components == 3:
        rows = re.findall(r"\(([^()]*)\)", listed.group(2))
        values = np.array([[float(x) for x in row.split()] for row in rows])
        assert values.shape == (count, 3), f"{path}: {values.shape} for {count} cells"
    else:
        values = np.array([float(x) for x in listed.group(2).split()])
        assert values.shape == (count,), f"{path}: {values.shape} for {count} cells"
    return values


def cell_centres_y():
    """blockMesh numbers the cells x fastest: row j has centre (j + 1/2) h."""
    return (np.repeat(np.arange(CELLS_Y), CELLS_X) + 0.5) * CELL_SIZE


def read_force_history(case_directory):
    path = case_directory / "postProcessing" / "walls" / "0" / "force.csv"
    assert path.is_file(), f"{path} was not written"
    with path.open() as stream:
        rows = list(csv.DictReader(stream))
    assert rows, f"{path} has no rows"
    return {key: np.array([float(row[key]) for row in rows]) for key in rows[0]}


def walls_entry(body_mesh, extra=""):
    return f"""walls
{{
    type            fictitiousDomainSource;
    bodyMesh        "{body_mesh}";
{extra}}}
"""


BODIES = {
    # name: (low surface, high surface, translation velocity, expected
    #        walls of the effective channel: centres of the outermost
    #        covered cells)
    "surfaces_on_cell_faces": (
        LOW_SURFACE,
        HIGH_SURFACE,
        0.0,
        (LOW_SURFACE - CELL_SIZE / 2, HIGH_SURFACE + CELL_SIZE / 2),
    ),
    "surfaces_through_cell_centres": (
        LOW_SURFACE - CELL_SIZE / 2,
        HIGH_SURFACE + CELL_SIZE / 2,
        0.0,
        (LOW_SURFACE - CELL_SIZE / 2, HIGH_SURFACE + CELL_SIZE / 2),
    ),
    "surfaces_on_cell_faces_translating": (
        LOW_SURFACE,
        HIGH_SURFACE,
        0.4,
        (LOW_SURFACE - CELL_SIZE / 2, HIGH_SURFACE + CELL_SIZE / 2),
    ),
}


@pytest.mark.parametrize("body", sorted(BODIES))
def test_immersed_slabs_give_poiseuille_flow_of_the_effective_width(
    tmp_path, openfoam_environment, library_path, body
):
    low_surface, high_surface, wall_velocity, (wall_low, wall_high) = BODIES[body]
    # A translating body must keep covering the periodic mesh until the end.
    travel = wall_velocity * END_TIME
    x_range = (-0.05 - travel, 0.15)
    motion = (
        f"    motion\n    {{\n        velocity ({wall_velocity} 0 0);\n    }}\n"
        if wall_velocity
        else ""
    )
    case_directory = prepare_case(tmp_path / body, walls_entry("constant/walls.msh", motion))
    write_slabs(case_directory / "constant" / "walls.msh", low_surface, high_surface, x_range)

    status, log = run_case(case_directory, openfoam_environment)
    assert status == 0, f"pimpleFoam failed:\n{log[-3000:]}"
    assert "Selecting finite volume options type fictitiousDomainSource" in log
    assert f"penalty factor 1, {'moving' if wall_velocity else 'fixed'}" in log

    result = case_directory / f"{END_TIME:g}"
    y = cell_centres_y()
    velocity = read_internal_field(result / "U", 3)
    chi = read_internal_field(result / "walls:chi", 1)

    # chi is the exact covered fraction of every cell.
    expected_chi = np.clip((low_surface - (y - CELL_SIZE / 2)) / CELL_SIZE, 0, 1) + np.clip(
        ((y + CELL_SIZE / 2) - high_surface) / CELL_SIZE, 0, 1
    )
    assert np.abs(chi - expected_chi).max() < CHI_TOLERANCE

    centreline = DRIVING_ACCELERATION / (8 * VISCOSITY) * (wall_high - wall_low) ** 2
    inside = (y > wall_low) & (y < wall_high)
    expected_u = wall_velocity + np.where(
        inside, DRIVING_ACCELERATION / (2 * VISCOSITY) * (y - wall_low) * (wall_high - y), 0.0
    )
    profile_error = np.abs(velocity[:, 0] - expected_u).max() / centreline
    assert profile_error < PROFILE_TOLERANCE, (body, profile_error)
    # The flow stays parallel: no cross-flow.
    assert np.abs(velocity[:, 1]).max() < PROFILE_TOLERANCE * centreline
    # In the covered cells the constraint holds: the fluid moves with the body.
    covered = chi > 0
    assert np.abs(velocity[covered, 0] - wall_velocity).max() < PROFILE_TOLERANCE * centreline

    # At steady state the bodies hold the whole driving force, less the drag
    # of the mesh's own no-slip walls on the fluid that a translating body
    # carries along: nu V / (h / 2) per area on each of the two walls (the
    # wall-adjacent cells move at V and the wall gradient is one-sided).
    history = read_force_history(case_directory)
    wall_drag = 2 * VISCOSITY * wall_velocity / (CELL_SIZE / 2) * LENGTH * THICKNESS
    driving_force = DRIVING_ACCELERATION * LENGTH * HEIGHT * THICKNESS
    expected_force = driving_force - wall_drag
    # One row per step, the last one's too (written at the end of the run).
    steps = round(END_TIME / TIME_STEP)
    assert len(history["time"]) == steps
    assert history["time"] == pytest.approx(TIME_STEP * np.arange(1, steps + 1), rel=1e-9)
    assert abs(history["force_x"][-1] - expected_force) < FORCE_TOLERANCE * driving_force
    assert abs(history["force_y"][-1]) < FORCE_TOLERANCE * driving_force
    assert history["max_constraint_violation"][-1] < PROFILE_TOLERANCE * centreline
    # The slabs are symmetric about y = HEIGHT / 2 and the default rotation
    # centre is the origin: the torque is -(HEIGHT / 2) F_x about z.
    assert abs(history["torque_z"][-1] + HEIGHT / 2 * history["force_x"][-1]) < (
        FORCE_TOLERANCE * HEIGHT / 2 * driving_force
    )
    # In 2D the arms lie in the xy plane: x and y components are round-off.
    assert abs(history["torque_x"][-1]) + abs(history["torque_y"][-1]) < 1e-12 * driving_force
    # The written force density integrates to the same total.
    force_density = read_internal_field(result / "walls:forceDensity", 3)
    cell_volume = LENGTH / CELLS_X * CELL_SIZE * THICKNESS
    total = force_density[:, 0].sum() * cell_volume
    assert abs(total - expected_force) < FORCE_TOLERANCE * driving_force


def test_three_dimensional_mesh_gives_the_two_dimensional_solution(
    tmp_path, openfoam_environment, library_path
):
    """The polyhedral path: the same channel as a 3D mesh, CELLS_Z_3D cells
    in z and periodic in z, with the slabs as boxes of tetrahedra, against
    the 2D (polygon) run cell by cell at the end time, to 1e-8 of the
    centreline velocity (the runs differ by round-off and the linear
    solvers' tolerance), and the force per volume row by row."""
    results = {}
    for dim in (2, 3):
        case_directory = prepare_case(tmp_path / f"{dim}d")
        if dim == 3:
            make_three_dimensional(case_directory)
        write_slabs(
            case_directory / "constant" / "walls.msh", LOW_SURFACE, HIGH_SURFACE, dim=dim
        )
        status, log = run_case(case_directory, openfoam_environment)
        assert status == 0, f"pimpleFoam ({dim}D) failed:\n{log[-3000:]}"
        result = case_directory / f"{END_TIME:g}"
        results[dim] = (
            read_internal_field(result / "U", 3),
            read_internal_field(result / "walls:chi", 1),
            read_force_history(case_directory),
        )

    velocity_2d, chi_2d, history_2d = results[2]
    velocity_3d, chi_3d, history_3d = results[3]
    centreline = DRIVING_ACCELERATION / (8 * VISCOSITY) * (1.0 + CELL_SIZE) ** 2
    assert np.abs(velocity_2d[:, 0]).max() > 0.99 * centreline
    # Every z layer of the 3D mesh is the 2D mesh (blockMesh numbers z last).
    velocity_layers = velocity_3d.reshape(CELLS_Z_3D, -1, 3)
    chi_layers = chi_3d.reshape(CELLS_Z_3D, -1)
    for layer in range(CELLS_Z_3D):
        assert np.abs(velocity_layers[layer] - velocity_2d).max() < 1e-8 * centreline
        assert np.abs(chi_layers[layer] - chi_2d).max() < CHI_TOLERANCE
    force_2d = history_2d["force_x"] / THICKNESS
    force_3d = history_3d["force_x"] / THICKNESS_3D
    assert force_3d.shape == force_2d.shape
    assert np.abs(force_3d - force_2d).max() < 1e-8 * np.abs(force_2d).max()
    assert np.abs(history_3d["force_z"]).max() < 1e-8 * np.abs(history_3d["force_x"]).max()


def test_rotating_disk_carries_the_fluid_it_covers_in_rigid_rotation(
    tmp_path, openfoam_environment, library_path
):
    """The rotation path: an immersed disk of triangles spinning about its
    centre in a square box of the same channel (no driving force). Checked
    after DISK_STEPS steps, in the disk's position at the end time:
      - sum chi |c| is the area of the disk's polygon (the rotated body is
        projected again each step), to 1e-9;
      - in every fully covered cell the fluid velocity is the rigid rotation
        at the cell centre (the P0 projection of a linear field is its value
        at the centroid), to 1e-3 of omega R (measured 1.8e-4). Not tighter,
        and the constraint residual over all covered cells only to 1e-2
        (measured 4.4e-3, falling by about 0.8 per 10 steps): the polygon's
        rim turns through the rim cells, so their fractions and u_s change
        every step while the multiplier takes one Uzawa step per step;
      - the torque on the disk opposes the rotation and lies between that of
        the same disk in an unbounded Stokes fluid, 4 pi mu R^2 omega per
        length (measured 2.60 against 2.26), and that of Couette flow inside
        the box's inscribed circle (R_2 = 0.75), with the inner radius
        widened by a cell for the cell-wise wall (3.27); the net force
        nearly vanishes by symmetry (to 1e-3 of torque / R, measured 7e-5:
        the turning polygon is not quite symmetric)."""
    entry = walls_entry(
        "constant/disk.msh",
        f"    motion\n    {{\n        rotationCentre ({DISK_CENTRE} {DISK_CENTRE} 0);\n"
        f"        angularVelocity (0 0 {ANGULAR_VELOCITY});\n    }}\n",
    )
    case_directory = prepare_case(tmp_path / "disk", entry)
    fv_options = case_directory / "system" / "fvOptions"
    text = fv_options.read_text()
    drive = re.search(r"^drive\n\{.*?^\}\n", text, flags=re.MULTILINE | re.DOTALL)
    assert drive
    fv_options.write_text(text.replace(drive.group(0), ""))
    # A square box: as long in x as it is high, with square cells.
    block_mesh = case_directory / "system" / "blockMeshDict"
    replace_once(block_mesh, "(4 60 1)", f"({CELLS_Y} {CELLS_Y} 1)")
    for z in ("0", "0.025"):
        replace_once(block_mesh, f"(0.1 0   {z})", f"(1.5 0   {z})")
        replace_once(block_mesh, f"(0.1 1.5 {z})", f"(1.5 1.5 {z})")
    control_dict = case_directory / "system" / "controlDict"
    control = control_dict.read_text()
    end_time = f"endTime         {DISK_STEPS * TIME_STEP:g};"
    control = re.sub(r"^endTime\s.*$", end_time, control, flags=re.M)
    write_interval = f"writeInterval   {DISK_STEPS};"
    control = re.sub(r"^writeInterval\s.*$", write_interval, control, flags=re.M)
    control_dict.write_text(control)

    gmsh.initialize(["-noenv"])
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("disk")
        gmsh.model.occ.addDisk(DISK_CENTRE, DISK_CENTRE, 0.0, DISK_RADIUS, DISK_RADIUS)
        gmsh.model.occ.synchronize()
        gmsh.option.setNumber("Mesh.MeshSizeMax", 0.03)
        gmsh.model.mesh.generate(2)
        node_tags, coordinates, _ = gmsh.model.mesh.getNodes()
        _, triangle_nodes = gmsh.model.mesh.getElementsByType(2)
        gmsh.write(str(case_directory / "constant" / "disk.msh"))
    finally:
        gmsh.finalize()
    position = dict(zip(node_tags, np.asarray(coordinates).reshape(-1, 3)[:, :2]))
    corners = np.array([position[tag] for tag in triangle_nodes]).reshape(-1, 3, 2)
    edges_1, edges_2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    disk_area = 0.5 * np.abs(edges_1[:, 0] * edges_2[:, 1] - edges_1[:, 1] * edges_2[:, 0]).sum()

    status, log = run_case(case_directory, openfoam_environment)
    assert status == 0, f"pimpleFoam failed:\n{log[-3000:]}"
    assert "penalty factor 1, moving" in log

    result = case_directory / f"{DISK_STEPS * TIME_STEP:g}"
    velocity = read_internal_field(result / "U", 3)
    chi = read_internal_field(result / "walls:chi", 1)
    assert abs(chi.sum() * CELL_SIZE**2 - disk_area) < 1e-9 * disk_area

    index = np.arange(CELLS_Y * CELLS_Y)
    x = (index % CELLS_Y + 0.5) * CELL_SIZE - DISK_CENTRE
    y = (index // CELLS_Y + 0.5) * CELL_SIZE - DISK_CENTRE
    rigid = ANGULAR_VELOCITY * np.stack([-y, x], axis=1)
    full = chi > 1.0 - CHI_TOLERANCE
    assert full.sum() > 350  # 392 of the ~450 cells of its area
    rim_speed = ANGULAR_VELOCITY * DISK_RADIUS
    assert np.abs(velocity[full, :2] - rigid[full]).max() < 1e-3 * rim_speed

    history = read_force_history(case_directory)
    assert history["max_constraint_violation"][-1] < 1e-2 * rim_speed
    torque = history["torque_z"][-1] / THICKNESS  # per length, rho = 1
    assert torque * ANGULAR_VELOCITY < 0
    unbounded = 4 * np.pi * VISCOSITY * DISK_RADIUS**2 * ANGULAR_VELOCITY
    inner, outer = DISK_RADIUS + CELL_SIZE, HEIGHT / 2
    couette = 4 * np.pi * VISCOSITY * inner**2 * outer**2 * ANGULAR_VELOCITY / (outer**2 - inner**2)
    assert unbounded < abs(torque) < couette, (unbounded, torque, couette)
    force = np.hypot(history["force_x"][-1], history["force_y"][-1]) / THICKNESS
    assert force < 1e-3 * abs(torque) / DISK_RADIUS


def test_without_the_source_the_flow_fills_the_whole_mesh(tmp_path, openfoam_environment):
    """The control run: no immersed walls, so the fluid flows between the
    mesh's own no-slip walls 1.5 apart, with about (1.5 / 1.025)^2 = 2.1
    times the immersed channel's centreline velocity."""
    case_directory = prepare_case(tmp_path / "no_walls", with_walls=False)
    status, log = run_case(case_directory, openfoam_environment)
    assert status == 0, f"pimpleFoam failed:\n{log[-3000:]}"
    assert "fictitiousDomainSource" not in log

    velocity = read_internal_field(case_directory / f"{END_TIME:g}" / "U", 3)
    immersed_centreline = DRIVING_ACCELERATION / (8 * VISCOSITY) * (1.0 + CELL_SIZE) ** 2
    centreline = velocity[:, 0].max()
    assert centreline > 1.5 * immersed_centreline, centreline
    # The slabs' region moves: more than half the immersed centreline value.
    y = cell_centres_y()
    assert velocity[y < LOW_SURFACE, 0].max() > 0.5 * immersed_centreline


def run_bad_input(tmp_path, openfoam_environment, name, entry, body=True):
    case_directory = prepare_case(tmp_path / name, entry)
    if body:
        write_slabs(case_directory / "constant" / "walls.msh", LOW_SURFACE, HIGH_SURFACE)
    status, log = run_case(case_directory, openfoam_environment)
    assert status != 0, f"{name}: pimpleFoam accepted the bad input"
    return log


def test_missing_body_mesh_keyword_is_a_fatal_error_naming_it(
    tmp_path, openfoam_environment, library_path
):
    entry = "walls\n{\n    type            fictitiousDomainSource;\n}\n"
    log = run_bad_input(tmp_path, openfoam_environment, "no_keyword", entry)
    assert "FOAM FATAL IO ERROR" in log
    assert "'bodyMesh'" in log, log[-2000:]


def test_missing_body_mesh_file_is_a_fatal_error_naming_the_file(
    tmp_path, openfoam_environment, library_path
):
    log = run_bad_input(
        tmp_path, openfoam_environment, "no_file", walls_entry("constant/absent.msh"), body=False
    )
    assert "FOAM FATAL IO ERROR" in log
    assert "constant/absent.msh" in log, log[-2000:]


def test_non_positive_penalty_factor_is_a_fatal_error_naming_it(
    tmp_path, openfoam_environment, library_path
):
    entry = walls_entry("constant/walls.msh", "    penaltyFactor   -1;\n")
    log = run_bad_input(tmp_path, openfoam_environment, "bad_penalty", entry)
    assert "FOAM FATAL IO ERROR" in log
    assert "'penaltyFactor'" in log and "-1" in log, log[-2000:]


def test_body_outside_the_fluid_is_a_fatal_error_naming_it(
    tmp_path, openfoam_environment, library_path
):
    case_directory = prepare_case(tmp_path / "outside", walls_entry("constant/far.msh"))
    gmsh.initialize(["-noenv"])
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("far")
        gmsh.model.occ.addRectangle(5.0, 5.0, 0.0, 1.0, 1.0)
        gmsh.model.occ.synchronize()
        gmsh.model.mesh.generate(2)
        gmsh.write(str(case_directory / "constant" / "far.msh"))
    finally:
        gmsh.finalize()
    status, log = run_case(case_directory, openfoam_environment)
    assert status != 0
    assert "FOAM FATAL ERROR" in log
    assert "far.msh" in log and "entirely outside the fluid domain" in log, log[-2000:]
