# fsci pipeline. Study files in config/studies/ become parameter sweeps under results/<study>/.
#   snakemake --cores 2                       # the default studies (config key `studies`)
#   snakemake --cores 2 all_studies           # every study file
#   snakemake --profile profiles/slurm        # the same on a Slurm cluster
# The configuration and every study file are checked against workflow/schemas/ before any rule
# runs; an error names the file and the key.
import os
import sys

from snakemake.exceptions import WorkflowError
from snakemake.utils import min_version

min_version("9.0")

sys.path.insert(0, f"{workflow.basedir}/workflow/scripts")
import studies as study_files  # noqa: E402

configfile: "config/config.yaml"

CONFIG_SCHEMA = "workflow/schemas/config.schema.yaml"
SCHEMA_DIR = "workflow/schemas"
STUDIES_DIR = "config/studies"

try:
    study_files.validate_document(config, study_files.load_yaml(CONFIG_SCHEMA), "config")
    STUDIES = {
        name: study_files.load_study(name, STUDIES_DIR, SCHEMA_DIR)
        for name in study_files.available_studies(STUDIES_DIR)
    }
    for name in config["studies"]:
        if name not in STUDIES:
            raise study_files.SchemaError(
                f"config: key 'studies': no study file {STUDIES_DIR}/{name}.yaml "
                f"(available: {', '.join(STUDIES)})")
except study_files.SchemaError as error:
    raise WorkflowError(f"invalid configuration:\n{error}") from None

# Tool paths may name the build directory as ${FSCI_BUILD_DIR}: `make` exports it, so
# `make run BUILD_DIR=...` runs the tools it just built; without make it is `build`.
os.environ.setdefault("FSCI_BUILD_DIR", "build")
config["tools"] = {name: os.path.expandvars(path) for name, path in config["tools"].items()}


# Cheap rules that only read JSON files run where snakemake runs, not as cluster jobs.
localrules:
    all,
    all_studies,
    transfer_report,
    solid_report,


include: "workflow/rules/common.smk"
include: "workflow/rules/meshes.smk"
include: "workflow/rules/transfer.smk"
include: "workflow/rules/fluid.smk"
include: "workflow/rules/solid.smk"
include: "workflow/rules/coupled.smk"


rule all:
    input:
        [study_report(name) for name in config["studies"]],
    default_target: True


rule all_studies:
    input:
        [study_report(name) for name in STUDIES],
