"""fracture_flow without OpenFOAM: the study file expands to its cases, the wall profiles and
their mesh are what the geometry says (areas, orientation, apertures), the cubic-law
estimates and the case spec, the flux reader, and bad input named before any run."""

import copy
from pathlib import Path

import gmsh
import numpy as np
import pytest

import fracture_flow
import fracture_flow_geometry as geometry
import rough_surface
import studies

REPOSITORY = Path(__file__).resolve().parents[3]
SCHEMA_DIR = REPOSITORY / "workflow" / "schemas"


@pytest.fixture(scope="module")
def study(load_shipped_study):
    return load_shipped_study("fracture_flow")


def test_cases_and_their_parameters(study):
    cases = fracture_flow.cases(study)
    smooth = study["sweep"]["smooth"]
    assert len(cases) == len(smooth["apertures"]) * len(smooth["cells_across"]) + len(
        study["sweep"]["rough"]["mean_apertures"])
    parameters = fracture_flow.parse_case(study, "smooth_a1_r2")
    assert parameters["aperture"] == smooth["apertures"][1]
    assert parameters["cells"] == [smooth["cells_along"], smooth["cells_across"][2]]
    with pytest.raises(ValueError, match="no case 'smooth_a9_r0'"):
        fracture_flow.parse_case(study, "smooth_a9_r0")


def test_smooth_wall_surfaces_lie_on_cell_faces(study):
    """The smooth sweep's premise: Q ~ (w + h)^3 needs the surfaces on faces."""
    height = study["geometry"]["box"]["height"]
    for case in fracture_flow.cases(study):
        parameters = fracture_flow.parse_case(study, case)
        if parameters["walls"] != "smooth":
            continue
        h = height / parameters["cells"][1]
        _, y_low, y_up = fracture_flow.profiles(study, case)
        for surface in (y_low[0], y_up[0]):
            assert abs(surface / h - round(surface / h)) < 1e-9, case


def test_cubic_law_and_hydraulic_aperture():
    assert geometry.cubic_law_flow_rate(1e-3, 1e-3, -12.0) == pytest.approx(1e-6)
    # A gap alternating between a and 2a: <a^-3>^(-1/3) = (2 / (1 + 1/8))^(1/3) a.
    stats = geometry.aperture_statistics(np.zeros(4), np.array([1.0, 2.0, 1.0, 2.0]))
    assert stats.mean == 1.5 and stats.minimum == 1.0
    assert stats.hydraulic == pytest.approx((2 / (1 + 1 / 8)) ** (1 / 3))
    assert stats.hydraulic < stats.mean


def test_wall_mesh_covers_the_box_outside_the_gap(tmp_path, study):
    roughness = rough_surface.Roughness(0.8, 0.1e-3, 1e-3)
    length, height = 8e-3, 3e-3
    x, y_low, y_up = geometry.wall_profiles(length, 64, 1.2e-3, height / 2, roughness, 4)
    path = tmp_path / "walls.msh"
    geometry.write_wall_mesh(path, x, y_low, y_up, length, 0.0, height, length / 64, extension=0)
    gmsh.initialize(["-noenv"])
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(str(path))
        _, nodes = gmsh.model.mesh.getElementsByType(2)
        tags, coordinates, _ = gmsh.model.mesh.getNodes()
        groups = gmsh.model.getPhysicalGroups(2)
    finally:
        gmsh.finalize()
    assert groups == [(2, 1)]
    position = dict(zip(tags, np.asarray(coordinates).reshape(-1, 3)))
    corners = np.array([position[tag] for tag in nodes]).reshape(-1, 3, 3)
    e1, e2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    signed = 0.5 * (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    assert np.all(signed > 0)  # counter-clockwise: no inverted triangle
    # The polygons run over one period, from x[0] to x[0] + length (the profile repeated at
    # the end), and one mesh size beyond the box in y: their area is that strip less the
    # trapezoidal gap.
    closed_low, closed_up = np.append(y_low, y_low[0]), np.append(y_up, y_up[0])
    dx = length / 64
    gap = np.sum(0.5 * ((closed_up - closed_low)[1:] + (closed_up - closed_low)[:-1]) * dx)
    expected = length * (height + 2 * dx) - gap
    assert signed.sum() == pytest.approx(expected, rel=1e-9)


def test_closing_walls_are_an_error_naming_the_aperture():
    roughness = rough_surface.Roughness(0.5, 1e-3, 1e-3)
    with pytest.raises(ValueError, match="mean aperture 0.001: the walls touch"):
        geometry.wall_profiles(8e-3, 64, 1e-3, 0.0, roughness, 0)


def test_spec_time_control_and_body(study):
    spec = fracture_flow.spec(study, "rough_a0", "results/x/walls/rough_a0.msh")
    assert spec["bodies"][0]["shape"] == {"kind": "file", "path": "results/x/walls/rough_a0.msh",
                                          "physical_group": 1}
    assert spec["drive"]["acceleration"][0] == pytest.approx(12.0 / 1000.0)
    h = study["geometry"]["box"]["height"] / study["sweep"]["rough"]["cells_across"]
    nu = study["fluid"]["nu"]
    timing = spec["time"]
    assert nu * timing["delta_t"] / h**2 <= study["sweep"]["rough"]["max_diffusion_number"] * (1 + 1e-12)
    steps = timing["end_time"] / timing["delta_t"]
    assert steps == pytest.approx(round(steps)) and timing["write_interval"] == round(steps)
    import fluid_case
    fluid_case.normalise_spec(spec)  # the driver accepts it


def test_patch_flux_reads_the_cyclic_face_values(tmp_path):
    phi = tmp_path / "phi"
    phi.write_text("boundaryField\n{\n    xmax\n    {\n        type            cyclic;\n"
                   "        value           nonuniform List<scalar> \n3\n(\n1e-3\n2e-3\n-5e-4\n)\n;\n    }\n}\n")
    assert fracture_flow.patch_flux(phi, "xmax") == pytest.approx(2.5e-3)
    with pytest.raises(ValueError, match="no face values of patch xmin"):
        fracture_flow.patch_flux(phi, "xmin")


def test_bad_study_values_are_named(study):
    bad = copy.deepcopy(study)
    bad["sweep"]["rough"]["roughness"]["hurst"] = 1.5
    with pytest.raises(studies.SchemaError, match="sweep.rough.roughness.hurst"):
        studies.validate_study(bad, SCHEMA_DIR, "fracture_flow.yaml")
    bad = copy.deepcopy(study)
    bad["driving"]["pressure_gradient"] = 3.0
    with pytest.raises(studies.SchemaError, match="driving.pressure_gradient"):
        studies.validate_study(bad, SCHEMA_DIR, "fracture_flow.yaml")
