"""fictitiousDomainFoam stops a diverging run cleanly (stabilityMonitor.H):
exit code 3, one line `fictitiousDomainFoam: unstable at time <t>: <reason>`,
the last good state (the old-time fields of the failed step) written as the
time directory of the step before, and nothing after it.

The diverging case: the moving_body box (40 x 40 cells of h = 0.025) with a
square of side 0.21 spinning at Omega = 200 rad/s (rim speed 30 m/s) in a
fluid of nu = 1e-5 m^2/s, dt = 0.05 s: Courant numbers of hundreds with
central (linear) convection, one outer iteration and no upwinding, so the
velocity grows by orders of magnitude per step (max Co 3e2 at t = 0.15,
5e3 at 0.2, 1e6 at 0.25) and overflows to NaN at t = 0.55. Fields are
written only at the end (never reached), so every time directory after 0
is the solver's last-good-state write.

  - with `stabilityLimits { maxVelocity 1000; }` the step where max |U|
    passes 1000 m/s fails: the reason names the value and the limit, and the
    written state of the step before has max |U| <= 1000;
  - without limits the run goes on until the velocity is NaN: the reason is
    "non-finite velocity U" and the written state is finite;
  - on two ranks the run stops at the same step with the same line;
  - the last good state has its uniform/time (time index and deltaT of that
    step), so a restart from it (startFrom latestTime) repeats the failed
    step: the same failed time, and the same max |U| to 1e-6.
"""

import re
import shutil
from pathlib import Path

import numpy as np
from openfoam_testing import (  # noqa: F401 (fixture)
    openfoam_environment,
    read_internal_vector_field,
    run_logged,
    write_rectangles,
)

CASE_TEMPLATE = Path(__file__).resolve().parent / "moving_body"

BLOCK_MESH = "/usr/bin/blockMesh"
DECOMPOSE_PAR = "/usr/bin/decomposePar"
MPIRUN = "/usr/bin/mpirun"
RANKS = 2
TIME_STEP = 0.05
UNSTABLE_LINE = re.compile(r"^fictitiousDomainFoam: unstable at time (\S+): (.+)$", flags=re.MULTILINE)
SPEED_LIMIT = 1000.0
LIMITS = f"\nstabilityLimits\n{{\n    maxVelocity     {SPEED_LIMIT:g};\n}}\n"


def run_diverging_case(case_directory, environment, solver_path, limits, parallel=False):
    shutil.copytree(CASE_TEMPLATE, case_directory)
    fv_options = case_directory / "system" / "fvOptions"
    fv_options.write_text(
        fv_options.read_text().replace(
            "        MOTION", "        rotationCentre  (0.5 0.5 0);\n        angularVelocity (0 0 200);"
        )
    )
    control = case_directory / "system" / "controlDict"
    text = control.read_text()
    for old, new in (
        ("application     pimpleFoam;", "application     fictitiousDomainFoam;"),
        ("deltaT          0.01;", f"deltaT          {TIME_STEP};"),
        ("endTime         0.5;", "endTime         2;"),
        ("writeInterval   10;", "writeInterval   1000;"),
    ):
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    control.write_text(text + limits)
    transport = case_directory / "constant" / "transportProperties"
    transport.write_text(transport.read_text().replace("nu              0.01;", "nu              1e-5;"))
    write_rectangles(case_directory / "constant" / "body.msh", [(0.395, 0.395, 0.21, 0.21)], 0.05)

    status, log = run_logged([BLOCK_MESH], case_directory, environment)
    assert status == 0, f"blockMesh failed:\n{log[-3000:]}"
    command = [str(solver_path)]
    if parallel:
        (case_directory / "system" / "decomposeParDict").write_text(
            "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
            f"numberOfSubdomains {RANKS};\nmethod simple;\ncoeffs {{ n ({RANKS} 1 1); }}\n"
        )
        status, log = run_logged([DECOMPOSE_PAR], case_directory, environment)
        assert status == 0, f"decomposePar failed:\n{log[-3000:]}"
        command = [MPIRUN, "--allow-run-as-root", "--oversubscribe", "-np", str(RANKS), *command, "-parallel"]
    status, log = run_logged(command, case_directory, environment)
    assert status == 3, f"exit code {status}:\n{log[-3000:]}"
    assert len(UNSTABLE_LINE.findall(log)) == 1, log[-3000:]
    if parallel:
        # Every rank writes its part of the last good state.
        return log, [case_directory / f"processor{rank}" for rank in range(RANKS)]
    return log, [case_directory]


