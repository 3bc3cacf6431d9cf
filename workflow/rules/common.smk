# Input functions and helpers shared by the rules. STUDIES (name -> validated study file) and
# study_files (workflow/scripts/studies.py) come from the Snakefile.
import re
from pathlib import Path


def studies_of_kind(kind):
    return sorted(name for name, study in STUDIES.items() if study["kind"] == kind)


def one_of(names):
    """Wildcard constraint matching exactly these names (nothing when empty)."""
    return "|".join(re.escape(name) for name in names) if names else r"(?!)"


def study_report(name):
    # Every kind of study ends in the same report file; the kind's rules make it.
    return f"results/{name}/report.html"


# --- transfer_convergence -------------------------------------------------------------------

TRANSFER_STUDIES = studies_of_kind("transfer_convergence")
TRANSFER_CASE_PATTERN = r"d[23]_r[0-9]+_(nodal_to_cellwise|cellwise_to_nodal|nodal_to_nodal)"


def transfer_case(wildcards):
    case = study_files.parse_case_id(wildcards.case)
    study = STUDIES[wildcards.study]
    if case not in study_files.transfer_cases(study):
        raise WorkflowError(
            f"config/studies/{wildcards.study}.yaml declares no case {wildcards.case}")
    return case


def resolution_of(wildcards):
    resolutions = STUDIES[wildcards.study]["sweep"]["resolutions"]
    index = int(wildcards.resolution)
    if index >= len(resolutions):
        raise WorkflowError(
            f"config/studies/{wildcards.study}.yaml: key 'sweep.resolutions' has no entry {index}")
    return resolutions[index]


def solid_mesh_size(wildcards):
    size = resolution_of(wildcards)["solid_mesh_size"]
    if wildcards.solid == "second_solid":
        size *= STUDIES[wildcards.study]["geometry"]["second_solid"]["mesh_size_ratio"]
    return size


def transfer_case_inputs(wildcards):
    """Source and target meshes of a case, by direction; the tool itself is an input once it
    exists, so a rebuilt tool reruns the cases (a missing tool is a failed case, not a
    missing input that would stop the sweep)."""
    case = transfer_case(wildcards)
    meshes = f"results/{wildcards.study}/meshes"
    suffix = f"d{case.dim}_r{case.resolution}"
    solid, fluid = f"{meshes}/solid_{suffix}.msh", f"{meshes}/fluid_{suffix}"
    source, target = {
        "nodal_to_cellwise": (solid, fluid),
        "cellwise_to_nodal": (fluid, solid),
        "nodal_to_nodal": (solid, f"{meshes}/second_solid_{suffix}.msh"),
    }[case.direction]
    inputs = {"source": source, "target": target}
    if Path(config["tools"]["fsci_transfer"]).exists():
        inputs["tool"] = config["tools"]["fsci_transfer"]
    return inputs


def transfer_case_parameters(wildcards):
    return study_files.case_parameters(STUDIES[wildcards.study], transfer_case(wildcards))


def transfer_study_metrics(wildcards):
    return [
        f"results/{wildcards.study}/{case.case_id}/metrics.json"
        for case in study_files.transfer_cases(STUDIES[wildcards.study])
    ]
