"""Report of an elastic_layer_couette study from the cases' metrics.json files: the fluid's
velocity and the layer's displacement profiles against the closed form, the displacement
errors against h (observed orders) and against run time, the coupler's iterations per step
and its wall-time split; summary.csv and the study-level metrics.json."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import elastic_layer_couette as kind  # noqa: E402
import fluid_report  # noqa: E402
import fluid_validation_report as validation  # noqa: E402

LABELS = {"mid_height_displacement_error": "u_x at mid-height of the layer",
          "surface_displacement_error": "u_x at the layer's surface"}
COLUMNS = ["case", "h", "cells", "steps", "iterations_per_step", "max_iterations_per_step",
           "solver_seconds", "fluid_seconds", "solid_seconds", "transfer_seconds", "exchange_seconds",
           "force_conservation_defect_max", "mid_height_displacement_error", "surface_displacement_error",
           "stable", "reason"]
# The page's table (summary.csv has every column).
PAGE_COLUMNS = ["case", "h", "cells", "steps", "iterations_per_step", "solver_seconds",
                "force_conservation_defect_max", "mid_height_displacement_error",
                "surface_displacement_error", "stable", "reason"]


def case_row(case: dict, study: dict) -> dict:
    coupling = case.get("coupling") or {}
    wall = case.get("wall_seconds") or {}
    return {"case": case.get("case"), "h": kind.cell_size(study, case["case"]),
            "cells": case.get("cells"), "steps": coupling.get("steps"),
            "solver_seconds": wall.get("coupled"),
            **{key: coupling.get(key) for key in ("iterations_per_step", "max_iterations_per_step",
                                                  "fluid_seconds", "solid_seconds", "transfer_seconds",
                                                  "exchange_seconds", "force_conservation_defect_max")},
            **{error: case.get(error) for error in kind.ERRORS},
            "stable": bool(case.get("stable")), "reason": case.get("reason", "")}


def plot_profiles(cases: list[dict], study: dict) -> str:
    """Fluid velocity (left) and layer displacement (right) at mid-length, every stable case,
    against the closed form."""
    geometry, parameters = study["geometry"], kind.parameters(study)
    reference = kind.coupled_scenes.couette_layer_reference(parameters)
    figure, (fluid_axis, solid_axis) = plt.subplots(1, 2, figsize=(12, 4.8))
    thickness, height = geometry["layer_thickness"], geometry["height"]
    y = np.linspace(0, height, 200)
    fluid_axis.plot(geometry["wall_velocity"] * np.clip((y - thickness) / (height - thickness), 0, None),
                    y, "k-", linewidth=1, label="closed form")
    y_solid = np.linspace(0, thickness, 50)
    solid_axis.plot(1e6 * reference["surface_displacement"] * y_solid / thickness, y_solid, "k-",
                    linewidth=1, label="closed form")
    for case in sorted((c for c in cases if c.get("stable") and c.get("profiles")),
                       key=lambda c: kind.cell_size(study, c["case"]), reverse=True):
        label = f"{case['case']}: h = {kind.cell_size(study, case['case']) * 1e3:.2g} mm"
        profiles = case["profiles"]
        fluid_axis.plot(profiles["fluid"]["u"], profiles["fluid"]["y"], "o-", markersize=3, label=label)
        solid_axis.plot(1e6 * np.array(profiles["solid"]["u"]), profiles["solid"]["y"], "o-", markersize=3,
                        label=label)
    for axis in (fluid_axis, solid_axis):
        axis.axhline(thickness, color="grey", linestyle=":", linewidth=1)
        axis.set_ylabel("y [m]")
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize=8, loc="upper left")
    fluid_axis.set_xlabel("fluid u_x at mid-length [m/s]")
    fluid_axis.set_title("fluid velocity (dotted: the layer's surface)")
    solid_axis.set_xlabel("layer displacement u_x at mid-length [µm]")
    solid_axis.set_ylim(0, 1.15 * thickness)
    solid_axis.set_title("layer displacement: simple shear tau y / mu_s")
    figure.tight_layout()
    return fluid_report._png(figure)


def plot_iterations(cases: list[dict], study: dict) -> str:
    """Coupling iterations per step and the wall-time split of the coupled step."""
    stable = sorted((c for c in cases if c.get("stable") and c.get("coupling")),
                    key=lambda c: kind.cell_size(study, c["case"]), reverse=True)
    figure, (iterations, split) = plt.subplots(1, 2, figsize=(12, 4.2))
    names = [c["case"] for c in stable]
    iterations.bar(names, [c["coupling"]["iterations_per_step"] for c in stable], label="mean")
    iterations.plot(names, [c["coupling"]["max_iterations_per_step"] for c in stable], "kv", label="largest")
    iterations.set_ylabel("coupling iterations per time step")
    scheme = study["coupling"].get("acceleration", {}).get("scheme", "iqn-ils")
    iterations.set_title(f"Picard iterations per step ({scheme})")
    iterations.set_ylim(0, 1.3 * max([c["coupling"]["max_iterations_per_step"] for c in stable] or [1]))
    iterations.legend(fontsize=8, loc="upper left")
    parts = ("fluid_seconds", "solid_seconds", "transfer_seconds", "exchange_seconds")
    totals = np.array([sum(c["coupling"][part] for part in parts) for c in stable])
    bottom = np.zeros(len(stable))
    for part in parts:
        values = 100 * np.array([c["coupling"][part] for c in stable]) / np.where(totals > 0, totals, 1)
        split.bar(names, values, bottom=bottom, label=part.replace("_seconds", ""))
        bottom += values
    for index, total in enumerate(totals):
        split.text(index, 101, f"{total:.3g} s", ha="center", fontsize=8)
    split.set_ylim(0, 115)
    split.set_ylabel("share of the coupled run's wall time [%]")
    split.set_title("where the time goes (total above each bar)")
    split.legend(fontsize=8, loc="lower right", framealpha=0.9)
    figure.tight_layout()
    return fluid_report._png(figure)


def build(metrics_paths, study_name: str, study: dict):
    cases = fluid_report.read_metrics(metrics_paths)
    rows = [case_row(case, study) for case in cases]
    orders = validation.convergence(rows, kind.ERRORS, study)
    reference = kind.coupled_scenes.couette_layer_reference(kind.parameters(study))
    metrics = validation.study_metrics(study_name, study, rows, orders, {"convergence": orders["errors"]},
                                       {"reference": reference})
    sections = [
        "<h2>Observed orders</h2>", validation.order_table(orders),
        f"<p>Closed form: wall shear stress tau = {reference['shear_stress']:.5g} Pa, displacement of the "
        f"layer's surface tau h_s / mu_s = {reference['surface_displacement']:.5g} m. The layer's "
        "surface lies on a fluid cell face: the cell-wise constraint puts the fluid's wall half a cell "
        "off, and the fluid's traction enters the solid as a force density over the band of fluid "
        "cells under the surface (the conservative transpose B<sup>T</sup>&lambda;): both displacements "
        "converge at first order. Every Picard iteration conserves the total force to round-off "
        "(column force_conservation_defect_max).</p>",
        fluid_report.image(plot_profiles(cases, study), "Profiles at mid-length at the end of each run."),
        fluid_report.image(validation.plot_convergence(rows, kind.ERRORS, orders, LABELS),
                           "Relative displacement errors against h and against the coupled run's wall time."),
        fluid_report.image(plot_iterations(cases, study),
                           "The coupler: iterations per step and the wall time of fluid, solid, transfer "
                           "(projections in the fluid) and exchange (the channel and waiting)."),
    ]
    page = fluid_report.page_with_cases(study_name, study["description"], metrics["verdict"], sections, rows,
                                        PAGE_COLUMNS)
    return page, rows, metrics


if __name__ == "__main__":
    fluid_report.run_report(snakemake, build, COLUMNS)  # noqa: F821 (injected by Snakemake's script: directive)
