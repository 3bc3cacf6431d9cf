"""What the tests that run OpenFOAM applications share: the environment of
scripts/openfoam-env.sh (the project's libraries and solvers on the paths) and
a runner that keeps each application's log in its case, as OpenFOAM users do.

Found through `pythonpath = tests` in pytest.ini; a test module imports the
fixture by name so that pytest sees it.
"""

import os
import subprocess
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def openfoam_environment():
    """The environment of scripts/openfoam-env.sh, as the run scripts see it."""
    environment_script = REPOSITORY / "scripts" / "openfoam-env.sh"
    dump = subprocess.run(
        ["bash", "-c", f'source "{environment_script}" && env -0'],
        check=True,
        capture_output=True,
        env=os.environ.copy(),
    ).stdout.decode()
    return dict(entry.split("=", 1) for entry in dump.split("\0") if "=" in entry)


def run_logged(command, case_directory, environment):
    """Runs an OpenFOAM application in the case; returns (exit code, log)."""
    result = subprocess.run(
        command,
        cwd=case_directory,
        # OpenFOAM trusts PWD for the case path and warns when it is stale.
        env={**environment, "PWD": str(case_directory)},
        capture_output=True,
        text=True,
    )
    log = result.stdout + result.stderr
    (case_directory / ("log." + Path(command[0]).name)).write_text(log)
    return result.returncode, log
