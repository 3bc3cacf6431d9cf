"""Scenes of coupled runs with a closed-form reference, each a function from a study's
parameters and a resolution to the scene that coupled_case.run_coupled_case runs, and the
reference values its metrics are compared with.

Elastic layer in plane Couette flow (steady): a solid layer of thickness h_s bonded to the
lower wall of a channel of height H, periodic in x, the upper wall moving at U. At steady
state the solid is at rest and the fluid is plane Couette flow over the layer, with the wall
shear stress tau = rho nu U / (H - h_s); the layer is in simple shear under that traction,
u_x(y) = tau y / mu_s (mu_s = E / (2 (1 + nu_s))), u_y = 0. The layer ends a gap g short of
each periodic end (so that its shear displacement never carries it out of the fluid box) and
its ends are rollers (u_y = 0, free in x: sigma_xx = 0 there, as in simple shear); at mid
length the end effects have decayed. In the fictitious-domain method the fluid's traction
enters the solid as a force density in the fluid cells the surface cuts, so the layer is
loaded over a band of one fluid cell below its surface: the displacement at mid-height (below
the band) converges like h, and so does the one at the surface.
"""

import math

GAP_CELLS = 2  # the gap at each end of the layer, in fluid cells


def couette_layer_reference(parameters: dict) -> dict:
    fluid, solid = parameters["fluid"], parameters["solid"]
    gap_height = parameters["height"] - parameters["layer_thickness"]
    shear_stress = fluid["rho"] * fluid["nu"] * parameters["wall_velocity"] / gap_height
    shear_modulus = solid["youngs_modulus"] / (2.0 * (1.0 + solid["poisson_ratio"]))
    surface = shear_stress * parameters["layer_thickness"] / shear_modulus
    return {"shear_stress": shear_stress, "surface_displacement": surface,
            "mid_height_displacement": 0.5 * surface}


def couette_layer_scene(parameters: dict, cells_across: int, coupling: dict) -> dict:
    """The scene at `cells_across` fluid cells over the channel height; the solid's cells are
    of the fluid's size, and its nodes lie between the fluid's (non-matching meshes)."""
    length, height = parameters["length"], parameters["height"]
    thickness = parameters["layer_thickness"]
    fluid, solid = parameters["fluid"], parameters["solid"]
    cell = height / cells_across
    cells_along = round(length / height * cells_across)
    gap = GAP_CELLS * cell
    solid_along = round((length - 2 * gap) / cell) - 1
    solid_across = max(2, round(thickness / cell))
    # The time step at a fixed viscous number nu dt / h^2 (the fluid's stability), and an
    # end time of `diffusion_times` viscous times of the fluid gap.
    time_step = parameters["viscous_number"] * cell ** 2 / fluid["nu"]
    end_time = parameters["diffusion_times"] * (height - thickness) ** 2 / fluid["nu"]
    steps = max(1, math.ceil(end_time / time_step))
    end_time = steps * time_step
    write_interval = steps
    fluid_spec = {
        "dim": 2,
        "mesh": {"generator": "blockMesh", "lower": [0.0, 0.0, 0.0],
                 "upper": [length, height, cell], "cells": [cells_along, cells_across, 1]},
        "boundaries": {"xmin": {"kind": "cyclic"}, "xmax": {"kind": "cyclic"},
                       "ymin": {"kind": "wall"},
                       "ymax": {"kind": "wall", "velocity": [parameters["wall_velocity"], 0.0, 0.0]}},
        "fluid": {"nu": fluid["nu"], "rho": fluid["rho"]},
        "time": {"end_time": end_time, "delta_t": time_step, "write_interval": write_interval},
    }
    solid_sections = {
        "Mesh": {"Dimension": 2, "Source": "rectangle", "Lower corner": [gap, 0.0],
                 "Upper corner": [length - gap, thickness],
                 "Subdivisions": [solid_along, solid_across], "Global refinements": 0,
                 "Polynomial degree": 1},
        "Materials": {"Bodies": "solid", "solid": {
            "Material law": "linear elastic", "Young's modulus": float(solid["youngs_modulus"]),
            "Poisson's ratio": float(solid["poisson_ratio"]),
            # The excess density rho_s - rho_f: the fictitious fluid in the layer moves with it.
            "Density": float(solid["density"] - fluid["rho"]),
            "Body force": "0; 0"}},
        "Boundary conditions": {
            "Boundaries": "y_min, x_min, x_max",
            "y_min": {"Mechanical type": "displacement", "Displacement": "0; 0"},
            "x_min": {"Mechanical type": "displacement", "Constrained components": "y",
                      "Displacement": "0; 0"},
            "x_max": {"Mechanical type": "displacement", "Constrained components": "y",
                      "Displacement": "0; 0"}},
        "Time": {"Scheme": "quasi-static", "End time": end_time, "Time step": time_step},
        "Output": {"Base name": "solid", "Interval": steps,
                   "Probes": f"surface: {length / 2!r}, {thickness!r}; "
                             f"mid_height: {length / 2!r}, {thickness / 2!r}"},
    }
    return {"fluid": fluid_spec, "solid": solid_sections,
            "coupling": {"velocity_scale": parameters["wall_velocity"], **coupling}}
