"""Study kind immersed_body: a body immersed in a channel (registered in
workflow/rules/fluid.smk). The case specs of the sweep and, per case, the force history of the
body turned into drag and lift coefficients
    c_D = 2 F_x / (rho U^2 L),  c_L = 2 F_y / (rho U^2 L)   (F per unit depth in 2D),
steady values = their mean over the final `averaging_fraction` of the run.
"""

import math

import numpy as np

import fluid_case

BODY = "body"


def cases(study: dict) -> list[str]:
    return [f"r{index}" for index in range(len(study["sweep"]["cells_across_height"]))]


def resolution(study: dict, case: str) -> int:
    if not case.startswith("r") or not case[1:].isdigit():
        raise ValueError(f"case id '{case}' is not r<index>")
    return int(case[1:])


def cell_size(study: dict, case: str) -> float:
    return study["channel"]["height"] / study["sweep"]["cells_across_height"][resolution(study, case)]


def case_spec(study: dict, case: str) -> dict:
    channel, inflow, numerics, body = (study["channel"], study["inflow"], study["numerics"],
                                       study["body"])
    dim = channel["dim"]
    h = cell_size(study, case)
    cells_y = study["sweep"]["cells_across_height"][resolution(study, case)]
    cells_x = max(1, round(channel["length"] / h))
    if dim == 2:
        if "thickness_2d" not in channel:
            raise fluid_case.CaseSpecError("key 'channel.thickness_2d': required key is missing in 2D")
        depth, cells_z = channel["thickness_2d"], 1
    else:
        if "depth" not in channel:
            raise fluid_case.CaseSpecError("key 'channel.depth': required key is missing in 3D")
        depth, cells_z = channel["depth"], max(1, round(channel["depth"] / h))
    # The largest whole number of steps whose time step keeps the Courant number.
    steps = math.ceil(numerics["end_time"] * inflow["max_velocity"] / (numerics["courant"] * h))
    wall = {"kind": "wall"} if channel.get("side_walls", "no_slip") == "no_slip" else {"kind": "slip"}
    if inflow["profile"] == "parabolic":
        inlet = {"kind": "inlet", "profile": "parabolic", "max_velocity": inflow["max_velocity"]}
    else:
        inlet = {"kind": "inlet", "profile": "uniform", "velocity": [inflow["max_velocity"], 0.0, 0.0]}
    boundaries = {"xmin": inlet, "xmax": {"kind": "outlet", "pressure": 0.0},
                  "ymin": dict(wall), "ymax": dict(wall)}
    if dim == 3:
        boundaries.update({"zmin": dict(wall), "zmax": dict(wall)})
    shape = dict(body["shape"])
    if shape["kind"] == "circle":
        shape["mesh_size"] = body.get("mesh_size_ratio", 0.5) * h
    spec_body = {"name": BODY, "shape": shape, "penalty_factor": body.get("penalty_factor", 1.0)}
    if "motion" in body:
        spec_body["motion"] = body["motion"]
    return {
        "dim": dim,
        "mesh": {"generator": "blockMesh", "lower": [0.0, 0.0, 0.0],
                 "upper": [channel["length"], channel["height"], depth],
                 "cells": [cells_x, cells_y, cells_z]},
        "boundaries": boundaries,
        "fluid": {"nu": study["fluid"]["nu"], "rho": study["fluid"]["rho"]},
        "time": {"end_time": numerics["end_time"], "delta_t": numerics["end_time"] / steps,
                 "write_interval": steps},
        "numerics": {"tolerance": numerics["tolerance"],
                     "convection": numerics.get("convection", "linear"),
                     "n_outer_correctors": numerics.get("n_outer_correctors", 1)},
        "bodies": [spec_body],
    }


def coefficients(history: dict, spec: dict, study: dict) -> dict[str, np.ndarray]:
    """c_D and c_L over time from the force history: the force per unit depth (the 2D mesh's
    thickness, or the depth of a 3D channel that the body spans)."""
    references = study["references"]
    depth = spec["mesh"]["upper"][2] - spec["mesh"]["lower"][2]
    dynamic = 0.5 * study["fluid"]["rho"] * references["reference_velocity"] ** 2
    scale = dynamic * references["reference_length"] * depth
    return {"time": history["time"], "drag": history["force_x"] / scale,
            "lift": history["force_y"] / scale}


def case_metrics(spec: dict, case_dir, metrics: dict, study: dict) -> dict:
    history = fluid_case.read_force_history(case_dir, BODY)
    if not len(history["time"]):
        raise ValueError("the force history has no rows")
    coefficient = coefficients(history, spec, study)
    references = study["references"]
    time = coefficient["time"]
    window = time >= time[-1] * (1 - references["averaging_fraction"])
    drag = float(coefficient["drag"][window].mean())
    lift = float(coefficient["lift"][window].mean())
    # How steady the window is: the drift of c_D across it, relative.
    drift = float(abs(coefficient["drag"][window][-1] - coefficient["drag"][window][0]) / abs(drag))
    # The history for the report, thinned to at most ~400 points.
    stride = max(1, len(time) // 400)
    return {
        "h": cell_size(study, metrics["case"]),
        "drag_coefficient": drag,
        "lift_coefficient": lift,
        "drag_error": abs(drag - references["drag_coefficient"]) / abs(references["drag_coefficient"]),
        "lift_error": abs(lift - references["lift_coefficient"]),
        "drag_drift_in_window": drift,
        "max_constraint_violation": float(history["max_constraint_violation"][-1]),
        "coefficient_history": {key: values[::stride].tolist() for key, values in coefficient.items()},
    }
