"""blockMeshDict generation from the study file, and Debian's blockMesh on it."""

import re
import shutil
from pathlib import Path

import pytest

from fluid_mesh import box_placeholders, cells_along, fill_template, prepare_case, run_blockmesh

BLOCKMESH = "/usr/bin/blockMesh"


def test_2d_values_are_one_cell_thick_with_empty_sides():
    values = box_placeholders(2, [0.0, 0.0, 0.0], [1.0, 2.0, 1.0], 0.05, 0.1)
    assert values == {
        "X0": "0.0", "X1": "1.0", "Y0": "0.0", "Y1": "2.0", "Z0": "0.0", "Z1": "0.05",
        "NX": "10", "NY": "20", "NZ": "1", "Z_PATCH_TYPE": "empty",
    }


def test_3d_values_keep_every_digit():
    values = box_placeholders(3, [-0.5, 0.0, 0.25], [0.5, 1.0 / 3.0, 1.25], 0.05, 0.0714)
    assert values["NX"] == "14" and values["NZ"] == "14" and values["NY"] == "5"
    assert float(values["Y1"]) == 1.0 / 3.0
    assert values["Z0"] == "0.25" and values["Z1"] == "1.25"
    assert values["Z_PATCH_TYPE"] == "patch"


def test_cells_along_rounds_to_the_nearest_count():
    assert cells_along(1.0, 0.0357) == 28
    assert cells_along(1.0, 0.7) == 1
    assert cells_along(0.1, 1.0) == 1
    with pytest.raises(ValueError):
        cells_along(1.0, 0.0)


def test_an_empty_box_is_refused():
    with pytest.raises(ValueError, match=r"upper\[1\] = 0 must exceed lower\[1\] = 0"):
        box_placeholders(3, [0, 0, 0], [1, 0, 1], 0.1, 0.1)


def test_template_and_values_must_match():
    assert fill_template("(@A@ @B@ @A@)", {"A": "1", "B": "2"}) == "(1 2 1)"
    with pytest.raises(ValueError, match=r"without a value: \['B'\]"):
        fill_template("(@A@ @B@)", {"A": "1"})
    with pytest.raises(ValueError, match=r"without a placeholder: \['C'\]"):
        fill_template("(@A@)", {"A": "1", "C": "3"})


def test_prepared_case_has_no_placeholder_left(tmp_path, repository, shipped_study):
    box = shipped_study["geometry"]["fluid_box"]
    values = box_placeholders(2, box["lower"], box["upper"], box["thickness_2d"], 0.25)
    case = prepare_case(repository / "openfoam_cases/cases/box", tmp_path / "case", values)
    dictionary = (case / "system/blockMeshDict").read_text()
    assert "@" not in dictionary.split("\\*---")[-1]
    assert "(4 4 1)" in dictionary
    assert dictionary.count("type empty;") == 2
    assert (case / "system/controlDict").exists()


def header_count(path: Path, name: str) -> int:
    return int(re.search(rf"{name}:\s*(\d+)", path.read_text()).group(1))


@pytest.mark.skipif(shutil.which(BLOCKMESH) is None, reason="Debian's openfoam is not installed (make deps)")
@pytest.mark.parametrize("dim, expected_cells, expected_points", [(2, 4 * 4, 5 * 5 * 2), (3, 4 ** 3, 5 ** 3)])
def test_blockmesh_meshes_the_box(tmp_path, repository, shipped_study, dim, expected_cells, expected_points):
    box = shipped_study["geometry"]["fluid_box"]
    values = box_placeholders(dim, box["lower"], box["upper"], box["thickness_2d"], 0.25)
    case = prepare_case(repository / "openfoam_cases/cases/box", tmp_path / "case", values)
    with open(tmp_path / "blockMesh.log", "w") as log:
        run_blockmesh(case, BLOCKMESH, "/usr/share/openfoam", log)
    owner = case / "constant/polyMesh/owner"
    assert header_count(owner, "nCells") == expected_cells
    assert header_count(owner, "nPoints") == expected_points
    boundary = (case / "constant/polyMesh/boundary").read_text()
    assert boundary.count("type            empty;") == (2 if dim == 2 else 0)
    for patch in ("xMin", "xMax", "yMin", "yMax", "zMin", "zMax"):
        assert re.search(rf"^\s*{patch}\s*$", boundary, re.MULTILINE)
