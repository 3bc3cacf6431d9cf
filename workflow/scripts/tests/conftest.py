"""Shared fixtures of the pipeline's script tests: the scripts are imported from
workflow/scripts/, and the shipped study file is the reference input."""

import copy
import json
import os
import shutil
import sys
from pathlib import Path

import pytest

SCRIPTS = Path(__file__).resolve().parents[1]
REPOSITORY = SCRIPTS.parents[1]
sys.path.insert(0, str(SCRIPTS))

import studies  # noqa: E402

SCHEMA_DIR = REPOSITORY / "workflow" / "schemas"
STUDY_SCHEMA = SCHEMA_DIR / "studies" / "transfer_convergence.schema.yaml"
CONFIG_SCHEMA = SCHEMA_DIR / "config.schema.yaml"
STUDIES_DIR = REPOSITORY / "config" / "studies"
# The project's OpenFOAM library and solvers: $FSCI_BUILD_DIR/openfoam (default build/).
BUILD_DIR = (REPOSITORY / os.environ.get("FSCI_BUILD_DIR", "build")).resolve()


@pytest.fixture(scope="session")
def repository() -> Path:
    return REPOSITORY


@pytest.fixture(scope="session")
def shipped_study() -> dict:
    return studies.load_study("transfer_convergence", STUDIES_DIR, SCHEMA_DIR)


@pytest.fixture
def study(shipped_study) -> dict:
    """A copy of the shipped study that a test may change."""
    return copy.deepcopy(shipped_study)


@pytest.fixture(scope="session")
def load_shipped_study():
    """Loads and validates config/studies/<name>.yaml."""
    return lambda name: studies.load_study(name, STUDIES_DIR, SCHEMA_DIR)


@pytest.fixture(scope="session")
def build_dir() -> Path:
    return BUILD_DIR


@pytest.fixture(scope="session")
def openfoam_tools() -> dict:
    """The config's tools section for Debian's OpenFOAM and the project's library."""
    return {
        "openfoam_bin_dir": "/usr/bin",
        "openfoam_project_dir": "/usr/share/openfoam",
        "openfoam_user_lib_dir": str(BUILD_DIR / "openfoam" / "lib"),
        "openfoam_user_bin_dir": str(BUILD_DIR / "openfoam" / "bin"),
    }


@pytest.fixture(scope="session")
def coupled_tools(openfoam_tools) -> dict:
    """openfoam_tools and the solid side of a coupled run, fsci-coupled-solid (a missing
    program is a failure, not a skip)."""
    program = BUILD_DIR / "coupler" / "solid_driver" / "fsci-coupled-solid"
    assert program.is_file(), f"{program} does not exist: run 'make build' first"
    return dict(openfoam_tools, fsci_coupled_solid=str(program))


@pytest.fixture
def write_case_metrics():
    """Writes each case's metrics as <directory>/<case>.json; returns the paths."""
    def write(directory: Path, cases: list[dict]) -> list[Path]:
        paths = []
        for case in cases:
            path = directory / f"{case['case']}.json"
            path.write_text(json.dumps(case))
            paths.append(path)
        return paths
    return write


@pytest.fixture(scope="session")
def study_schema() -> dict:
    """The schema of the shipped study's kind."""
    return studies.load_yaml(STUDY_SCHEMA)


@pytest.fixture(scope="session")
def config_schema() -> dict:
    return studies.load_yaml(CONFIG_SCHEMA)


@pytest.fixture
def workflow_copy(tmp_path) -> Path:
    """The Snakefile, workflow/, config/ and the OpenFOAM case templates copied
    to a scratch directory, so a test may change study files and run snakemake."""
    for item in ("Snakefile", "workflow", "config", "openfoam_cases"):
        source = REPOSITORY / item
        if source.is_dir():
            shutil.copytree(source, tmp_path / item,
                            ignore=shutil.ignore_patterns("__pycache__", "tests"))
        else:
            shutil.copy(source, tmp_path / item)
    return tmp_path
