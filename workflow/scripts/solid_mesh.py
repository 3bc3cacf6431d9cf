"""Solid meshes for transfer studies: a rotated square (2D, triangles) or cube
(3D, tetrahedra) meshed by gmsh's Python API and written as MSH 4.1 (ASCII).

Only the cells of the top dimension are saved (one physical group "solid"),
so a reader sees exactly the finite element mesh and no boundary elements.
"""

import math
from pathlib import Path

import gmsh


def generate_solid_mesh(
    output: str | Path,
    dim: int,
    center: list[float],
    edge_length: float,
    rotation_degrees: float,
    rotation_axis: list[float],
    mesh_size: float,
    threads: int = 1,
) -> dict:
    """Meshes the rotated square/cube and writes `output`; returns counts."""
    if dim not in (2, 3):
        raise ValueError(f"solid mesh: dim must be 2 or 3, not {dim}")
    if mesh_size <= 0 or edge_length <= 0:
        raise ValueError("solid mesh: mesh_size and edge_length must be positive")
    half = 0.5 * edge_length
    angle = math.radians(rotation_degrees)

    gmsh.initialize(["-noenv"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", threads)
        gmsh.model.add("solid")
        occ = gmsh.model.occ
        if dim == 2:
            tag = occ.addRectangle(center[0] - half, center[1] - half, 0.0, edge_length, edge_length)
            occ.rotate([(2, tag)], center[0], center[1], 0.0, 0.0, 0.0, 1.0, angle)
        else:
            tag = occ.addBox(
                center[0] - half, center[1] - half, center[2] - half,
                edge_length, edge_length, edge_length,
            )
            occ.rotate([(3, tag)], *center, *rotation_axis, angle)
        occ.synchronize()
        gmsh.model.addPhysicalGroup(dim, [tag], name="solid")

        gmsh.option.setNumber("Mesh.MeshSizeMin", mesh_size)
        gmsh.option.setNumber("Mesh.MeshSizeMax", mesh_size)
        gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
        gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
        gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
        # Frontal-Delaunay (6) in 2D gives well-shaped triangles; Delaunay (1)
        # in 3D is the robust default.
        gmsh.option.setNumber("Mesh.Algorithm", 6)
        gmsh.option.setNumber("Mesh.Algorithm3D", 1)
        gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
        gmsh.option.setNumber("Mesh.Binary", 0)
        gmsh.model.mesh.generate(dim)

        node_tags, _, _ = gmsh.model.mesh.getNodes()
        element_types, element_tags, _ = gmsh.model.mesh.getElements(dim)
        n_cells = sum(len(tags) for tags in element_tags)
        Path(output).parent.mkdir(parents=True, exist_ok=True)
        gmsh.write(str(output))
    finally:
        gmsh.finalize()
    return {"dim": dim, "nodes": int(len(node_tags)), "cells": int(n_cells), "mesh_size": mesh_size}


def main(snakemake) -> None:
    solid = snakemake.params.solid
    with open(snakemake.log[0], "w") as log:
        counts = generate_solid_mesh(
            snakemake.output.mesh,
            dim=int(snakemake.wildcards.dim),
            center=solid["center"],
            edge_length=solid["edge_length"],
            rotation_degrees=solid["rotation_degrees"],
            rotation_axis=solid["rotation_axis"],
            mesh_size=snakemake.params.mesh_size,
            threads=snakemake.threads,
        )
        print(f"wrote {snakemake.output.mesh}: {counts}", file=log)


if __name__ == "__main__":
    main(snakemake)  # noqa: F821 (injected by Snakemake's script: directive)
