"""Study kind poiseuille_immersed: the case specs of the sweep and the measurements of one
case against plane Poiseuille flow (registered in workflow/rules/fluid.smk).

Between walls at y_low and y_high = y_low + H, periodic in x and driven by the body force G,
the steady profile and the flow rate per unit depth are
    u(y) = G / (2 nu) (y - y_low) (y_high - y),    Q = G H^3 / (12 nu).
"""

import numpy as np

import fluid_case

# immersed: slab surfaces on cell faces; immersed_centred: slab surfaces through cell centres
# (the mesh shifted by h/2, one more cell), where the covered-cell constraint puts the walls
# exactly at the surfaces; body_fitted: plain pimpleFoam on a mesh of the gap.
METHODS = ("immersed", "immersed_centred", "body_fitted")


def cases(study: dict) -> list[str]:
    sweep = study["sweep"]
    return [f"{method}_r{index}" for method in sweep["methods"]
            for index in range(len(sweep["cells_across_gap"]))]


def parse_case(case: str) -> tuple[str, int]:
    method, _, index = case.rpartition("_r")
    if method not in METHODS or not index.isdigit():
        raise ValueError(f"case id '{case}' is not <method>_r<index> with method in {METHODS}")
    return method, int(index)


def slab_cells(study: dict, cells_across_gap: int) -> int:
    """Cells across one slab; the slab surfaces must lie on cell faces."""
    geometry = study["geometry"]
    ratio = geometry["slab_thickness"] / (geometry["gap"] / cells_across_gap)
    if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
        raise fluid_case.CaseSpecError(
            f"key 'geometry.slab_thickness': {geometry['slab_thickness']} is not a whole number of "
            f"cells of h = gap / {cells_across_gap} (key 'sweep.cells_across_gap')")
    return round(ratio)


def wall_positions(study: dict, method: str) -> tuple[float, float]:
    low = 0.0 if method == "body_fitted" else study["geometry"]["slab_thickness"]
    return low, low + study["geometry"]["gap"]


def case_spec(study: dict, case: str) -> dict:
    method, index = parse_case(case)
    geometry, numerics = study["geometry"], study["numerics"]
    cells_across_gap = study["sweep"]["cells_across_gap"][index]
    length, gap = geometry["length"], geometry["gap"]
    cells_y = cells_across_gap
    height = gap
    bottom = 0.0
    bodies = []
    if method != "body_fitted":
        slab = slab_cells(study, cells_across_gap)
        cells_y += 2 * slab
        height += 2 * geometry["slab_thickness"]
        if method == "immersed_centred":
            h = gap / cells_across_gap
            bottom, height, cells_y = -h / 2, height + h / 2, cells_y + 1
        low, high = wall_positions(study, method)
        # Longer than the periodic mesh in x, so the slabs cover every column.
        x0, x1 = -0.5 * length, 1.5 * length
        bodies.append({
            "name": "walls",
            "shape": {"kind": "rectangles", "boxes": [[x0, bottom, x1, low], [x0, high, x1, height]],
                      "mesh_size": geometry["slab_thickness"] / 2},
            "penalty_factor": numerics.get("penalty_factor", 1.0),
        })
    return {
        "dim": 2,
        "mesh": {"generator": "blockMesh", "lower": [0.0, bottom, 0.0],
                 "upper": [length, height, geometry["thickness_2d"]],
                 "cells": [numerics["cells_along"], cells_y, 1]},
        "boundaries": {"xmin": {"kind": "cyclic"}, "xmax": {"kind": "cyclic"},
                       "ymin": {"kind": "wall"}, "ymax": {"kind": "wall"}},
        "fluid": {"nu": study["fluid"]["nu"]},
        "drive": {"acceleration": [study["drive"]["acceleration"], 0.0, 0.0]},
        "time": {"end_time": numerics["end_time"], "delta_t": numerics["delta_t"]},
        "numerics": {"tolerance": numerics["tolerance"], "pressure_solver": "PCG"},
        "bodies": bodies,
    }


def analytic_profile(y: np.ndarray, low: float, high: float, acceleration: float, nu: float):
    return np.where((y > low) & (y < high), acceleration / (2 * nu) * (y - low) * (high - y), 0.0)


def effective_gap(y: np.ndarray, u: np.ndarray) -> float:
    """Distance between the roots of the parabola fitted to the profile: the width of the
    channel the fluid sees."""
    a, b, c = np.polyfit(y, u, 2)
    return float(np.sqrt(b * b - 4 * a * c) / abs(a))


def case_metrics(spec: dict, case_dir, metrics: dict, study: dict) -> dict:
    """Profile and flow-rate errors of the steady solution against the analytic one."""
    method, index = parse_case(metrics["case"])
    cells_across_gap = study["sweep"]["cells_across_gap"][index]
    gap, nu = study["geometry"]["gap"], study["fluid"]["nu"]
    acceleration = study["drive"]["acceleration"]
    h = gap / cells_across_gap
    low, high = wall_positions(study, method)

    centres = fluid_case.read_cell_centres(case_dir)
    velocity = fluid_case.read_internal_field(
        fluid_case.latest_time_dir(case_dir) / "U", len(centres))
    y = centres[:, 1]
    in_gap = (y > low) & (y < high)
    exact = analytic_profile(y, low, high, acceleration, nu)
    centreline = acceleration * gap**2 / (8 * nu)
    difference = velocity[in_gap, 0] - exact[in_gap]
    # Per unit depth: the cells of one column times h, averaged over the columns.
    columns = spec["mesh"]["cells"][0]
    flow_rate = float(velocity[in_gap, 0].sum() * h / columns)
    exact_flow_rate = acceleration * gap**3 / (12 * nu)
    width = effective_gap(y[in_gap], velocity[in_gap, 0])
    result = {
        "method": method,
        "cells_across_gap": cells_across_gap,
        "h": h,
        "profile_error": float(np.abs(difference).max() / centreline),
        "profile_l2_error": float(np.sqrt(np.mean(difference**2)) / centreline),
        "flow_rate": flow_rate,
        "exact_flow_rate": exact_flow_rate,
        "flow_rate_error": abs(flow_rate - exact_flow_rate) / exact_flow_rate,
        "effective_gap": width,
        # Where the fluid sees each wall, in cells from the true wall (0.5 for the immersed
        # walls: the centre of the outermost covered cell).
        "wall_offset_cells": (width - gap) / 2 / h,
        "max_cross_flow": float(np.abs(velocity[:, 1]).max() / centreline),
    }
    # One column of the profile, for the report's plot.
    column = np.isclose(centres[:, 0], centres[:, 0].min())
    order = np.argsort(y[column])
    result["profile"] = {"y": y[column][order].tolist(), "u": velocity[column, 0][order].tolist(),
                         "wall_low": low, "wall_high": high}
    if method != "body_fitted":
        covered = ~in_gap
        result["max_covered_velocity"] = float(np.abs(velocity[covered]).max() / centreline)
    return result
