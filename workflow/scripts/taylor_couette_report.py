"""Report of a taylor_couette study from the cases' metrics.json files: the azimuthal
velocity profiles against A r + B / r, the profile and torque errors against h (observed
orders) and against run time; summary.csv and the study-level metrics.json."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import fluid_report  # noqa: E402
import fluid_validation_report as validation  # noqa: E402
import taylor_couette  # noqa: E402
import taylor_couette_analytic as analytic  # noqa: E402

ERRORS = ["profile_l2_error", "torque_relative_error"]
LABELS = {"profile_l2_error": "u_theta, L2 / (Omega R1)", "torque_relative_error": "torque per length"}
COLUMNS = ["case", "h", "cells", "steps", "solver_seconds", "total_seconds", "profile_l2_error",
           "profile_max_error", "radial_velocity_max", "torque_per_length",
           "analytic_torque_per_length", "torque_relative_error", "max_constraint_violation",
           "stable", "reason"]


def plot_profiles(cases: list[dict], study: dict) -> str:
    geometry, omega = study["geometry"], study["motion"]["angular_velocity"]
    r = np.linspace(geometry["inner_radius"], geometry["outer_radius"], 200)
    figure, axis = plt.subplots(figsize=(7, 4.6))
    axis.plot(r, analytic.azimuthal_velocity(r, geometry["inner_radius"], geometry["outer_radius"], omega),
              "k-", label="A r + B / r")
    for case in cases:
        if case.get("stable") and case.get("profile_radii"):
            axis.plot(case["profile_radii"], case["profile_u_theta"], "o", markersize=3,
                      label=f"{case['case']} (h = {case['cell_size']:.3g} m)")
    axis.set_xlabel("r [m]")
    axis.set_ylabel("u_theta [m/s]")
    axis.grid(True, alpha=0.3)
    axis.legend(fontsize=8)
    axis.set_title("azimuthal velocity in the gap (fluid cells, radial bins)")
    return fluid_report._png(figure)


def build(metrics_paths, study_name: str, study: dict):
    cases = fluid_report.read_metrics(metrics_paths)
    rows = [validation.case_row(case, COLUMNS, taylor_couette.cell_size(study, case["case"])) for case in cases]
    orders = validation.convergence(rows, ERRORS, study)
    metrics = validation.study_metrics(study_name, study, rows, orders, {"convergence": orders["errors"]})
    sections = [
        "<h2>Observed orders</h2>", validation.order_table(orders),
        "<p>The cell-wise constraint holds every cell a body covers, so the fluid sees the "
        "cylinder about half a cell outside R1 and the outer wall half a cell inside R2: "
        "first-order errors in h.</p>",
        fluid_report.image(validation.plot_convergence(rows, ERRORS, orders, LABELS),
                           "Relative errors of the velocity profile and of the torque."),
        fluid_report.image(plot_profiles(cases, study), "Azimuthal velocity against the analytic profile."),
    ]
    page = fluid_report.page_with_cases(study_name, study["description"], metrics["verdict"], sections, rows, COLUMNS)
    return page, rows, metrics


if __name__ == "__main__":
    fluid_report.run_report(snakemake, build, COLUMNS)  # noqa: F821 (injected by Snakemake's script: directive)
