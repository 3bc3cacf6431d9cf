"""A structured quadrilateral mesh of a four-cornered plane region (e.g. Cook's
membrane) by gmsh's Python API, with the physical names fsci-solid reads: the
surface is the body, the four edges the boundaries. MSH 4.1 (ASCII)."""

from pathlib import Path

import gmsh


def write_quadrilateral_mesh(output: str | Path, corners: list[list[float]], elements_per_edge: int,
                             body: str, edges: list[str]) -> dict:
    """corners counter-clockwise; edges[i] names the edge from corners[i] to corners[i + 1].
    Every edge gets `elements_per_edge` elements (transfinite: the nodes are those of the
    bilinear map of the unit square)."""
    if len(corners) != 4 or len(edges) != 4:
        raise ValueError("quadrilateral mesh: four corners and four edge names are needed")
    if elements_per_edge < 1:
        raise ValueError(f"quadrilateral mesh: elements_per_edge must be ≥ 1, not {elements_per_edge}")
    gmsh.initialize(["-noenv"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("quadrilateral")
        geo = gmsh.model.geo
        points = [geo.addPoint(x, y, 0.0) for x, y in corners]
        lines = [geo.addLine(points[i], points[(i + 1) % 4]) for i in range(4)]
        surface = geo.addPlaneSurface([geo.addCurveLoop(lines)])
        for line in lines:
            geo.mesh.setTransfiniteCurve(line, elements_per_edge + 1)
        geo.mesh.setTransfiniteSurface(surface, cornerTags=points)
        geo.mesh.setRecombine(2, surface)
        geo.synchronize()
        gmsh.model.addPhysicalGroup(2, [surface], name=body)
        for line, name in zip(lines, edges):
            gmsh.model.addPhysicalGroup(1, [line], name=name)
        gmsh.model.mesh.generate(2)
        gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
        Path(output).parent.mkdir(parents=True, exist_ok=True)
        gmsh.write(str(output))
        _, element_tags, _ = gmsh.model.mesh.getElements(2)
        return {"cells": sum(len(tags) for tags in element_tags)}
    finally:
        gmsh.finalize()
