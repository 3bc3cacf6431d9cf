"""The taylor_couette study: an immersed cylinder (radius R1) turning at Omega inside a fixed
immersed outer wall (an annulus body from R2 out past the corners of the box), in a square 2D
box, with Debian's pimpleFoam and the fictitiousDomainSource; cases r<j> are the resolutions
sweep.cells_across[j].

The analysis (case_metrics) compares, in the fluid cells of the gap (chi = 0 for both bodies,
R1 < r < R2), the azimuthal velocity with u_theta = A r + B / r (relative L2 and max norms,
scaled by Omega R1), and the cylinder's torque per unit length at the end time, averaged over
the last `torque_average_fraction` of the run, with 4 pi mu R1^2 R2^2 Omega / (R2^2 - R1^2)
(taylor_couette_analytic).
"""

from pathlib import Path

import numpy as np

import taylor_couette_analytic as analytic

KIND = "taylor_couette"


def cases(study: dict) -> list[str]:
    return [f"r{j}" for j in range(len(study["sweep"]["cells_across"]))]


def resolution(study: dict, case: str) -> int:
    if case not in cases(study):
        raise ValueError(f"study {KIND}: no case '{case}' (cases: {', '.join(cases(study))})")
    return study["sweep"]["cells_across"][int(case[1:])]


def cell_size(study: dict, case: str) -> float:
    return study["geometry"]["box_width"] / resolution(study, case)


def centre(study: dict) -> list[float]:
    half = study["geometry"]["box_width"] / 2
    return [half, half]


def time_control(study: dict, case: str) -> dict:
    """end_time_viscous and delta_t_viscous in units of (R2 - R1)^2 / nu; the step at most
    max_diffusion_number h^2 / nu (cells cut by the turning cylinder)."""
    geometry, nu, timing = study["geometry"], study["fluid"]["nu"], study["time"]
    viscous_time = (geometry["outer_radius"] - geometry["inner_radius"]) ** 2 / nu
    end_time = timing["end_time_viscous"] * viscous_time
    delta_t = min(timing["delta_t_viscous"] * viscous_time,
                  timing["max_diffusion_number"] * cell_size(study, case) ** 2 / nu)
    steps = int(np.ceil(end_time / delta_t - 1e-9))
    return {"end_time": end_time, "delta_t": end_time / steps, "write_interval": steps}


def spec(study: dict, case: str) -> dict:
    geometry, fluid = study["geometry"], study["fluid"]
    n, h, c = resolution(study, case), cell_size(study, case), centre(study)
    width = geometry["box_width"]
    # The annulus reaches past the box's corners, so the outer wall is all of the box
    # outside R2.
    outer_extent = 0.75 * np.sqrt(2) * width
    return {
        "dim": 2,
        "mesh": {"generator": "blockMesh", "lower": [0.0, 0.0, 0.0],
                 "upper": [width, width, geometry["thickness_2d"]], "cells": [n, n, 1]},
        "boundaries": {name: {"kind": "wall"} for name in ("xmin", "xmax", "ymin", "ymax")},
        "fluid": {"nu": fluid["nu"], "rho": fluid["rho"]},
        "time": time_control(study, case),
        "solver": "pimpleFoam",
        "bodies": [
            {"name": "cylinder",
             "shape": {"kind": "circle", "centre": c, "radius": geometry["inner_radius"],
                       "mesh_size": study["numerics"]["body_mesh_size_cells"] * h},
             "motion": {"angular_velocity": [0.0, 0.0, study["motion"]["angular_velocity"]],
                        "rotation_centre": c + [0.0]}},
            {"name": "outer_wall",
             "shape": {"kind": "annulus", "centre": c, "inner_radius": geometry["outer_radius"],
                       "outer_radius": float(outer_extent), "mesh_size": h}},
        ],
    }


def profile_errors(points: np.ndarray, velocity: np.ndarray, free: np.ndarray, study: dict) -> dict:
    """Errors of u_theta in the free cells of the gap, relative to Omega R1."""
    geometry, omega = study["geometry"], study["motion"]["angular_velocity"]
    r1, r2 = geometry["inner_radius"], geometry["outer_radius"]
    r, u_r, u_theta = analytic.polar_components(points, velocity, centre(study))
    gap = free & (r > r1) & (r < r2)
    if not gap.any():
        raise ValueError("no fluid cell between the cylinders")
    expected = analytic.azimuthal_velocity(r[gap], r1, r2, omega)
    scale = abs(omega) * r1
    difference = u_theta[gap] - expected
    bins = np.linspace(r1, r2, 21)
    index = np.digitize(r[gap], bins) - 1
    filled = [b for b in range(20) if np.any(index == b)]
    return {
        "profile_radii": [float(np.mean(r[gap][index == b])) for b in filled],
        "profile_u_theta": [float(np.mean(u_theta[gap][index == b])) for b in filled],
        "profile_l2_error": float(np.sqrt(np.mean(difference**2)) / scale),
        "profile_max_error": float(np.abs(difference).max() / scale),
        "radial_velocity_max": float(np.abs(u_r[gap]).max() / scale),
        "gap_cells": int(gap.sum()),
    }


def mean_torque(history: dict, fraction: float, thickness: float) -> float:
    """torque_z per unit length averaged over the last `fraction` of the history."""
    time, torque = history["time"], history["torque_z"]
    window = time >= time[-1] - fraction * (time[-1] - time[0])
    return float(np.mean(torque[window]) / thickness)


def case_metrics(spec_: dict, case_dir: Path, metrics: dict, study: dict) -> dict:
    import fluid_case

    case = Path(case_dir).parent.name
    latest = fluid_case.latest_time_dir(case_dir)
    velocity = fluid_case.read_internal_field(latest / "U")
    points = fluid_case.read_cell_centres(case_dir)
    cells = len(points)
    free = np.ones(cells, dtype=bool)
    for body in ("cylinder", "outer_wall"):
        free &= fluid_case.read_internal_field(latest / f"{body}:chi", cells) == 0
    omega = study["motion"]["angular_velocity"]
    limit = 10 * abs(omega) * study["geometry"]["inner_radius"]
    if not np.all(np.isfinite(velocity)) or np.abs(velocity).max() > limit:
        raise ValueError(f"unstable: |u| = {np.abs(velocity).max():.3g} m/s exceeds {limit:.3g} m/s "
                         "(10 times the rim speed)")
    geometry, fluid = study["geometry"], study["fluid"]
    thickness = spec_["mesh"]["upper"][2] - spec_["mesh"]["lower"][2]
    history = fluid_case.read_force_history(case_dir, "cylinder")
    torque = mean_torque(history, study["numerics"]["torque_average_fraction"], thickness)
    expected = analytic.torque_magnitude_per_length(
        fluid["nu"] * fluid["rho"], geometry["inner_radius"], geometry["outer_radius"], omega)
    return {
        "cell_size": cell_size(study, case),
        **profile_errors(points, velocity, free, study),
        "torque_per_length": torque,
        "analytic_torque_per_length": -np.sign(omega) * expected,
        "torque_relative_error": abs(abs(torque) - expected) / expected,
        "torque_opposes_rotation": bool(torque * omega < 0),
        "max_constraint_violation": float(history["max_constraint_violation"][-1]),
    }
