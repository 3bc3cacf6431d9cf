"""Report of a stokes_layer study from the cases' metrics.json files: the velocity profiles
over the last period against U exp(-eta) cos(omega t - eta), the errors against h (observed
orders) and against run time; summary.csv and the study-level metrics.json."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import fluid_report  # noqa: E402
import fluid_validation_report as validation  # noqa: E402
import stokes_layer  # noqa: E402
import stokes_layer_analytic as analytic  # noqa: E402

ERRORS = ["velocity_l2_error", "velocity_max_error"]
LABELS = {"velocity_l2_error": "u, L2 over y / U", "velocity_max_error": "u, max over y / U"}
COLUMNS = ["case", "h", "cells", "steps", "solver_seconds", "total_seconds", "velocity_l2_error",
           "velocity_max_error", "stable", "reason"]


def plot_profiles(cases: list[dict], study: dict) -> str:
    """The finest stable case's profiles at the sampled phases, with the analytic ones."""
    stable = [case for case in cases if case.get("stable") and case.get("samples")]
    figure, axis = plt.subplots(figsize=(7, 5))
    if stable:
        finest = min(stable, key=lambda case: case["cell_size"])
        delta = stokes_layer.depth(study)
        y = np.array(finest["y"])
        fine_y = np.linspace(finest["plate_y"], y.max(), 400)
        motion = study["motion"]
        for sample, colour in zip(finest["samples"], plt.cm.viridis(np.linspace(0, 1, len(finest["samples"])))):
            axis.plot(analytic.velocity(fine_y, sample["time"], motion["amplitude"], study["fluid"]["nu"],
                                        motion["angular_frequency"], finest["plate_y"]),
                      (fine_y - finest["plate_y"]) / delta, "-", color=colour, linewidth=0.8)
            axis.plot(sample["u"], (y - finest["plate_y"]) / delta, "o", color=colour, markersize=2.5,
                      label=f"t = {sample['time']:.3g} s")
        axis.set_title(f"{finest['case']}: simulated (dots) and analytic (lines) over the last period",
                       fontsize=9)
        axis.legend(fontsize=7)
    axis.set_xlabel("u [m/s]")
    axis.set_ylabel("(y - y_plate) / delta")
    axis.set_ylim(0, 6)
    axis.grid(True, alpha=0.3)
    return fluid_report._png(figure)


def build(metrics_paths, study_name: str, study: dict):
    cases = fluid_report.read_metrics(metrics_paths)
    rows = [validation.case_row(case, COLUMNS, stokes_layer.cell_size(study, case["case"])) for case in cases]
    orders = validation.convergence(rows, ERRORS, study)
    metrics = validation.study_metrics(study_name, study, rows, orders, {"convergence": orders["errors"]},
                                       {"penetration_depth": stokes_layer.depth(study)})
    sections = [
        "<h2>Observed orders</h2>", validation.order_table(orders),
        "<p>Errors are the largest over the phases sampled in the last period. The plate's "
        "cell-wise constraint puts the wall at the centre of its outermost covered cell (half a "
        "cell below the plate surface) and implicit Euler is first order in time, with the step "
        "refined with h: first-order errors.</p>",
        fluid_report.image(validation.plot_convergence(rows, ERRORS, orders, LABELS),
                           "Relative velocity errors against h and against run time."),
        fluid_report.image(plot_profiles(cases, study), "Velocity profiles over the last period."),
    ]
    page = fluid_report.page_with_cases(study_name, study["description"], metrics["verdict"], sections, rows, COLUMNS)
    return page, rows, metrics


if __name__ == "__main__":
    fluid_report.run_report(snakemake, build, COLUMNS)  # noqa: F821 (injected by Snakemake's script: directive)
