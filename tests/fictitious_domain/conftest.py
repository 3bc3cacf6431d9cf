"""What every fictitious-domain test needs: the project's fvOption library,
built by `make build` into $FSCI_BUILD_DIR/openfoam/lib. A missing library is
a failure, not a skip."""

from pathlib import Path

import pytest
from openfoam_testing import openfoam_environment  # noqa: F401 (fixture)

LIBRARY_NAME = "libfictitiousDomain.so"


@pytest.fixture(scope="module")
def library_path(openfoam_environment):
    path = Path(openfoam_environment["FOAM_USER_LIBBIN"]) / LIBRARY_NAME
    assert path.is_file(), f"{path} does not exist: run 'make build' first"
    return path
