"""What every fictitious-domain test needs: the project's fvOption library
and solver fictitiousDomainFoam, built by `make build` into
$FSCI_BUILD_DIR/openfoam/{lib,bin}. A missing library or solver is a
failure, not a skip."""

from pathlib import Path

import pytest
from openfoam_testing import openfoam_environment  # noqa: F401 (fixture)

LIBRARY_NAME = "libfictitiousDomain.so"


@pytest.fixture(scope="module")
def library_path(openfoam_environment):
    path = Path(openfoam_environment["FOAM_USER_LIBBIN"]) / LIBRARY_NAME
    assert path.is_file(), f"{path} does not exist: run 'make build' first"
    return path


@pytest.fixture(scope="module")
def solver_path(openfoam_environment):
    path = Path(openfoam_environment["FOAM_USER_APPBIN"]) / "fictitiousDomainFoam"
    assert path.is_file(), f"{path} does not exist: run 'make build' first"
    return path
