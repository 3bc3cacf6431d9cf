"""Prescribed motion as functions of time (fictitiousDomainSource's `motion`
block: velocity and angular velocity are OpenFOAM Function1s, the position
their integral). A square body in a closed 2D box [0, 1]^2 of 40 x 40 cells
(case template moving_body), run by Debian's /usr/bin/pimpleFoam with
libfictitiousDomain.so, 50 steps of dt = 0.01:

  - oscillating: velocity U cos(omega t) e_x with OpenFOAM's `sine`
    (a sin(2 pi f (t - t0)) s + l with t0 = -1/(4 f)), U = 1 m/s, f = 1 Hz,
    so the centre is at x_c(t) = x_0 + U/omega sin(omega t);
  - spinning up: angular velocity omega(t) = alpha t e_z from a `table`,
    alpha = 4 rad/s^2, so the angle is alpha t^2 / 2 about the centre.

Against the closed forms, at every written time (0.1, ..., 0.5):
  - chi = the exact covered fraction of each cell by the moved square
    (clipped polygon areas, computed here), to 1e-12;
  - u_s = the body velocity: U cos(omega t) in every covered cell (T 1 = 1),
    and omega(t) e_z x (x_cell - c) in fully covered cells (the mean of a
    linear field over the cell), to 1e-12 of the largest speed;
  - the pose columns of force.csv (centre, rotation vector) against
    x_0 + U/omega sin(omega t) and alpha t^2 / 2, to 1e-12 (the adaptive
    quadrature of the velocity is accurate to round-off);
  - the covered area sum(chi V)/thickness stays the square's area (1e-12).
The fluid itself is not checked here (the momentum source's constraint is
tested in test_poiseuille_immersed.py).
"""

import csv
import shutil
from pathlib import Path

import numpy as np
from openfoam_testing import (  # noqa: F401 (fixture)
    openfoam_environment,
    read_internal_scalar_field,
    read_internal_vector_field,
    run_logged,
    write_rectangles,
)

CASE_TEMPLATE = Path(__file__).resolve().parent / "moving_body"
BLOCK_MESH = "/usr/bin/blockMesh"
PIMPLE_FOAM = "/usr/bin/pimpleFoam"

# Must match the case template.
CELLS = 40
CELL_SIZE = 1.0 / CELLS
WRITE_TIMES = [0.1, 0.2, 0.3, 0.4, 0.5]
TIME_STEP = 0.01

CENTRE = np.array([0.5, 0.5])
TOLERANCE = 1e-12

AMPLITUDE, FREQUENCY = 1.0, 1.0
OMEGA = 2 * np.pi * FREQUENCY
OSCILLATING_SIDE = 0.21  # edges off the cell faces
OSCILLATING_MOTION = f"""
        rotationCentre  ({CENTRE[0]} {CENTRE[1]} 0);
        velocity
        {{
            type        sine;
            frequency   {FREQUENCY};
            amplitude   1;
            scale       ({AMPLITUDE} 0 0);
            level       (0 0 0);
            t0          {-0.25 / FREQUENCY};
        }}"""

ANGULAR_ACCELERATION = 4.0
SPINNING_SIDE = 0.3
SPINNING_MOTION = f"""
        rotationCentre  ({CENTRE[0]} {CENTRE[1]} 0);
        angularVelocity table ((0 (0 0 0)) (1 (0 0 {ANGULAR_ACCELERATION})));"""


def write_square(path, side):
    write_rectangles(path, [(CENTRE[0] - side / 2, CENTRE[1] - side / 2, side, side)], 0.05)


def clip(polygon, axis, bound, keep_below):
    """Sutherland-Hodgman: the part of a convex polygon with x[axis] <= bound
    (keep_below) or >= bound."""
    inside = (lambda p: p[axis] <= bound) if keep_below else (lambda p: p[axis] >= bound)
    result = []
    for i, current in enumerate(polygon):
        previous = polygon[i - 1]
        if inside(current) != inside(previous):
            s = (bound - previous[axis]) / (current[axis] - previous[axis])
            result.append(previous + s * (current - previous))
        if inside(current):
            result.append(current)
    return result


def polygon_area(polygon):
    if len(polygon) < 3:
        return 0.0
    x, y = np.array(polygon).T
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def exact_covered_fraction(corners):
    """chi of every cell (blockMesh order, x fastest) covered by the convex
    polygon `corners`."""
    chi = np.zeros(CELLS * CELLS)
    for j in range(CELLS):
        for i in range(CELLS):
            polygon = list(corners)
            for axis, low in ((0, i * CELL_SIZE), (1, j * CELL_SIZE)):
                polygon = clip(polygon, axis, low, keep_below=False)
                polygon = clip(polygon, axis, low + CELL_SIZE, keep_below=True)
                if not polygon:
                    break
            chi[j * CELLS + i] = polygon_area(polygon) / CELL_SIZE**2
    return chi


