"""The coupled study kinds without running the programs: cases and scenes from the shipped
study files, the stability map's verdicts and findings, the Couette layer's report."""

import copy

import pytest

import coupled_scenes
import elastic_layer_couette
import fluid_case
import fsi_stability_map
import fsi_stability_map_report
import thermal_fsi


@pytest.fixture(scope="module")
def layer_study(load_shipped_study):
    return load_shipped_study("elastic_layer_couette")


@pytest.fixture(scope="module")
def map_study(load_shipped_study):
    return load_shipped_study("fsi_stability_map")


def test_every_layer_case_is_a_valid_scene_with_the_surface_on_a_cell_face(layer_study):
    for case in elastic_layer_couette.cases(layer_study):
        scene = elastic_layer_couette.scene(layer_study, case)
        fluid_case.normalise_spec({**scene["fluid"], "solver": "fictitiousDomainFoam", "coupled_solid": {}})
        h = elastic_layer_couette.cell_size(layer_study, case)
        thickness = layer_study["geometry"]["layer_thickness"]
        assert abs(thickness / h - round(thickness / h)) < 1e-9
        mesh = scene["solid"]["Mesh"]
        assert mesh["Lower corner"][0] > 0 and mesh["Upper corner"][0] < layer_study["geometry"]["length"]


def test_a_layer_lighter_than_the_fluid_is_refused_naming_the_key(layer_study):
    study = copy.deepcopy(layer_study)
    study["solid"]["density"] = 500.0
    with pytest.raises(ValueError, match="solid.density"):
        elastic_layer_couette.scene(study, "r0")


def test_the_closed_form_of_the_layer():
    reference = coupled_scenes.couette_layer_reference(
        {"height": 1.0, "layer_thickness": 0.5, "wall_velocity": 2.0, "fluid": {"rho": 1.0, "nu": 0.25},
         "solid": {"youngs_modulus": 2.6, "poisson_ratio": 0.3}})
    assert reference["shear_stress"] == pytest.approx(1.0)
    assert reference["surface_displacement"] == pytest.approx(0.5)
    assert reference["mid_height_displacement"] == pytest.approx(0.25)


def test_the_map_has_every_density_modulus_and_scheme_once(map_study):
    cases = fsi_stability_map.cases(map_study)
    sweep = map_study["sweep"]
    assert len(set(cases)) == len(sweep["density_ratios"]) * len(sweep["youngs_moduli"]) * len(sweep["schemes"])
    point = fsi_stability_map.point(map_study, "d0_e5_iqn-ils")
    assert point["density_ratio"] == sweep["density_ratios"][0] and point["scheme"] == "iqn-ils"
    scene = fsi_stability_map.scene(map_study, "d0_e0_constant")
    # A flap lighter than the fluid carries a negative excess density.
    assert scene["solid"]["Materials"]["solid"]["Density"] < 0
    assert scene["coupling"]["acceleration"]["scheme"] == "constant"


@pytest.mark.parametrize("metrics, verdict", [
    ({"stable": True, "reason": ""}, "converged"),
    ({"stable": False, "reason": "solid: coupling diverged at step 3 (t = 0.03): residual grew"}, "diverged"),
    ({"stable": False, "reason": "solid: coupling maximum_iterations at step 1 (t = 0.01): not converged"},
     "maximum_iterations"),
    ({"stable": False, "reason": "solid: solid failed at step 1, iteration 2: Newton did not converge"},
     "solid_failed"),
    ({"stable": False, "reason": "fluid: FOAM FATAL ERROR: the body leaves", "fluid": {"stable": False}},
     "fluid_failed"),
    ({"stable": False, "reason": "driver failed: OSError"}, "failed"),
])
def test_each_case_gets_the_verdict_of_what_stopped_it(metrics, verdict):
    assert fsi_stability_map.verdict(metrics) == verdict


def test_the_findings_name_where_constant_relaxation_fails_and_what_iqn_ils_does(map_study):
    entries = []
    for case in fsi_stability_map.cases(map_study):
        where = fsi_stability_map.point(map_study, case)
        light = where["density_ratio"] < 1
        converged = not (light and where["scheme"] == "constant")
        entries.append({**where, "case": case, "verdict": "converged" if converged else "diverged",
                        "iterations_per_step": 3.0, "steps_completed": 1, "steps": 30, "wall_seconds": 1.0})
    found = fsi_stability_map_report.findings(entries, map_study)
    light_points = sum(1 for r in map_study["sweep"]["density_ratios"] if r < 1) * len(map_study["sweep"]["youngs_moduli"])
    assert len(found["constant_fails"]) == light_points
    assert len(found["iqn_ils_holds_there"]) == light_points
    assert found["iqn_ils_fails_where_constant_converges"] == []
    assert found["verdicts"]["constant"]["diverged"] == light_points


def test_thermal_cases_name_their_scene_and_resolution(load_shipped_study):
    study = load_shipped_study("thermal_fsi")
    cases = thermal_fsi.cases(study)
    assert cases == [f"slab_r{j}" for j in range(len(study["slab"]["cells_across"]))] + \
        [f"block_r{j}" for j in range(len(study["block"]["cells_across"]))]
    for case in cases:
        scene = thermal_fsi.scene(study, case)
        fluid_case.normalise_spec({**scene["fluid"], "solver": "fictitiousDomainFoam",
                                   "coupled_solid": {"heat": True}})
        assert scene["coupling"]["exchange_heat"] is True
    slab = thermal_fsi.scene(study, "slab_r0")["solid"]["Materials"]["solid"]
    # The excess conductivity over the fluid's.
    assert slab["Thermal conductivity"] == study["slab"]["solid"]["k"] - study["slab"]["fluid"]["k"]
    with pytest.raises(ValueError, match="no case 'slab_r9'"):
        thermal_fsi.scene(study, "slab_r9")


def test_the_series_resistance_and_the_free_expansion():
    reference = coupled_scenes.slab_conduction_reference(
        {"height": 3.0, "below": 1.0, "slab": 1.0, "hot_temperature": 4.0, "cold_temperature": 0.0,
         "fluid": {"k": 1.0}, "solid": {"k": 2.0}})
    assert reference["heat_flux"] == pytest.approx(1.6)
    assert reference["lower_surface_temperature"] == pytest.approx(2.4)
    assert reference["upper_surface_temperature"] == pytest.approx(1.6)
    expansion = coupled_scenes.heated_block_reference(
        {"side": 2.0, "hot_temperature": 10.0, "cold_temperature": 0.0,
         "solid": {"poisson_ratio": 0.25, "thermal_expansion": 1e-3}})
    assert expansion["side_displacement"] == pytest.approx(0.025)
