"""The stokes_layer study: an immersed plate (y < plate_y) oscillating in its own plane with
velocity U cos(omega t) e_x under fluid at rest, in a 2D box periodic in x with a slip top
boundary far above the layer; Debian's pimpleFoam with the fictitiousDomainSource, the motion
an OpenFOAM Function1 of time (see motion_entry). The plate reaches
beyond the periodic box on both sides by more than its stroke U / omega, so the region it
covers never changes. Cases r<j> are the resolutions sweep.cells_per_depth[j] (cells per
penetration depth delta = sqrt(2 nu / omega)); the time step shrinks with h
(sweep.steps_per_period_per_cell), so the first-order time error falls with the space error.

The analysis compares, at the fields written over the last period (after the start-up
transient of `periods - 1` periods), the x velocity of the fluid cells above the plate with
U exp(-eta) cos(omega t - eta), eta = (y - plate_y) / delta (stokes_layer_analytic): relative
L2 and max errors over y, the largest over the sampled phases, scaled by U.
"""

from pathlib import Path

import numpy as np

import stokes_layer_analytic as analytic

KIND = "stokes_layer"


def cases(study: dict) -> list[str]:
    return [f"r{j}" for j in range(len(study["sweep"]["cells_per_depth"]))]


def depth(study: dict) -> float:
    return analytic.penetration_depth(study["fluid"]["nu"], study["motion"]["angular_frequency"])


def resolution(study: dict, case: str) -> int:
    if case not in cases(study):
        raise ValueError(f"study {KIND}: no case '{case}' (cases: {', '.join(cases(study))})")
    return study["sweep"]["cells_per_depth"][int(case[1:])]


def cell_size(study: dict, case: str) -> float:
    return depth(study) / resolution(study, case)


def layout(study: dict, case: str) -> dict:
    """Box and plate in cells: the plate is `plate_cells` cells thick from the bottom, the
    fluid `height_depths` deltas above it; the plate surface lies on a cell face."""
    n, h = resolution(study, case), cell_size(study, case)
    geometry = study["geometry"]
    plate_cells = geometry["plate_cells"]
    fluid_cells = int(round(geometry["height_depths"] * n))
    along = geometry["cells_along"]
    return {"h": h, "plate_y": plate_cells * h, "cells": [along, plate_cells + fluid_cells, 1],
            "upper": [along * h, (plate_cells + fluid_cells) * h, geometry["thickness_2d_cells"] * h]}


