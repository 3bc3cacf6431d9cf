# The fluid validation studies of prescribed immersed bodies against analytic solutions:
# fracture_flow (cubic law, rough walls, channeling), taylor_couette, stokes_layer,
# heated_channel. Included by fluid.smk (every workflow/rules/fluid_*.smk); each kind registers
# its cases and spec with register_fluid_kind and brings its own report rule.
import fracture_flow  # noqa: E402 (workflow/scripts is on sys.path, see the Snakefile)
import heated_channel  # noqa: E402
import stokes_layer  # noqa: E402
import taylor_couette  # noqa: E402


def study_name_of(study):
    """The name of a validated study file (register_fluid_kind's callbacks get its content)."""
    return next(name for name, candidate in STUDIES.items() if candidate is study)


def checked_spec(spec):
    """spec(study, case) with a bad study value reported against the study file, before any
    case runs."""

    def checked(study, case):
        try:
            return spec(study, case)
        except ValueError as error:
            raise WorkflowError(f"config/studies/{study_name_of(study)}.yaml: {error}") from None

    return checked


def fracture_flow_spec(study, case):
    """The walls come from rule fracture_flow_walls, under the study's results."""
    return fracture_flow.spec(study, case, fracture_flow.walls_mesh(study_name_of(study), case))


register_fluid_kind("fracture_flow", fracture_flow.cases, checked_spec(fracture_flow_spec), "fracture_flow")
register_fluid_kind("taylor_couette", taylor_couette.cases, checked_spec(taylor_couette.spec), "taylor_couette")
register_fluid_kind("stokes_layer", stokes_layer.cases, checked_spec(stokes_layer.spec), "stokes_layer")
register_fluid_kind("heated_channel", heated_channel.cases, checked_spec(heated_channel.spec), "heated_channel")

localrules:
    fracture_flow_report,
    taylor_couette_report,
    stokes_layer_report,
    heated_channel_report,


rule fracture_flow_walls:
    """The two walls of a fracture case (smooth or self-affine rough profiles) as one gmsh
    body mesh, with their aperture statistics."""
    output:
        mesh="results/{study}/walls/{case}.msh",
        apertures="results/{study}/walls/{case}.json",
    wildcard_constraints:
        study=one_of(studies_of_kind("fracture_flow")),
    params:
        study=lambda wildcards: STUDIES[wildcards.study],
    log:
        "results/{study}/logs/walls/{case}.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/fracture_flow_walls.py"


rule fracture_flow_report:
    """report.html (cubic-law errors against h and run time, rough-wall flow rates against
    the cubic-law estimates, channeling maps), summary.csv and the study-level metrics.json."""
    input:
        metrics=fluid_study_metrics,
        vtk=fluid_study_vtk,
    output:
        html="results/{study}/report.html",
        csv="results/{study}/summary.csv",
        metrics="results/{study}/metrics.json",
    wildcard_constraints:
        study=one_of(studies_of_kind("fracture_flow")),
    params:
        study=lambda wildcards: STUDIES[wildcards.study],
    log:
        "results/{study}/logs/report.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/fracture_flow_report.py"


rule taylor_couette_report:
    """report.html (errors against h and run time, observed orders, profiles), summary.csv and
    the study-level metrics.json, from the cases' metrics.json files."""
    input:
        metrics=fluid_study_metrics,
        vtk=fluid_study_vtk,
    output:
        html="results/{study}/report.html",
        csv="results/{study}/summary.csv",
        metrics="results/{study}/metrics.json",
    wildcard_constraints:
        study=one_of(studies_of_kind("taylor_couette")),
    params:
        study=lambda wildcards: STUDIES[wildcards.study],
    log:
        "results/{study}/logs/report.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/taylor_couette_report.py"


rule stokes_layer_report:
    """report.html (errors against h and run time, observed orders, profiles), summary.csv and
    the study-level metrics.json, from the cases' metrics.json files."""
    input:
        metrics=fluid_study_metrics,
        vtk=fluid_study_vtk,
    output:
        html="results/{study}/report.html",
        csv="results/{study}/summary.csv",
        metrics="results/{study}/metrics.json",
    wildcard_constraints:
        study=one_of(studies_of_kind("stokes_layer")),
    params:
        study=lambda wildcards: STUDIES[wildcards.study],
    log:
        "results/{study}/logs/report.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/stokes_layer_report.py"


rule heated_channel_report:
    """report.html (Nusselt number against h and run time, the Peclet sweep of the
    diffusive-to-convective transition), summary.csv and
    the study-level metrics.json, from the cases' metrics.json files."""
    input:
        metrics=fluid_study_metrics,
        vtk=fluid_study_vtk,
    output:
        html="results/{study}/report.html",
        csv="results/{study}/summary.csv",
        metrics="results/{study}/metrics.json",
    wildcard_constraints:
        study=one_of(studies_of_kind("heated_channel")),
    params:
        study=lambda wildcards: STUDIES[wildcards.study],
    log:
        "results/{study}/logs/report.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/heated_channel_report.py"
