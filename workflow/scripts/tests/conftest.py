"""Shared fixtures of the pipeline's script tests: the scripts are imported from
workflow/scripts/, and the shipped study file is the reference input."""

import copy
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
