"""The OpenFOAM development kit works: a library compiled by `wmake libso`
against the headers from Debian's source package is loaded by Debian's own
/usr/bin/pimpleFoam, and its fvOption changes the solution as it should.

The case is a fully periodic unit box at rest, so nothing but the source can
move the fluid: with a uniform acceleration a the exact solution is
U(t) = a t in every cell, and without the option U stays zero.

The library is built by `make build` (scripts/build-openfoam.sh) into
$FSCI_BUILD_DIR/openfoam/lib; these tests fail, not skip, when it is missing.
"""

import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from openfoam_testing import openfoam_environment, run_logged  # noqa: F401 (fixture)

CASE_TEMPLATE = Path(__file__).resolve().parent / "periodic_box"
LIBRARY_NAME = "libfsciUniformAcceleration.so"
PIMPLE_FOAM = "/usr/bin/pimpleFoam"
BLOCK_MESH = "/usr/bin/blockMesh"

# Must match system/fvOptions and system/controlDict of the template.
ACCELERATION = np.array([0.3, -0.2, 0.1])
WRITE_TIMES = [0.1, 0.2, 0.3, 0.4, 0.5]
CELL_COUNT = 64

# a t is reached up to the linear solvers' tolerance (1e-12) and round-off;
# 1e-6 relative leaves room for neither a missing step (10 % off) nor a
# wrongly scaled source to pass.
RELATIVE_TOLERANCE = 1e-6


@pytest.fixture(scope="module")
def library_path(openfoam_environment):
    path = Path(openfoam_environment["FOAM_USER_LIBBIN"]) / LIBRARY_NAME
    assert path.is_file(), f"{path} does not exist: run 'make build' first"
    return path


def prepare_case(destination, with_option, fvoption_text=None):
    shutil.copytree(CASE_TEMPLATE, destination)
    if not with_option:
        (destination / "system" / "fvOptions").unlink()
        control_dict = destination / "system" / "controlDict"
        text = control_dict.read_text()
        without_libs = re.sub(r"^libs\s.*$", "", text, flags=re.MULTILINE)
        assert without_libs != text
        control_dict.write_text(without_libs)
    if fvoption_text is not None:
        (destination / "system" / "fvOptions").write_text(fvoption_text)
    return destination


def run_case(case_directory, environment):
    status, log = run_logged([BLOCK_MESH], case_directory, environment)
    assert status == 0, f"blockMesh failed:\n{log[-3000:]}"
    return run_logged([PIMPLE_FOAM], case_directory, environment)


def read_internal_vector_field(path):
    """The cell values of an ASCII volVectorField, uniform or not."""
    text = path.read_text()
    uniform = re.search(r"internalField\s+uniform\s+\(([^)]*)\)\s*;", text)
    if uniform:
        value = np.array([float(x) for x in uniform.group(1).split()])
        return np.tile(value, (CELL_COUNT, 1))
    listed = re.search(
        r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\((.*?)\)\s*;",
        text,
        flags=re.DOTALL,
    )
    assert listed, f"no internalField in {path}"
    count = int(listed.group(1))
    values = np.array(
        [[float(x) for x in row.split()] for row in re.findall(r"\(([^()]*)\)", listed.group(2))]
    )
    assert values.shape == (count, 3), f"{path}: {values.shape} values for {count} cells"
    return values


def test_library_links_debians_openfoam(library_path):
    """The library resolves libOpenFOAM and libfvOptions to Debian's /usr/lib."""
    ldd = subprocess.run(["ldd", str(library_path)], check=True, capture_output=True, text=True)
    assert "not found" not in ldd.stdout, ldd.stdout
    resolved = dict(re.findall(r"^\s*(\S+\.so\S*) => (\S+)", ldd.stdout, flags=re.MULTILINE))
    for dependency in ["libOpenFOAM.so", "libfiniteVolume.so", "libfvOptions.so"]:
        assert dependency in resolved, f"{library_path} does not link {dependency}"
        assert os.path.realpath(resolved[dependency]) == os.path.realpath(f"/usr/lib/{dependency}")


def test_headers_and_environment_match_debians_binaries(tmp_path, openfoam_environment):
    """The headers are those of the installed binaries (same API and patch level),
    and the environment compiles with their label size and precision: a
    mismatch would still link and then corrupt memory at run time."""
    case_directory = prepare_case(tmp_path / "banner", with_option=False)
    status, log = run_logged([BLOCK_MESH], case_directory, openfoam_environment)
    assert status == 0, f"blockMesh failed:\n{log[-3000:]}"

    build = re.search(r"^Build\s*:\s*OPENFOAM=(\d+) patch=(\d+)", log, flags=re.MULTILINE)
    arch = re.search(r'^Arch\s*:\s*"LSB;label=(\d+);scalar=(\d+)"', log, flags=re.MULTILINE)
    assert build and arch, log[:2000]

    api_info = Path(openfoam_environment["WM_PROJECT_DIR"]) / "META-INFO" / "api-info"
    headers = dict(line.split("=", 1) for line in api_info.read_text().split())
    assert (headers["api"], headers["patch"]) == build.groups()

    assert int(arch.group(1)) == int(openfoam_environment["WM_LABEL_SIZE"])
    scalar_bits = {"SP": 32, "DP": 64}[openfoam_environment["WM_PRECISION_OPTION"]]
    assert int(arch.group(2)) == scalar_bits


def test_uniform_acceleration_gives_a_times_t(tmp_path, openfoam_environment, library_path):
    case_directory = prepare_case(tmp_path / "accelerated", with_option=True)
    status, log = run_case(case_directory, openfoam_environment)
    assert status == 0, f"pimpleFoam failed:\n{log[-3000:]}"

    assert "Selecting finite volume options type fsciUniformAcceleration" in log
    assert f"in {CELL_COUNT} cells" in log, "the option did not select every cell"

    for time in WRITE_TIMES:
        velocity = read_internal_vector_field(case_directory / f"{time:g}" / "U")
        expected = ACCELERATION * time
        mean_velocity = velocity.mean(axis=0)
        relative_error = np.linalg.norm(mean_velocity - expected) / np.linalg.norm(expected)
        assert relative_error < RELATIVE_TOLERANCE, (time, mean_velocity, expected)
        # No walls and a uniform source: the flow stays uniform, cell by cell.
        worst_cell = np.abs(velocity - expected).max() / np.linalg.norm(expected)
        assert worst_cell < RELATIVE_TOLERANCE, (time, worst_cell)


def test_without_the_option_the_fluid_stays_at_rest(tmp_path, openfoam_environment):
    case_directory = prepare_case(tmp_path / "at_rest", with_option=False)
    status, log = run_case(case_directory, openfoam_environment)
    assert status == 0, f"pimpleFoam failed:\n{log[-3000:]}"
    assert "fsciUniformAcceleration" not in log

    velocity = read_internal_vector_field(case_directory / f"{WRITE_TIMES[-1]:g}" / "U")
    assert np.abs(velocity).max() < 1e-12


def test_missing_acceleration_entry_is_a_fatal_error_naming_it(
    tmp_path, openfoam_environment, library_path
):
    fvoption_without_acceleration = """FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      fvOptions;
}

drive
{
    type            fsciUniformAcceleration;
    selectionMode   all;
}
"""
    case_directory = prepare_case(
        tmp_path / "bad_input", with_option=True, fvoption_text=fvoption_without_acceleration
    )
    status, log = run_case(case_directory, openfoam_environment)
    assert status != 0
    assert "FOAM FATAL IO ERROR" in log
    assert "'acceleration'" in log, log[-2000:]