def time_control(study: dict, case: str) -> dict:
    motion, sweep = study["motion"], study["sweep"]
    period = 2 * np.pi / motion["angular_frequency"]
    steps_per_period = sweep["steps_per_period_per_cell"] * resolution(study, case)
    samples = sweep["samples_per_period"]
    if steps_per_period % samples:
        raise ValueError(f"sweep.samples_per_period = {samples} does not divide the "
                         f"{steps_per_period} steps per period of case {case}")
    return {"end_time": study["time"]["periods"] * period, "delta_t": period / steps_per_period,
            "write_interval": steps_per_period // samples}


def motion_entry(study: dict) -> str:
    """The plate's velocity U cos(omega t) e_x as an OpenFOAM Function1 of time.

    `sine`: a sin(2 pi f (t - t0)) with t0 = -1 / (4 f), a cosine. `table`: the cosine sampled
    samples_per_period times per period over the run, linear in between (relative error
    (pi / samples)^2 / 2 at most), with the zeros of the cosine exact. The table is there
    because the library's adaptive quadrature of the plate position (fictitious_domain_body.cpp
    `integrate`) never meets its tolerance on a panel narrower than ~1e-2 / omega around a zero
    of a `sine` (round-off of sin near its zeros; measured: hangs at dt = period / 80), while
    a linear segment that starts at an exact zero integrates to round-off."""
    motion = study["motion"]
    omega, amplitude = motion["angular_frequency"], motion["amplitude"]
    frequency = omega / (2 * np.pi)
    if motion["function"] == "sine":
        return (f"{{ type sine; frequency {frequency!r}; amplitude 1; scale ({amplitude!r} 0 0); "
                f"level (0 0 0); t0 {-1 / (4 * frequency)!r}; }}")
    samples = motion["samples_per_period"]
    if samples % 4:
        raise ValueError(f"motion.samples_per_period = {samples}: a multiple of 4 puts a sample on "
                         "every zero of the cosine")
    period = 2 * np.pi / omega
    rows = []
    for i in range(study["time"]["periods"] * samples + 1):
        phase = i % samples
        value = 0.0 if phase % (samples // 2) == samples // 4 else float(np.cos(2 * np.pi * phase / samples))
        rows.append(f"({i * period / samples!r} ({amplitude * value!r} 0 0))")
    # v1912 reads a table inline: `velocity table ((t value) ...);`.
    return "table (" + " ".join(rows) + ")"


def spec(study: dict, case: str) -> dict:
    cells = layout(study, case)
    h = cells["h"]
    stroke = study["motion"]["amplitude"] / study["motion"]["angular_frequency"]
    overhang = stroke + 2 * h
    length = cells["upper"][0]
    return {
        "dim": 2,
        "mesh": {"generator": "blockMesh", "lower": [0.0, 0.0, 0.0], "upper": cells["upper"],
                 "cells": cells["cells"]},
        "boundaries": {"xmin": {"kind": "cyclic"}, "xmax": {"kind": "cyclic"},
                       "ymin": {"kind": "slip"}, "ymax": {"kind": "slip"}},
        "fluid": {"nu": study["fluid"]["nu"], "rho": study["fluid"]["rho"]},
        "time": time_control(study, case),
        "solver": "pimpleFoam",
        "bodies": [{
            "name": "plate",
            "shape": {"kind": "rectangles", "mesh_size": study["geometry"]["body_mesh_size_cells"] * h,
                      "boxes": [[-overhang, -h, length + overhang, cells["plate_y"]]]},
            "motion": {"velocity": motion_entry(study)},
        }],
    }


def profile_error(y: np.ndarray, u: np.ndarray, t: float, study: dict, plate_y: float) -> tuple[float, float]:
    """Relative L2 and max errors of u(y) at time t above the plate, scaled by U."""
    motion = study["motion"]
    expected = analytic.velocity(y, t, motion["amplitude"], study["fluid"]["nu"],
                                 motion["angular_frequency"], plate_y)
    difference = u - expected
    scale = abs(motion["amplitude"])
    return float(np.sqrt(np.mean(difference**2)) / scale), float(np.abs(difference).max() / scale)


def case_metrics(spec_: dict, case_dir: Path, metrics: dict, study: dict) -> dict:
    import fluid_case

    case = Path(case_dir).parent.name
    cells = layout(study, case)
    along, rows = cells["cells"][0], cells["cells"][1]
    centres = fluid_case.read_cell_centres(case_dir)
    y = centres[:, 1].reshape(rows, along)[:, 0]
    above = y > cells["plate_y"]
    period = 2 * np.pi / study["motion"]["angular_frequency"]
    last_period = [path for path in fluid_case.time_directories(case_dir)
                   if float(path.name) > spec_["time"]["end_time"] - period * (1 - 1e-9)]
    if not last_period:
        raise ValueError("no fields written over the last period")
    samples = []
    limit = 10 * abs(study["motion"]["amplitude"])
    for directory in last_period:
        velocity = fluid_case.read_internal_field(directory / "U", len(centres))
        if not np.all(np.isfinite(velocity)) or np.abs(velocity).max() > limit:
            raise ValueError(f"unstable: |u| = {np.abs(velocity).max():.3g} m/s at t = {directory.name} "
                             f"exceeds {limit:.3g} m/s (10 times the plate speed)")
        u = velocity[:, 0].reshape(rows, along).mean(axis=1)
        l2, largest = profile_error(y[above], u[above], float(directory.name), study, cells["plate_y"])
        samples.append({"time": float(directory.name), "l2_error": l2, "max_error": largest,
                        "u": u[above].tolist()})
    return {
        "cell_size": cells["h"], "plate_y": cells["plate_y"], "y": y[above].tolist(),
        "samples": samples,
        "velocity_l2_error": max(sample["l2_error"] for sample in samples),
        "velocity_max_error": max(sample["max_error"] for sample in samples),
    }
