"""The walls of a 2D fracture: two immersed bodies whose facing surfaces are
smooth or self-affine rough profiles (rough_surface), written as one gmsh
mesh, and the aperture statistics and cubic-law flow rates that the
fracture_flow study compares the fluid's flow rate with.

The fracture runs along x over one period [0, length) of the periodic fluid
box; its mid-plane is y = centre. The lower wall fills y < centre - w/2 +
h_low(x), the upper wall y > centre + w/2 + h_up(x), with w the mean
aperture and h_low, h_up two independent profiles (seeds `seed` and
`seed + 1`) of zero mean, so the local aperture is a(x) = w + h_up - h_low.
The walls reach beyond the box in y and, repeating the periodic profile,
beyond it in x, so every fluid cell sees the same walls as in an infinite
periodic fracture.

Cubic law: a parallel-plate gap a carries Q = W a^3 / (12 mu) (-dp/dx). For
a slowly varying gap, lubrication theory gives the same law locally, with
-dp/dx(x) = 12 mu Q / (W a(x)^3) along the flow, so over a period
    Q = W / (12 mu) <a^-3>^-1 (-<dp/dx>),
the cubic law with the hydraulic aperture a_h = <a^-3>^(-1/3) (the
cubic-harmonic mean along the flow); the mean aperture <a> overestimates Q.
"""

from dataclasses import dataclass
from pathlib import Path

import gmsh
import numpy as np

import rough_surface


@dataclass(frozen=True)
class Apertures:
    mean: float
    minimum: float
    maximum: float
    hydraulic: float  # <a^-3>^(-1/3), the local cubic law along the flow
    rms_deviation: float


def wall_profiles(
    length: float, points: int, aperture: float, centre: float,
    roughness: rough_surface.Roughness | None, seed: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """x and the lower and upper wall surfaces y_low(x), y_up(x) at the
    `points` profile points; smooth (flat) walls when roughness is None.
    A gap that closes (a <= 0 somewhere) is an error: a 2D fracture with a
    contact carries no flow."""
    if not aperture > 0:
        raise ValueError(f"mean aperture {aperture} is not positive")
    x = np.arange(points) * (length / points)
    if roughness is None:
        lower = np.zeros(points)
        upper = np.zeros(points)
    else:
        _, lower = rough_surface.profile(length, points, roughness, seed)
        _, upper = rough_surface.profile(length, points, roughness, seed + 1)
    y_low = centre - aperture / 2 + lower
    y_up = centre + aperture / 2 + upper
    gap = y_up - y_low
    if gap.min() <= 0:
        where = x[np.argmin(gap)]
        raise ValueError(
            f"mean aperture {aperture}: the walls touch at x = {where:.6g} "
            f"(local aperture {gap.min():.3g}); increase the aperture or lower the roughness"
        )
    return x, y_low, y_up


def aperture_statistics(y_low: np.ndarray, y_up: np.ndarray) -> Apertures:
    """Statistics of the local aperture at equally spaced profile points."""
    gap = y_up - y_low
    return Apertures(
        mean=float(gap.mean()),
        minimum=float(gap.min()),
        maximum=float(gap.max()),
        hydraulic=float(np.mean(gap**-3.0) ** (-1.0 / 3.0)),
        rms_deviation=float(np.sqrt(np.mean((gap - gap.mean()) ** 2))),
    )


def cubic_law_flow_rate(aperture: float, viscosity: float, pressure_gradient: float, width: float = 1.0) -> float:
    """Q = W a^3 / (12 mu) (-dp/dx): the flow rate of a parallel-plate gap."""
    return width * aperture**3 / (12.0 * viscosity) * (-pressure_gradient)


def write_wall_mesh(
    path: str | Path, x: np.ndarray, y_low: np.ndarray, y_up: np.ndarray, length: float,
    box_low: float, box_high: float, mesh_size: float, extension: int = 4,
) -> None:
    """Both walls as one physical group "walls" (tag 1) of triangles in the
    plane z = 0: polygons through the profile points, repeated periodically
    `extension` points beyond each end of [0, length), closed beyond the box
    (one mesh_size below box_low, above box_high)."""
    points = x.size
    index = np.arange(-extension, points + extension + 1)
    xs = x[index % points] + np.floor_divide(index, points) * length
    lows, ups = y_low[index % points], y_up[index % points]
    bottom, top = box_low - mesh_size, box_high + mesh_size
    gmsh.initialize(["-noenv"])
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("fracture_walls")
        surfaces = []
        for profile, outer in ((lows, bottom), (ups, top)):
            outline = [(xs[0], outer)] + list(zip(xs, profile)) + [(xs[-1], outer)]
            if outer < profile.min():
                outline.reverse()  # counter-clockwise: triangles face +z
            tags = [gmsh.model.geo.addPoint(px, py, 0.0, mesh_size) for px, py in outline]
            lines = [gmsh.model.geo.addLine(tags[i], tags[(i + 1) % len(tags)]) for i in range(len(tags))]
            loop = gmsh.model.geo.addCurveLoop(lines)
            surfaces.append(gmsh.model.geo.addPlaneSurface([loop]))
        gmsh.model.geo.synchronize()
        gmsh.model.addPhysicalGroup(2, surfaces, 1)
        gmsh.model.setPhysicalName(2, 1, "walls")
        gmsh.option.setNumber("Mesh.Algorithm", 6)
        gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
        gmsh.model.mesh.generate(2)
        gmsh.write(str(path))
    finally:
        gmsh.finalize()
