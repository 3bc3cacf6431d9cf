"""What the tests that run OpenFOAM applications share: the environment of
scripts/openfoam-env.sh (the project's libraries and solvers on the paths), a
runner that keeps each application's log in its case, as OpenFOAM users do,
and readers of the ASCII internal fields the solvers write.

Found through `pythonpath = tests` in pytest.ini; a test module imports the
fixture by name so that pytest sees it.
"""

import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

REPOSITORY = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def openfoam_environment():
    """The environment of scripts/openfoam-env.sh, as the run scripts see it."""
    environment_script = REPOSITORY / "scripts" / "openfoam-env.sh"
    dump = subprocess.run(
        ["bash", "-c", f'source "{environment_script}" && env -0'],
        check=True,
        capture_output=True,
        env=os.environ.copy(),
    ).stdout.decode()
    return dict(entry.split("=", 1) for entry in dump.split("\0") if "=" in entry)


def run_logged(command, case_directory, environment):
    """Runs an OpenFOAM application in the case; returns (exit code, log)."""
    result = subprocess.run(
        command,
        cwd=case_directory,
        # OpenFOAM trusts PWD for the case path and warns when it is stale.
        env={**environment, "PWD": str(case_directory)},
        capture_output=True,
        text=True,
    )
    log = result.stdout + result.stderr
    (case_directory / ("log." + Path(command[0]).name)).write_text(log)
    return result.returncode, log


def read_internal_vector_field(path):
    text = path.read_text()
    listed = re.search(
        r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\((.*?)\)\s*;", text, flags=re.DOTALL
    )
    assert listed, f"no nonuniform internalField in {path}"
    rows = re.findall(r"\(([^()]*)\)", listed.group(2))
    values = np.array([[float(x) for x in row.split()] for row in rows])
    assert values.shape == (int(listed.group(1)), 3), f"{path}: {values.shape}"
    return values


def read_internal_scalar_field(path):
    text = path.read_text()
    listed = re.search(
        r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\((.*?)\)\s*;", text, flags=re.DOTALL
    )
    assert listed, f"no nonuniform internalField in {path}"
    values = np.array([float(x) for x in listed.group(2).split()])
    assert values.shape == (int(listed.group(1)),), f"{path}: {values.shape}"
    return values


def write_rectangles(path, rectangles, mesh_size):
    """A 2D gmsh body mesh of triangles: rectangle i of `rectangles`
    ((x0, y0, width, height) each) is physical group i + 1."""
    import gmsh

    gmsh.initialize(["-noenv"])
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add(Path(path).stem)
        surfaces = [
            gmsh.model.occ.addRectangle(x0, y0, 0.0, width, height) for x0, y0, width, height in rectangles
        ]
        gmsh.model.occ.synchronize()
        for group, surface in enumerate(surfaces, start=1):
            gmsh.model.addPhysicalGroup(2, [surface], group)
        gmsh.option.setNumber("Mesh.MeshSizeMin", mesh_size)
        gmsh.option.setNumber("Mesh.MeshSizeMax", mesh_size)
        gmsh.model.mesh.generate(2)
        gmsh.write(str(path))
    finally:
        gmsh.finalize()
