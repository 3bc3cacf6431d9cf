"""Study kind thermal_fsi: the coupled heat scenes of coupled_scenes.py against their closed
forms, each over a resolution sweep. Cases `slab_r<j>`: conduction through a solid slab
between two fluid layers at rest (series resistance); `block_r<j>`: a block heated through
the fluid expands by its free thermal expansion."""

from pathlib import Path

import coupled_scenes

KIND = "thermal_fsi"
SCENES = {"slab": {"scene": coupled_scenes.slab_conduction_scene,
                   "errors": ["surface_temperature_error", "mid_slab_temperature_error"]},
          "block": {"scene": coupled_scenes.heated_block_scene,
                    "errors": ["expansion_error", "block_temperature_error"]}}
ERRORS = [error for scene in SCENES.values() for error in scene["errors"]]


def cases(study: dict) -> list[str]:
    return [f"{name}_r{j}" for name in SCENES for j in range(len(study[name]["cells_across"]))]


def parse(study: dict, case: str) -> tuple[str, int]:
    if case not in cases(study):
        raise ValueError(f"study {KIND}: no case '{case}' (cases: {', '.join(cases(study))})")
    name, resolution = case.rsplit("_r", 1)
    return name, study[name]["cells_across"][int(resolution)]


def parameters(study: dict, name: str) -> dict:
    return {key: value for key, value in study[name].items() if key != "cells_across"}


def cell_size(study: dict, case: str) -> float:
    name, cells = parse(study, case)
    extent = study[name]["height"] if name == "slab" else study[name]["width"]
    return extent / cells


def scene(study: dict, case: str) -> dict:
    name, cells = parse(study, case)
    return SCENES[name]["scene"](parameters(study, name), cells, study["coupling"])


def final_probes(solid_dir: Path) -> dict[str, dict]:
    lines = (Path(solid_dir) / "solid_probes.csv").read_text().splitlines()
    header = lines[0].split(",")
    return {values[1]: {key: float(value) for key, value in zip(header, values) if key != "probe"}
            for values in (line.split(",") for line in lines[1:])}


def case_metrics(scene_: dict, case_dir, metrics: dict, study: dict) -> dict:
    """Errors relative to the temperature drop (slab) or to the free expansion (block)."""
    name, _ = parse(study, metrics["case"])
    probes = final_probes(Path(metrics["solid_dir"]))
    values = parameters(study, name)
    drop = abs(values["hot_temperature"] - values["cold_temperature"])
    if name == "slab":
        reference = coupled_scenes.slab_conduction_reference(values)
        surface = max(abs(probes[p]["temperature"] - reference[f"{p}_temperature"])
                      for p in ("lower_surface", "upper_surface"))
        return {"scene": name, "reference": reference,
                "surface_temperature_error": surface / drop,
                "mid_slab_temperature_error":
                    abs(probes["mid_slab"]["temperature"] - reference["mid_slab_temperature"]) / drop,
                "temperatures": {p: probes[p]["temperature"] for p in probes}}
    reference = coupled_scenes.heated_block_reference(values)
    corner = probes["corner"]
    expansion = max(abs(corner[f"displacement_{axis}"] / reference["side_displacement"] - 1.0)
                    for axis in ("x", "y"))
    return {"scene": name, "reference": reference, "expansion_error": expansion,
            "block_temperature_error": abs(corner["temperature"] - values["hot_temperature"]) / drop,
            "corner_displacement": [corner["displacement_x"], corner["displacement_y"]]}
