# Cases and reports of the fluid studies (kinds: see workflow/schemas/studies/).
#
# A fluid study kind registers itself with register_fluid_kind(kind, cases, spec, analysis):
#   cases(study) -> case ids; spec(study, case) -> the case spec of workflow/scripts/fluid_case.py;
#   analysis: a module of workflow/scripts with case_metrics(spec, case_dir, metrics, study) -> dict
#   (its keys join the case's metrics.json), or None.
# The generic rules below then run every case (fluid_case) and convert its fields for ParaView
# (fluid_vtk); the kind brings its own report rule for results/<study>/report.html. Kinds of other
# files live in workflow/rules/fluid_<kind>.smk, included from here before the generic rules.
import fluid_case  # noqa: E402 (workflow/scripts is on sys.path, see the Snakefile)
import fluid_poiseuille  # noqa: E402
import fluid_immersed_body  # noqa: E402

FLUID_KINDS = {}


def register_fluid_kind(kind, cases, spec, analysis=None):
    FLUID_KINDS[kind] = {"cases": cases, "spec": spec, "analysis": analysis}


def fluid_cases(study_name):
    study = STUDIES[study_name]
    return FLUID_KINDS[study["kind"]]["cases"](study)


def fluid_case_spec(wildcards):
    study = STUDIES[wildcards.study]
    if wildcards.case not in fluid_cases(wildcards.study):
        raise WorkflowError(f"config/studies/{wildcards.study}.yaml declares no case {wildcards.case}")
    spec = FLUID_KINDS[study["kind"]]["spec"](study, wildcards.case)
    try:
        # A bad spec stops the workflow before any case runs, naming the study and the key.
        fluid_case.normalise_spec(spec)
    except fluid_case.CaseSpecError as error:
        raise WorkflowError(f"config/studies/{wildcards.study}.yaml, case {wildcards.case}: {error}") from None
    return spec


def fluid_case_inputs(wildcards):
    """Files a case reads (gmsh meshes named by path) and, once they exist, the project's
    library and solver, so a rebuild reruns the cases; missing ones are a failed case."""
    spec = fluid_case_spec(wildcards)
    inputs = [body["shape"]["path"] for body in spec.get("bodies", []) if body["shape"]["kind"] == "file"]
    if spec["mesh"]["generator"] == "gmsh":
        inputs.append(spec["mesh"]["file"])
    library = Path(config["tools"]["openfoam_user_lib_dir"]) / "libfictitiousDomain.so"
    if spec.get("bodies") and library.exists():
        inputs.append(str(library))
    return inputs


def fluid_study_metrics(wildcards):
    return [f"results/{wildcards.study}/{case}/metrics.json" for case in fluid_cases(wildcards.study)]


def fluid_study_vtk(wildcards):
    return [f"results/{wildcards.study}/{case}/vtk.json" for case in fluid_cases(wildcards.study)]


register_fluid_kind("poiseuille_immersed", fluid_poiseuille.cases, fluid_poiseuille.case_spec,
                    "fluid_poiseuille")
register_fluid_kind("immersed_body", fluid_immersed_body.cases, fluid_immersed_body.case_spec,
                    "fluid_immersed_body")

for fluid_rule_file in sorted(Path(workflow.basedir, "workflow", "rules").glob("fluid_*.smk")):

    include: str(fluid_rule_file)


FLUID_STUDIES = sorted(name for name, study in STUDIES.items() if study["kind"] in FLUID_KINDS)
FLUID_CASES = sorted({case for name in FLUID_STUDIES for case in fluid_cases(name)})

localrules:
    poiseuille_immersed_report,
    immersed_body_report,


rule fluid_case:
    """One OpenFOAM case from its spec: written, meshed, run on ranks.fluid ranks. A failing
    run is a case with stable: false and the reason, never a failed job."""
    input:
        fluid_case_inputs,
    output:
        metrics="results/{study}/{case}/metrics.json",
    wildcard_constraints:
        study=one_of(FLUID_STUDIES),
        case=one_of(FLUID_CASES),
    params:
        spec=fluid_case_spec,
        study=lambda wildcards: STUDIES[wildcards.study],
        analysis=lambda wildcards: FLUID_KINDS[STUDIES[wildcards.study]["kind"]]["analysis"],
        tools=config["tools"],
        ranks=config["ranks"]["fluid"],
        timeout=config["limits"]["fluid_timeout_seconds"],
    log:
        "results/{study}/logs/cases/{case}.log",
    # The scheduler counts every rank as a core.
    threads: config["ranks"]["fluid"]
    resources:
        mem_mb=4000,
        runtime=int(config["limits"]["fluid_timeout_seconds"] / 60) + 10,
    script:
        "../scripts/fluid_run_case.py"


rule fluid_vtk:
    """The case's fields for ParaView: foamToVTK into results/<study>/<case>/case/VTK, and
    vtk.json listing the files (empty, with the reason, when the case wrote no fields)."""
    input:
        metrics="results/{study}/{case}/metrics.json",
    output:
        listing="results/{study}/{case}/vtk.json",
    wildcard_constraints:
        study=one_of(FLUID_STUDIES),
        case=one_of(FLUID_CASES),
    params:
        tools=config["tools"],
        timeout=config["limits"]["fluid_timeout_seconds"],
    log:
        "results/{study}/logs/vtk/{case}.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    script:
        "../scripts/fluid_vtk.py"


rule poiseuille_immersed_report:
    """report.html (profiles, error vs h and vs run time for both methods), summary.csv and the
    study-level metrics.json, from the cases' metrics.json files."""
    input:
        metrics=fluid_study_metrics,
        vtk=fluid_study_vtk,
    output:
        html="results/{study}/report.html",
        csv="results/{study}/summary.csv",
        metrics="results/{study}/metrics.json",
    wildcard_constraints:
        study=one_of(studies_of_kind("poiseuille_immersed")),
    params:
        study=lambda wildcards: STUDIES[wildcards.study],
    log:
        "results/{study}/logs/report.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/fluid_poiseuille_report.py"


rule immersed_body_report:
    """report.html (force histories, drag and lift coefficients against the reference),
    summary.csv and the study-level metrics.json."""
    input:
        metrics=fluid_study_metrics,
        vtk=fluid_study_vtk,
    output:
        html="results/{study}/report.html",
        csv="results/{study}/summary.csv",
        metrics="results/{study}/metrics.json",
    wildcard_constraints:
        study=one_of(studies_of_kind("immersed_body")),
    params:
        study=lambda wildcards: STUDIES[wildcards.study],
    log:
        "results/{study}/logs/report.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/fluid_immersed_body_report.py"
