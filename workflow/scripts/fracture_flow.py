"""The fracture_flow study: pressure-driven flow between two immersed walls
in a 2D box periodic along the flow (x), driven by the uniform body force
G = -dp/dx / rho, with Debian's pimpleFoam and the fictitiousDomainSource.

Cases (ids):
  smooth_a<i>_r<j>  flat parallel walls, aperture sweep.smooth.apertures[i],
                    sweep.smooth.cells_across[j] cells across the box (a few
                    cells along x suffice: the flow is parallel);
  rough_a<i>        self-affine walls (rough_surface, seeds `seed`, `seed + 1`)
                    at mean aperture sweep.rough.mean_apertures[i], on a
                    box of sweep.rough.cells_across x sweep.rough.cells_along.
Both walls are one body, physical group 1 of results/<study>/walls/<case>.msh
(written by fracture_flow_walls.py from the same functions as here).

The analysis (case_metrics, called by the fluid case driver) integrates u_x
over the box: Q / W = mean(u_x) * box height, and compares it with the cubic
law of the nominal (smooth) or of the mean and the hydraulic aperture
(rough). It also writes channeling.npz next to the case: the cell velocity
magnitude on the box grid (the local flux per area, the channeling map) and
the flow rate through every column of cells (constant along x at steady
state: its spread is a conservation check).
"""

import re
from pathlib import Path

import numpy as np

import fracture_flow_geometry as geometry
import rough_surface

KIND = "fracture_flow"


def cases(study: dict) -> list[str]:
    sweep = study["sweep"]
    smooth = [
        f"smooth_a{i}_r{j}"
        for i in range(len(sweep["smooth"]["apertures"]))
        for j in range(len(sweep["smooth"]["cells_across"]))
    ]
    rough = [f"rough_a{i}" for i in range(len(sweep["rough"]["mean_apertures"]))]
    return smooth + rough


def parse_case(study: dict, case: str) -> dict:
    """The parameters of one case id; an id the study does not declare is an error."""
    if case not in cases(study):
        raise ValueError(f"study {KIND}: no case '{case}' (cases: {', '.join(cases(study))})")
    box = study["geometry"]["box"]
    sweep = study["sweep"]
    if case.startswith("smooth_"):
        aperture_index, resolution_index = (int(part[1:]) for part in case.split("_")[1:])
        cells_across = sweep["smooth"]["cells_across"][resolution_index]
        return {
            "case": case, "walls": "smooth", "aperture_index": aperture_index,
            "resolution_index": resolution_index,
            "aperture": sweep["smooth"]["apertures"][aperture_index],
            "cells": [sweep["smooth"]["cells_along"], cells_across],
            "length": sweep["smooth"]["cells_along"] * box["height"] / cells_across,
        }
    aperture_index = int(case.split("_a")[1])
    rough = sweep["rough"]
    return {
        "case": case, "walls": "rough", "aperture_index": aperture_index,
        "aperture": rough["mean_apertures"][aperture_index],
        "cells": [rough["cells_along"], rough["cells_across"]],
        "length": box["length"],
    }


def roughness_of(study: dict) -> rough_surface.Roughness:
    rough = study["sweep"]["rough"]["roughness"]
    return rough_surface.Roughness(rough["hurst"], rough["rms"], rough["correlation_length"])


