"""The fictitious-domain momentum source in parallel: the immersed-slab
Poiseuille channel of test_poiseuille_immersed.py (the periodic_channel case,
slab surfaces on the cell faces y = 0.25 and y = 1.25), run for a shortened
END_TIME serially and on two ranks (decomposePar, mpirun -np 2 pimpleFoam
-parallel, reconstructPar), must give the same solution: the source reduces
the body force and the "body outside the fluid" check over the ranks, and
every rank projects the body onto its own cells.

Three decompositions (Debian's scotch and metis are dummies; `simple`
across the height would cut at y = 0.75, in the fluid, so two are manual):
  - across the height: the rows below y = 0.125, the middle of the bottom
    slab, on the master (body cells only), the rest on the other rank;
  - fluid on one rank: the 40 rows of fluid on the second rank, which holds
    no body cell at all (the "body outside the fluid" check must be reduced
    over the ranks, not made per rank);
  - along the channel (simple, 2 x 1 x 1): a vertical cut through both slabs
    and the fluid, which also turns the periodic patches into processor
    cyclics.

Asserted: U cell by cell to 1e-8 of max |U|, and every column of the body
force history that the master writes to postProcessing to 1e-8 of the
largest |force_x| (the linear solvers stop at 1e-12: a parallel solve
differs from the serial one by round-off and that tolerance only; measured
2e-12 to 4e-11 for U, 4e-12 to 3e-11 for the force columns), and both logs
show the source active.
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
BLOCK_MESH = "/usr/bin/blockMesh"
PIMPLE_FOAM = "/usr/bin/pimpleFoam"
DECOMPOSE_PAR = "/usr/bin/decomposePar"
RECONSTRUCT_PAR = "/usr/bin/reconstructPar"
MPIRUN = "/usr/bin/mpirun"

# Must match the case template's blockMeshDict.
CELLS_X, CELLS_Y = 4, 60
HEIGHT = 1.5
CELL_SIZE = HEIGHT / CELLS_Y
LOW_SURFACE, HIGH_SURFACE = 0.25, 1.25

# 40 steps of 0.005: the flow is still developing, so every cell changes.
END_TIME = 0.2
RANKS = 2
AGREEMENT_TOLERANCE = 1e-8  # relative to max |U| and to max |force_x|

# The rank of every row of cells (row j has its centre at (j + 1/2) h) in
# the manual decompositions.
ROWS = np.arange(CELLS_Y)
FLUID_ROWS = (ROWS >= round(LOW_SURFACE / CELL_SIZE)) & (ROWS < round(HIGH_SURFACE / CELL_SIZE))
MANUAL_ROW_RANKS = {
    "across_the_height": (ROWS >= 5).astype(int),  # cut at y = 0.125
    "fluid_on_one_rank": FLUID_ROWS.astype(int),
}
CELLS_PER_RANK = {
    "across_the_height": [5 * CELLS_X, 55 * CELLS_X],
    "fluid_on_one_rank": [20 * CELLS_X, 40 * CELLS_X],
    "along_the_channel": [CELLS_Y * CELLS_X // 2] * 2,
}

SOURCE_SELECTED = "Selecting finite volume options type fictitiousDomainSource"


def write_slab_body(path):
    """The bottom slab y < LOW_SURFACE and the top slab y > HIGH_SURFACE,
    longer than the periodic mesh in x, as triangles in one physical group."""
    gmsh.initialize(["-noenv"])
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("slabs")
        x_min, width = -0.05, 0.2
        slabs = [
            gmsh.model.occ.addRectangle(x_min, 0.0, 0.0, width, LOW_SURFACE),
            gmsh.model.occ.addRectangle(x_min, HIGH_SURFACE, 0.0, width, HEIGHT - HIGH_SURFACE),
        ]
        gmsh.model.occ.synchronize()
        gmsh.model.addPhysicalGroup(2, slabs, 1)
        gmsh.option.setNumber("Mesh.MeshSizeMax", 0.04)
        gmsh.model.mesh.generate(2)
        gmsh.write(str(path))
    finally:
        gmsh.finalize()


def foam_header(class_name, location, object_name):
    return (
        "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
        f"    class       {class_name};\n    location    \"{location}\";\n"
        f"    object      {object_name};\n}}\n"
    )


def write_decomposition(case_directory, cut):
    """system/decomposeParDict for RANKS subdomains; for a manual cut also
    constant/cellDecomposition (blockMesh numbers the cells x fastest)."""
    if cut in MANUAL_ROW_RANKS:
        ranks = np.repeat(MANUAL_ROW_RANKS[cut], CELLS_X)
        (case_directory / "constant" / "cellDecomposition").write_text(
            foam_header("labelList", "constant", "cellDecomposition")
            + f"{ranks.size}\n(\n"
            + "\n".join(str(rank) for rank in ranks)
            + "\n)\n"
        )
        method = (
            "method          manual;\nmanualCoeffs\n{\n"
            '    dataFile        "cellDecomposition";\n}\n'
        )
    else:
        method = (
            "method          simple;\nsimpleCoeffs\n{\n    n               (2 1 1);\n"
            "    delta           0.001;\n}\n"
        )
    (case_directory / "system" / "decomposeParDict").write_text(
        foam_header("dictionary", "system", "decomposeParDict")
        + f"numberOfSubdomains {RANKS};\n"
        + method
    )


def prepare_case(destination):
    shutil.copytree(CASE_TEMPLATE, destination)
    control_dict = destination / "system" / "controlDict"
    control = control_dict.read_text()
    control = re.sub(r"^endTime\s.*$", f"endTime         {END_TIME:g};", control, flags=re.M)
    steps = round(END_TIME / 0.005)
    control = re.sub(r"^writeInterval\s.*$", f"writeInterval   {steps};", control, flags=re.M)
    control_dict.write_text(control)
    write_slab_body(destination / "constant" / "walls.msh")
    return destination


def read_velocity(path):
    listed = re.search(
        r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\((.*?)\)\s*;",
        path.read_text(),
        flags=re.DOTALL,
    )
    assert listed, f"no nonuniform vector internalField in {path}"
    rows = re.findall(r"\(([^()]*)\)", listed.group(2))
    values = np.array([row.split() for row in rows], dtype=float)
    assert values.shape == (int(listed.group(1)), 3), f"{path}: {values.shape}"
    return values


def read_force_history(case_directory):
    path = case_directory / "postProcessing" / "walls" / "0" / "force.csv"
    assert path.is_file(), f"{path} was not written"
    with path.open() as stream:
        rows = list(csv.DictReader(stream))
    assert rows, f"{path} has no rows"
    return {key: np.array([float(row[key]) for row in rows]) for key in rows[0]}


def run_step(command, case_directory, environment):
    status, log = run_logged(command, case_directory, environment)
    assert status == 0, f"{' '.join(command)} failed:\n{log[-3000:]}"
    return log


@pytest.fixture(scope="module")
def serial_run(tmp_path_factory, openfoam_environment):
    """The serial case directory and its pimpleFoam log."""
    serial = prepare_case(tmp_path_factory.mktemp("parallel_immersed") / "serial")
    run_step([BLOCK_MESH], serial, openfoam_environment)
    return serial, run_step([PIMPLE_FOAM], serial, openfoam_environment)


@pytest.mark.parametrize("cut", sorted(CELLS_PER_RANK))
def test_two_ranks_give_the_serial_solution(tmp_path, openfoam_environment, serial_run, cut):
    serial, serial_log = serial_run
    parallel = prepare_case(tmp_path / "parallel")
    run_step([BLOCK_MESH], parallel, openfoam_environment)
    write_decomposition(parallel, cut)
    decompose_log = run_step([DECOMPOSE_PAR], parallel, openfoam_environment)
    cells_per_rank = [int(n) for n in re.findall(r"Number of cells = (\d+)", decompose_log)]
    assert cells_per_rank == CELLS_PER_RANK[cut], decompose_log[-2000:]
    parallel_log = run_step(
        [
            MPIRUN,
            "--allow-run-as-root",
            "--oversubscribe",
            "-np",
            str(RANKS),
            PIMPLE_FOAM,
            "-parallel",
        ],
        parallel,
        openfoam_environment,
    )
    assert f"nProcs : {RANKS}" in parallel_log
    run_step([RECONSTRUCT_PAR, "-latestTime"], parallel, openfoam_environment)

    covered_volumes = []
    for log in (serial_log, parallel_log):
        assert SOURCE_SELECTED in log
        assert "penalty factor 1, fixed" in log
        covered_volumes += [float(v) for v in re.findall(r"covered volume (\S+),", log)]
    # Once per run, the same global sum: half the mesh (0.1 x 0.5 x 0.025).
    assert len(covered_volumes) == 2, covered_volumes
    assert covered_volumes[1] == pytest.approx(covered_volumes[0], rel=1e-12)
    assert covered_volumes[0] == pytest.approx(0.1 * 0.5 * 0.025, rel=1e-12)

    serial_velocity = read_velocity(serial / f"{END_TIME:g}" / "U")
    parallel_velocity = read_velocity(parallel / f"{END_TIME:g}" / "U")
    assert parallel_velocity.shape == serial_velocity.shape == (CELLS_X * CELLS_Y, 3)
    scale = np.abs(serial_velocity).max()
    assert scale > 0.5  # the flow has developed: 0.88 at the centreline
    velocity_difference = np.abs(parallel_velocity - serial_velocity).max() / scale
    assert velocity_difference < AGREEMENT_TOLERANCE, (cut, velocity_difference)

    serial_force = read_force_history(serial)
    parallel_force = read_force_history(parallel)
    assert not (parallel / "processor0" / "postProcessing").exists()
    assert np.array_equal(parallel_force["time"], serial_force["time"])
    force_scale = np.abs(serial_force["force_x"]).max()
    assert force_scale > 0
    assert serial_force.keys() == parallel_force.keys()
    for component in serial_force.keys() - {"time"}:
        force_difference = (
            np.abs(parallel_force[component] - serial_force[component]).max() / force_scale
        )
        assert force_difference < AGREEMENT_TOLERANCE, (cut, component, force_difference)
