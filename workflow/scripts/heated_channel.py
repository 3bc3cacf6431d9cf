"""The heated_channel study: laminar flow between two immersed walls (slabs) held at T_w over
a length L, with the gap H between them; the project's fictitiousDomainFoam with the
temperature equation, the fictitiousDomainSource (u = 0 in the walls) and the
fictitiousDomainTemperatureSource (T = T_w in the walls). The fluid enters the 2D box at T_in
with a parabolic profile across the whole box, `upstream_gaps` gaps before the walls begin
(so the inlet patch need not know the walls), and all of it flows through the gap, whose mean
velocity u_m sets the Peclet number. The box walls are adiabatic.

Cases:
  nu_r<j>   the developed Nusselt number at Pe = sweep.nusselt.peclet, at the resolutions
            sweep.nusselt.cells_across_gap[j] (observed order);
  pe_<i>    the transition from diffusive to convective transfer: Pe = sweep.peclet.values[i]
            at sweep.peclet.cells_across_gap.

The analysis (case_metrics) computes the bulk (mixing-cup) temperature of every column of
cells, fits the decay rate lambda of T_w - T_b over the developed part of the channel and
reports it as the decay Nusselt number Nu = lambda u_m H^2 / alpha (7.5407 for Pe -> oo; see
heated_channel_analytic, which also gives its value at finite Pe with axial conduction), the
outlet effectiveness (T_b,out - T_in) / (T_w - T_in) and the heat taken up per unit depth,
rho c Q (T_b,out - T_in).
"""

from pathlib import Path

import numpy as np

import heated_channel_analytic as analytic

KIND = "heated_channel"


def cases(study: dict) -> list[str]:
    sweep = study["sweep"]
    return ([f"nu_r{j}" for j in range(len(sweep["nusselt"]["cells_across_gap"]))]
            + [f"pe_{i}" for i in range(len(sweep["peclet"]["values"]))])


def parse_case(study: dict, case: str) -> dict:
    if case not in cases(study):
        raise ValueError(f"study {KIND}: no case '{case}' (cases: {', '.join(cases(study))})")
    sweep = study["sweep"]
    if case.startswith("nu_r"):
        return {"case": case, "series": "nusselt", "peclet": sweep["nusselt"]["peclet"],
                "cells_across_gap": sweep["nusselt"]["cells_across_gap"][int(case[4:])]}
    return {"case": case, "series": "peclet", "peclet": sweep["peclet"]["values"][int(case[3:])],
            "cells_across_gap": sweep["peclet"]["cells_across_gap"]}


def diffusivity(study: dict) -> float:
    heat = study["heat"]
    return heat["k"] / (heat["rho"] * heat["Cp"])


def layout(study: dict, case: str) -> dict:
    """Gap H between the walls, `wall_cells` cells of wall on either side, the walls' ends and
    surfaces on cell faces; the walls start at x = upstream (the channel's x = 0)."""
    parameters = parse_case(study, case)
    geometry = study["geometry"]
    gap = geometry["gap"]
    n = parameters["cells_across_gap"]
    h = gap / n
    wall = geometry["wall_cells"] * h
    upstream = int(round(geometry["upstream_gaps"] * n))
    along = int(round(geometry["length_gaps"] * n))
    mean_velocity = parameters["peclet"] * diffusivity(study) / (2 * gap)
    return {**parameters, "h": h, "gap": gap, "wall": wall, "upstream": upstream * h,
            "length": along * h, "box_length": (upstream + along) * h,
            "cells": [upstream + along, n + 2 * geometry["wall_cells"], 1], "height": gap + 2 * wall,
            "mean_velocity": mean_velocity}


def time_control(study: dict, case: str) -> dict:
    """Every transient of T decays at least at the rate alpha pi^2 / H^2 of the slowest mode
    across the gap (the walls hold T_w along the whole channel; convection only carries it
    out), so the run lasts time.thermal_times H^2 / alpha for every Pe; the step keeps the
    Courant number below time.max_courant, nu dt / h^2 below time.max_diffusion_number and is
    at most time.max_step_thermal H^2 / alpha."""
    cells, timing = layout(study, case), study["time"]
    thermal_time = cells["gap"] ** 2 / diffusivity(study)
    end_time = timing["thermal_times"] * thermal_time
    delta_t = min(timing["max_step_thermal"] * thermal_time,
                  timing["max_courant"] * cells["h"] / (1.5 * cells["mean_velocity"]),
                  timing["max_diffusion_number"] * cells["h"] ** 2 / study["fluid"]["nu"])
    steps = int(np.ceil(end_time / delta_t - 1e-9))
    return {"end_time": end_time, "delta_t": end_time / steps, "write_interval": steps}