def last_good_state(log, directory):
    """The failed time, the reason and the last good velocity written in
    `directory` (the case or a processor directory)."""
    lines = UNSTABLE_LINE.findall(log)
    failed_time, reason = float(lines[0][0]), lines[0][1]
    written = sorted(
        float(entry.name)
        for entry in directory.iterdir()
        if entry.is_dir() and re.fullmatch(r"[0-9.e+-]+", entry.name)
    )
    assert written[0] == 0 and len(written) == 2, written
    last_good = written[1]
    assert abs(last_good - (failed_time - TIME_STEP)) < 1e-9, (last_good, failed_time)
    directory = directory / f"{last_good:g}"
    for name in ("U", "p", "phi", "body:multiplier"):
        assert (directory / name).is_file(), f"{name} missing in {directory}"
    return failed_time, reason, read_internal_vector_field(directory / "U")


def test_a_velocity_beyond_the_limit_stops_the_run_with_the_last_good_state(
    tmp_path, openfoam_environment, library_path, solver_path
):
    log, [directory] = run_diverging_case(tmp_path / "limit", openfoam_environment, solver_path, LIMITS)
    failed_time, reason, velocity = last_good_state(log, directory)
    match = re.fullmatch(r"max \|U\| (\S+) exceeds maxVelocity 1000", reason)
    assert match, reason
    assert float(match.group(1)) > SPEED_LIMIT
    speed = np.linalg.norm(velocity, axis=1).max()
    assert 30 < speed <= SPEED_LIMIT, speed
    print(f"limit: failed at t = {failed_time:g} ({reason}); last good max |U| = {speed:.3g}")

    last_good = failed_time - TIME_STEP
    time_dict = (directory / f"{last_good:g}" / "uniform" / "time").read_text()
    index = re.search(r"^index\s+(\S+);", time_dict, flags=re.MULTILINE)
    delta_t = re.search(r"^deltaT\s+(\S+);", time_dict, flags=re.MULTILINE)
    assert index and int(index.group(1)) == round(last_good / TIME_STEP), time_dict
    assert delta_t and abs(float(delta_t.group(1)) / TIME_STEP - 1) < 1e-12, time_dict
    status, restart_log = run_logged([str(solver_path)], directory, openfoam_environment)
    assert status == 3, f"restart: exit code {status}:\n{restart_log[-3000:]}"
    [(restart_time, restart_reason)] = UNSTABLE_LINE.findall(restart_log)
    assert abs(float(restart_time) - failed_time) < 1e-9, (restart_time, failed_time)
    restart_match = re.fullmatch(r"max \|U\| (\S+) exceeds maxVelocity 1000", restart_reason)
    assert restart_match, restart_reason
    difference = abs(float(restart_match.group(1)) / float(match.group(1)) - 1)
    print(f"restart from t = {last_good:g}: failed at t = {restart_time}, max |U| differs by {difference:.1e}")
    assert difference < 1e-6, (restart_reason, reason)


def test_a_nan_stops_the_run_with_the_last_good_state(
    tmp_path, openfoam_environment, library_path, solver_path
):
    log, [directory] = run_diverging_case(tmp_path / "nan", openfoam_environment, solver_path, "")
    failed_time, reason, velocity = last_good_state(log, directory)
    assert reason == "non-finite velocity U", reason
    assert np.isfinite(velocity).all()
    print(f"NaN: failed at t = {failed_time:g}; last good max |U| = {np.abs(velocity).max():.3g}")


def test_two_ranks_stop_together_with_the_serial_reason(
    tmp_path, openfoam_environment, library_path, solver_path
):
    """mpirun -np 2 ... -parallel (simple 2 x 1 x 1): exit code 3 from
    mpirun, the same line as the serial run (the checks are reduced over
    the ranks), and each processor directory holds its last good state."""
    serial_log, [serial_directory] = run_diverging_case(
        tmp_path / "serial", openfoam_environment, solver_path, LIMITS
    )
    log, processors = run_diverging_case(
        tmp_path / "parallel", openfoam_environment, solver_path, LIMITS, parallel=True
    )
    assert UNSTABLE_LINE.findall(log) == UNSTABLE_LINE.findall(serial_log)
    serial_velocity = last_good_state(serial_log, serial_directory)[2]
    cells = sum(last_good_state(log, processor)[2].shape[0] for processor in processors)
    assert cells == serial_velocity.shape[0]