def square_corners(centre, side, angle):
    half = side / 2
    rotation = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    offsets = ((-half, -half), (half, -half), (half, half), (-half, half))
    return [centre + rotation @ np.array(offset) for offset in offsets]


def cell_centres():
    index = np.arange(CELLS * CELLS)
    return np.column_stack(((index % CELLS + 0.5) * CELL_SIZE, (index // CELLS + 0.5) * CELL_SIZE))


def run_moving_body(case_directory, environment, side, motion):
    shutil.copytree(CASE_TEMPLATE, case_directory)
    fv_options = case_directory / "system" / "fvOptions"
    fv_options.write_text(fv_options.read_text().replace("        MOTION", motion))
    write_square(case_directory / "constant" / "body.msh", side)
    status, log = run_logged([BLOCK_MESH], case_directory, environment)
    assert status == 0, f"blockMesh failed:\n{log[-3000:]}"
    status, log = run_logged([PIMPLE_FOAM], case_directory, environment)
    assert status == 0, f"pimpleFoam failed:\n{log[-3000:]}"
    assert ", moving" in log
    with open(case_directory / "postProcessing" / "body" / "0" / "force.csv") as table:
        rows = list(csv.DictReader(table))
    history = {key: np.array([float(row[key]) for row in rows]) for key in rows[0]}
    assert np.allclose(np.diff(history["time"]), TIME_STEP)
    return history


def read_body_fields(case_directory, time):
    directory = case_directory / f"{time:g}"
    return (
        read_internal_scalar_field(directory / "body:chi"),
        read_internal_vector_field(directory / "body:solidVelocity"),
    )


def test_oscillating_body_follows_the_integrated_cosine(
    tmp_path, openfoam_environment, library_path
):
    case_directory = tmp_path / "oscillating"
    history = run_moving_body(case_directory, openfoam_environment, OSCILLATING_SIDE, OSCILLATING_MOTION)

    def centre_x(t):
        return CENTRE[0] + AMPLITUDE / OMEGA * np.sin(OMEGA * t)

    position_error = np.abs(history["centre_x"] - centre_x(history["time"])).max()
    assert position_error < TOLERANCE, position_error
    assert np.abs(history["centre_y"] - CENTRE[1]).max() < TOLERANCE
    assert np.abs(history["rotation_z"]).max() == 0.0

    for time in WRITE_TIMES:
        chi, solid_velocity = read_body_fields(case_directory, time)
        centre = np.array([centre_x(time), CENTRE[1]])
        chi_error = np.abs(chi - exact_covered_fraction(square_corners(centre, OSCILLATING_SIDE, 0.0))).max()
        assert chi_error < TOLERANCE, (time, chi_error)
        covered = chi > 0
        expected = np.zeros_like(solid_velocity)
        expected[covered, 0] = AMPLITUDE * np.cos(OMEGA * time)
        velocity_error = np.abs(solid_velocity - expected).max() / AMPLITUDE
        assert velocity_error < TOLERANCE, (time, velocity_error)
        area = chi.sum() * CELL_SIZE**2
        assert abs(area / OSCILLATING_SIDE**2 - 1) < TOLERANCE
    print(f"oscillating: max |x_c - x_exact| = {position_error:.1e}")


def test_spinning_up_body_turns_by_the_integrated_angular_velocity(
    tmp_path, openfoam_environment, library_path
):
    case_directory = tmp_path / "spinning"
    history = run_moving_body(case_directory, openfoam_environment, SPINNING_SIDE, SPINNING_MOTION)

    angle_error = np.abs(history["rotation_z"] - ANGULAR_ACCELERATION * history["time"] ** 2 / 2).max()
    assert angle_error < TOLERANCE, angle_error
    assert np.abs(history["centre_x"] - CENTRE[0]).max() < TOLERANCE

    x = cell_centres()
    for time in WRITE_TIMES:
        chi, solid_velocity = read_body_fields(case_directory, time)
        angle = ANGULAR_ACCELERATION * time**2 / 2
        chi_error = np.abs(chi - exact_covered_fraction(square_corners(CENTRE, SPINNING_SIDE, angle))).max()
        assert chi_error < TOLERANCE, (time, chi_error)
        omega = ANGULAR_ACCELERATION * time
        full = chi > 1 - 1e-12
        arm = x[full] - CENTRE
        expected = np.column_stack((-omega * arm[:, 1], omega * arm[:, 0]))
        largest = omega * SPINNING_SIDE / np.sqrt(2)
        velocity_error = np.abs(solid_velocity[full, :2] - expected).max() / largest
        assert velocity_error < TOLERANCE, (time, velocity_error)
        assert np.abs(solid_velocity[chi == 0]).max() == 0.0
        area = chi.sum() * CELL_SIZE**2
        assert abs(area / SPINNING_SIDE**2 - 1) < TOLERANCE
    print(f"spinning: max |angle - alpha t^2/2| = {angle_error:.1e}")