def spec(study: dict, case: str) -> dict:
    cells, heat, fluid = layout(study, case), study["heat"], study["fluid"]
    h, height, wall = cells["h"], cells["height"], cells["wall"]
    start, end = cells["upstream"], cells["box_length"] + h
    walls = {"kind": "rectangles", "mesh_size": h,
             "boxes": [[start, -h, end, wall], [start, height - wall, end, height + h]]}
    # The whole inflow passes the gap: Q = u_m H = (2/3) u_max (H + 2 wall).
    inflow_peak = 1.5 * cells["mean_velocity"] * cells["gap"] / height
    return {
        "dim": 2,
        "mesh": {"generator": "blockMesh", "lower": [0.0, 0.0, 0.0],
                 "upper": [cells["box_length"], height, study["geometry"]["thickness_2d_cells"] * h],
                 "cells": cells["cells"]},
        "boundaries": {
            "xmin": {"kind": "inlet", "profile": "parabolic", "max_velocity": inflow_peak,
                     "temperature": heat["inlet_temperature"]},
            "xmax": {"kind": "outlet", "pressure": 0.0},
            "ymin": {"kind": "wall"}, "ymax": {"kind": "wall"},
        },
        "fluid": {"nu": fluid["nu"], "rho": heat["rho"]},
        "time": time_control(study, case),
        "solver": "fictitiousDomainFoam",
        "numerics": {"temperature_tolerance": study["numerics"]["temperature_tolerance"]},
        # Starting at the wall temperature, the cold inflow moves in from the inlet.
        "heat": {"rho": heat["rho"], "cp": heat["Cp"], "k": heat["k"],
                 "initial_temperature": heat["wall_temperature"]},
        "bodies": [{"name": "walls", "shape": walls, "temperature": heat["wall_temperature"]}],
    }


def bulk_profile(velocity_x: np.ndarray, temperature: np.ndarray, grid: list[int]) -> np.ndarray:
    """Mixing-cup temperature of every column of cells (blockMesh: x fastest)."""
    nx, ny = grid[:2]
    u, t = velocity_x.reshape(ny, nx), temperature.reshape(ny, nx)
    return (u * t).sum(axis=0) / u.sum(axis=0)


def fit_decay(x: np.ndarray, theta: np.ndarray, x_start: float, x_end: float, theta_min: float) -> tuple[float, int]:
    """lambda from a least-squares fit of ln(theta) over x_start <= x <= x_end, theta > theta_min;
    returns (lambda, points used)."""
    window = (x >= x_start) & (x <= x_end) & (theta > theta_min)
    if window.sum() < 3:
        raise ValueError(f"fewer than 3 columns to fit the decay in [{x_start:.3g}, {x_end:.3g}] m "
                         f"with theta > {theta_min:g}")
    slope, _ = np.polyfit(x[window], np.log(theta[window]), 1)
    return float(-slope), int(window.sum())


def case_metrics(spec_: dict, case_dir: Path, metrics: dict, study: dict) -> dict:
    import fluid_case

    case = Path(case_dir).parent.name
    cells, heat = layout(study, case), study["heat"]
    latest = fluid_case.latest_time_dir(case_dir)
    n = int(np.prod(cells["cells"]))
    velocity = fluid_case.read_internal_field(latest / "U", n)
    temperature = fluid_case.read_internal_field(latest / "T", n)
    if not (np.all(np.isfinite(velocity)) and np.all(np.isfinite(temperature))):
        raise ValueError("unstable: non-finite velocity or temperature")
    centres = fluid_case.read_cell_centres(case_dir)
    # Along the channel from the walls' start.
    channel = centres[: cells["cells"][0], 0] > cells["upstream"]
    x = centres[: cells["cells"][0], 0][channel] - cells["upstream"]
    bulk = bulk_profile(velocity[:, 0], temperature, cells["cells"])[channel]
    difference = heat["wall_temperature"] - heat["inlet_temperature"]
    theta = (heat["wall_temperature"] - bulk) / difference
    fit = study["analysis"]
    gap = cells["gap"]
    x_start = max(fit["entrance_gaps"], fit["entrance_per_peclet"] * cells["peclet"]) * gap
    rate, points = fit_decay(x, theta, x_start, cells["length"] - fit["outlet_gaps"] * gap, fit["theta_min"])
    alpha = diffusivity(study)
    nusselt = rate * cells["mean_velocity"] * gap**2 / alpha
    reference = analytic.decay_nusselt(cells["peclet"])
    effectiveness = float(1.0 - theta[-1])
    flow_rate = cells["mean_velocity"] * gap
    return {
        "parameters": {key: cells[key] for key in ("series", "peclet", "cells_across_gap", "h", "mean_velocity")},
        "cell_size": cells["h"], "x": x.tolist(), "theta_bulk": theta.tolist(),
        "decay_rate": rate, "decay_rate_times_gap": rate * gap, "fit_columns": points,
        "nusselt": nusselt, "reference_nusselt": reference,
        "nusselt_relative_error": abs(nusselt - reference) / reference,
        "nusselt_error_to_developed": abs(nusselt - analytic.NUSSELT_DEVELOPED) / analytic.NUSSELT_DEVELOPED,
        "outlet_effectiveness": effectiveness,
        "heat_flow_per_depth": heat["rho"] * heat["Cp"] * flow_rate * effectiveness * difference,
    }
