"""gmsh solid meshes at the coarsest resolution of the shipped study: the
file is MSH 4.1, has cells, lies inside the fluid box and is the rotated
square/cube (its measure and its corners)."""

import math

import meshio
import numpy as np
import pytest

from solid_mesh import generate_solid_mesh


def measures(points: np.ndarray, cells: np.ndarray, dim: int) -> np.ndarray:
    edges = points[cells[:, 1:]] - points[cells[:, :1]]
    if dim == 2:
        return 0.5 * (edges[:, 0, 0] * edges[:, 1, 1] - edges[:, 0, 1] * edges[:, 1, 0])
    return np.linalg.det(edges) / 6.0


@pytest.mark.parametrize("dim", [2, 3])
def test_coarsest_solid_mesh(tmp_path, shipped_study, dim):
    solid = shipped_study["geometry"]["solid"]
    box = shipped_study["geometry"]["fluid_box"]
    size = shipped_study["sweep"]["resolutions"][0]["solid_mesh_size"]
    path = tmp_path / f"solid_d{dim}.msh"
    counts = generate_solid_mesh(path, dim, solid["center"], solid["edge_length"],
                                 solid["rotation_degrees"], solid["rotation_axis"], size)

    assert path.read_text().startswith("$MeshFormat\n4.1 0 8\n")
    mesh = meshio.read(path)
    cell_type = "triangle" if dim == 2 else "tetra"
    assert [block.type for block in mesh.cells] == [cell_type]  # no boundary elements saved
    cells = mesh.cells_dict[cell_type]
    points = mesh.points[:, :dim]
    assert counts["cells"] == len(cells) > 0
    assert counts["nodes"] == len(points) > 0

    lower, upper = np.array(box["lower"][:dim]), np.array(box["upper"][:dim])
    assert np.all(points > lower) and np.all(points < upper)
    if dim == 2:
        assert np.all(mesh.points[:, 2] == 0.0)

    # Every cell positively oriented for gmsh's ordering, and together the region.
    cell_measures = measures(mesh.points[:, :dim], cells, dim)
    assert np.all(cell_measures > 0)
    assert cell_measures.sum() == pytest.approx(solid["edge_length"] ** dim, rel=1e-12)

    # The corners are the rotated ones: all at half the diagonal from the centre,
    # and (2D) the first corner at the rotation angle plus 225 degrees.
    center = np.array(solid["center"][:dim])
    distances = np.linalg.norm(points - center, axis=1)
    half_diagonal = 0.5 * solid["edge_length"] * math.sqrt(dim)
    assert distances.max() == pytest.approx(half_diagonal, rel=1e-12)
    corners = points[np.isclose(distances, half_diagonal, rtol=1e-12)]
    assert len(corners) == 2 ** dim
    if dim == 2:
        angles = sorted(math.degrees(math.atan2(*(corner - center)[::-1])) % 360 for corner in corners)
        expected = sorted((solid["rotation_degrees"] + 45 + 90 * k) % 360 for k in range(4))
        assert angles == pytest.approx(expected, abs=1e-9)


def test_finer_size_gives_more_cells(tmp_path, shipped_study):
    solid = shipped_study["geometry"]["solid"]
    coarse = generate_solid_mesh(tmp_path / "a.msh", 2, solid["center"], solid["edge_length"],
                                 solid["rotation_degrees"], solid["rotation_axis"], 0.1)
    fine = generate_solid_mesh(tmp_path / "b.msh", 2, solid["center"], solid["edge_length"],
                               solid["rotation_degrees"], solid["rotation_axis"], 0.05)
    # Halving h about quadruples the triangles (unstructured: within 40 %).
    assert 4 * 0.6 < fine["cells"] / coarse["cells"] < 4 * 1.4


def test_bad_dimension_is_refused(tmp_path):
    with pytest.raises(ValueError, match="dim must be 2 or 3"):
        generate_solid_mesh(tmp_path / "x.msh", 1, [0, 0, 0], 1.0, 0.0, [0, 0, 1], 0.1)