def profiles(study: dict, case: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    parameters = parse_case(study, case)
    box = study["geometry"]["box"]
    if parameters["walls"] == "smooth":
        return geometry.wall_profiles(parameters["length"], 8, parameters["aperture"], box["height"] / 2, None, 0)
    rough = study["sweep"]["rough"]
    return geometry.wall_profiles(
        parameters["length"], rough["profile_points"], parameters["aperture"], box["height"] / 2,
        roughness_of(study), rough["seed"],
    )


def walls_mesh(study_name: str, case: str) -> str:
    return f"results/{study_name}/walls/{case}.msh"


def write_walls(study: dict, case: str, path: str | Path) -> dict:
    """The wall body of a case as a gmsh file; returns its aperture statistics."""
    parameters = parse_case(study, case)
    x, y_low, y_up = profiles(study, case)
    box = study["geometry"]["box"]
    cell = box["height"] / parameters["cells"][1]
    mesh_size = min(parameters["length"] / x.size, cell) if parameters["walls"] == "rough" else cell
    geometry.write_wall_mesh(path, x, y_low, y_up, parameters["length"], 0.0, box["height"], mesh_size)
    return geometry.aperture_statistics(y_low, y_up).__dict__


def driving_acceleration(study: dict) -> float:
    fluid = study["fluid"]
    return -study["driving"]["pressure_gradient"] / fluid["rho"]


def time_control(study: dict, case: str) -> dict:
    """Time step and end time of a case: the run lasts end_time_viscous viscous times
    a_max^2 / nu of its widest local gap (implicit Euler then damps the slowest mode of the
    start-up to exp(-pi^2 end_time_viscous)); the step is delta_t_viscous of that time, and,
    for rough walls, at most max_diffusion_number h^2 / nu: with cells cut by the walls the
    run becomes unstable at large nu dt / h^2 (measured: unstable at 46, stable at 9)."""
    parameters = parse_case(study, case)
    _, y_low, y_up = profiles(study, case)
    nu, timing = study["fluid"]["nu"], study["time"]
    viscous_time = float(np.max(y_up - y_low)) ** 2 / nu
    end_time = timing["end_time_viscous"] * viscous_time
    delta_t = timing["delta_t_viscous"] * viscous_time
    if parameters["walls"] == "rough":
        cell = study["geometry"]["box"]["height"] / parameters["cells"][1]
        delta_t = min(delta_t, study["sweep"]["rough"]["max_diffusion_number"] * cell**2 / nu)
    steps = int(np.ceil(end_time / delta_t - 1e-9))
    return {"end_time": steps * (end_time / steps), "delta_t": end_time / steps, "write_interval": steps}


def spec(study: dict, case: str, walls_path: str | Path) -> dict:
    """The fluid case driver's spec of one case."""
    parameters = parse_case(study, case)
    box, fluid = study["geometry"]["box"], study["fluid"]
    return {
        "dim": 2,
        "mesh": {
            "generator": "blockMesh",
            "lower": [0.0, 0.0, 0.0],
            "upper": [parameters["length"], box["height"], box["thickness_2d"]],
            "cells": parameters["cells"] + [1],
        },
        "boundaries": {
            "xmin": {"kind": "cyclic"}, "xmax": {"kind": "cyclic"},
            "ymin": {"kind": "wall"}, "ymax": {"kind": "wall"},
        },
        "fluid": {"nu": fluid["nu"], "rho": fluid["rho"]},
        "drive": {"acceleration": [driving_acceleration(study), 0.0, 0.0]},
        "time": time_control(study, case),
        "solver": "pimpleFoam",
        "bodies": [{
            "name": "walls",
            "shape": {"kind": "file", "path": str(walls_path), "physical_group": 1},
        }],
    }


def _box_grid(spec_: dict, values: np.ndarray) -> np.ndarray:
    """Cell values of a blockMesh box as (ny, nx): blockMesh numbers x fastest."""
    nx, ny = spec_["mesh"]["cells"][:2]
    return values.reshape(ny, nx)


def patch_flux(phi_path: Path, patch: str) -> float:
    """The volumetric flux through one patch: the sum of its face values of
    the ASCII surfaceScalarField phi (a cyclic patch's `value` list)."""
    text = Path(phi_path).read_text()
    match = re.search(
        rf"^\s*{re.escape(patch)}\s*\{{[^{{}}]*?value\s+(nonuniform\s+List<scalar>\s*\d+\s*\(([^()]*)\)|uniform\s+(\S+);)",
        text, flags=re.MULTILINE)
    if not match:
        raise ValueError(f"{phi_path}: no face values of patch {patch}")
    if match.group(2) is not None:
        return float(np.sum(np.array(match.group(2).split(), dtype=float)))
    raise ValueError(f"{phi_path}: patch {patch} has a uniform flux, not one value per face")


def column_flow_rates(spec_: dict, velocity: np.ndarray) -> np.ndarray:
    """Q / W per column of cells from the cell velocities (sum of u_x dy)."""
    lower, upper = np.array(spec_["mesh"]["lower"]), np.array(spec_["mesh"]["upper"])
    ny = spec_["mesh"]["cells"][1]
    return _box_grid(spec_, velocity[:, 0]).sum(axis=0) * (upper[1] - lower[1]) / ny


def case_metrics(spec_: dict, case_dir: Path, metrics: dict, study: dict) -> dict:
    """Flow rate against the cubic law; writes channeling.npz beside the case."""
    import fluid_case  # the driver; imported here so the geometry functions need no OpenFOAM

    case = Path(case_dir).parent.name
    parameters = parse_case(study, case)
    latest = fluid_case.latest_time_dir(case_dir)
    velocity = fluid_case.read_internal_field(latest / "U")
    # The flux through the periodic section is what the finite volumes conserve; the cell
    # velocities of the cut cells carry the penalty's residual, so their column sums vary.
    thickness = spec_["mesh"]["upper"][2] - spec_["mesh"]["lower"][2]
    flow_rate = patch_flux(latest / "phi", "xmax") / thickness
    columns = column_flow_rates(spec_, velocity)
    mu = study["fluid"]["nu"] * study["fluid"]["rho"]
    gradient = study["driving"]["pressure_gradient"]
    _, y_low, y_up = profiles(study, case)
    # pimpleFoam does not stop a diverging run: a speed far beyond the Poiseuille centreline
    # speed of the widest local gap is one.
    speed_limit = 10 * float(np.max(y_up - y_low)) ** 2 * -gradient / (8 * mu)
    if not np.all(np.isfinite(velocity)) or np.abs(velocity).max() > speed_limit:
        raise ValueError(f"unstable: |u| = {np.abs(velocity).max():.3g} m/s exceeds {speed_limit:.3g} m/s "
                         f"(10 times the centreline speed of the widest gap)")
    apertures = geometry.aperture_statistics(y_low, y_up)
    cell = study["geometry"]["box"]["height"] / parameters["cells"][1]
    channeling = Path(case_dir).parent / "channeling.npz"
    np.savez_compressed(
        channeling,
        speed=_box_grid(spec_, np.linalg.norm(velocity[:, :2], axis=1)),
        column_flow_rate=columns, length=parameters["length"],
        height=study["geometry"]["box"]["height"], y_low=y_low, y_up=y_up,
    )
    result = {
        "parameters": parameters,
        "cell_size": cell,
        "flow_rate": flow_rate,
        "column_flow_rate_spread": float(np.ptp(columns) / abs(flow_rate)),
        "inlet_outlet_flux_mismatch": abs(patch_flux(latest / "phi", "xmin") + patch_flux(latest / "phi", "xmax")) / thickness / abs(flow_rate),
        "apertures": apertures.__dict__,
        "effective_aperture": float(np.cbrt(12 * mu * flow_rate / -gradient)),
        "channeling_map": str(channeling),
    }
    if parameters["walls"] == "smooth":
        reference = geometry.cubic_law_flow_rate(parameters["aperture"], mu, gradient)
        result.update({
            "cubic_law_flow_rate": reference,
            "relative_error": abs(flow_rate - reference) / reference,
            "aperture_offset_cells": (result["effective_aperture"] - parameters["aperture"]) / cell,
        })
    else:
        mean_law = geometry.cubic_law_flow_rate(apertures.mean, mu, gradient)
        hydraulic_law = geometry.cubic_law_flow_rate(apertures.hydraulic, mu, gradient)
        result.update({
            "cubic_law_flow_rate": hydraulic_law,
            "cubic_law_flow_rate_mean_aperture": mean_law,
            "flow_rate_over_hydraulic_cubic_law": flow_rate / hydraulic_law,
            "flow_rate_over_mean_cubic_law": flow_rate / mean_law,
            "relative_error": abs(flow_rate - hydraulic_law) / hydraulic_law,
            "minimum_aperture_cells": apertures.minimum / cell,
        })
    return result
