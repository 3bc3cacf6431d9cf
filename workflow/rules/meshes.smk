# Meshes of transfer studies: gmsh solids (.msh 4.1) and blockMesh fluid boxes (case dirs).


rule solid_mesh:
    """A rotated square/cube meshed by gmsh; `second_solid` is the same region with another
    mesh size, the non-matching target of nodal_to_nodal."""
    output:
        mesh="results/{study}/meshes/{solid}_d{dim}_r{resolution}.msh",
    wildcard_constraints:
        study=one_of(TRANSFER_STUDIES),
        solid="solid|second_solid",
        dim="2|3",
        resolution="[0-9]+",
    params:
        solid=lambda wildcards: STUDIES[wildcards.study]["geometry"]["solid"],
        mesh_size=solid_mesh_size,
    log:
        "results/{study}/logs/meshes/{solid}_d{dim}_r{resolution}.log",
    threads: config["threads"]["mesh"]
    resources:
        mem_mb=2000,
        runtime=15,
    script:
        "../scripts/solid_mesh.py"


rule fluid_mesh:
    """The fluid box: openfoam_cases/cases/box filled in from the study file, then blockMesh."""
    input:
        block_mesh_dict="openfoam_cases/cases/box/system/blockMeshDict",
        control_dict="openfoam_cases/cases/box/system/controlDict",
    output:
        case=directory("results/{study}/meshes/fluid_d{dim}_r{resolution}"),
    wildcard_constraints:
        study=one_of(TRANSFER_STUDIES),
        dim="2|3",
        resolution="[0-9]+",
    params:
        # The template case is the directory holding system/blockMeshDict.
        template=lambda wildcards, input: str(Path(input.block_mesh_dict).parents[1]),
        fluid_box=lambda wildcards: STUDIES[wildcards.study]["geometry"]["fluid_box"],
        cell_size=lambda wildcards: resolution_of(wildcards)["fluid_cell_size"],
        blockmesh=config["tools"]["blockmesh"],
        project_dir=config["tools"]["openfoam_project_dir"],
    log:
        "results/{study}/logs/meshes/fluid_d{dim}_r{resolution}.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=15,
    script:
        "../scripts/fluid_mesh.py"
