"""Report of a fracture_flow study from the cases' metrics.json files (and the channeling
maps they name): report.html, summary.csv and the study-level metrics.json.

Smooth walls: the relative error of the flow rate against the cubic law, per aperture,
against h (observed order) and against the solver's wall time. Rough walls: the flow rate
against the mean aperture with the cubic law of the mean and of the hydraulic aperture, and
the channeling map (speed |u|, the local flux per area) of every case.
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import fluid_report  # noqa: E402
import fluid_validation_report as validation  # noqa: E402
from fracture_flow import parse_case  # noqa: E402

COLUMNS = ["case", "walls", "aperture", "h", "cells", "steps", "solver_seconds", "flow_rate",
           "cubic_law_flow_rate", "relative_error", "aperture_offset_cells",
           "hydraulic_aperture", "flow_rate_over_hydraulic_cubic_law",
           "flow_rate_over_mean_cubic_law", "minimum_aperture_cells", "column_flow_rate_spread",
           "stable", "reason"]


def summary_row(case: dict, study: dict) -> dict:
    """A failed case has no flow rate; its parameters come from its id."""
    parameters = parse_case(study, case["case"])
    apertures = case.get("apertures") or {}
    return {
        **{key: case.get(key) for key in COLUMNS},
        "walls": parameters["walls"], "aperture": parameters["aperture"],
        "h": study["geometry"]["box"]["height"] / parameters["cells"][1],
        "solver_seconds": (case.get("wall_seconds") or {}).get("solver"),
        "hydraulic_aperture": apertures.get("hydraulic"),
        "stable": bool(case.get("stable")),
    }


def smooth_summary(rows: list[dict], study: dict) -> list[dict]:
    references, fit_points = study["references"], study["report"]["fit_points"]
    summaries = []
    for aperture in study["sweep"]["smooth"]["apertures"]:
        mine = [r for r in rows if r["walls"] == "smooth" and r["aperture"] == aperture]
        orders, order_failures = validation.order_check(
            mine, "relative_error", fit_points, references["expected_order"], references["order_tolerance"],
            references["max_relative_error"])
        failures = validation.failed_cases_check(mine) + order_failures
        summaries.append({
            "aperture": aperture, "h": orders["h"], "relative_errors": orders["errors"],
            "observed_order": orders["observed_order"], "pairwise_orders": orders["pairwise_orders"],
            "finest_relative_error": orders["finest"], "expected_order": references["expected_order"],
            "solver_seconds": [r["solver_seconds"] for r in sorted(mine, key=lambda r: -r["h"])],
            "passed": not failures, "failures": failures,
        })
    return summaries


def rough_summary(rows: list[dict], study: dict) -> dict:
    factor = study["references"]["rough_flow_rate_factor"]
    mine = [r for r in rows if r["walls"] == "rough"]
    ratios = [r["flow_rate_over_hydraulic_cubic_law"] for r in mine if r["stable"]]
    failures = []
    if len(ratios) < len(mine):
        failures.append(f"{len(mine) - len(ratios)} failed case(s)")
    outside = [r["case"] for r in mine if r["stable"]
               and not 1 / factor <= r["flow_rate_over_hydraulic_cubic_law"] <= factor]
    if outside:
        failures.append(f"flow rate beyond a factor {factor} of the hydraulic cubic law: {outside}")
    return {
        "mean_apertures": [r["aperture"] for r in mine],
        "flow_rates": [r["flow_rate"] for r in mine],
        "flow_rate_over_hydraulic_cubic_law": ratios,
        "flow_rate_over_mean_cubic_law": [r["flow_rate_over_mean_cubic_law"] for r in mine if r["stable"]],
        "flow_rate_factor": factor, "passed": not failures, "failures": failures,
    }


def plot_smooth(rows: list[dict], summaries: list[dict]) -> str:
    figure, (by_size, by_time) = plt.subplots(1, 2, figsize=(12, 4.6))
    for summary, colour in zip(summaries, plt.rcParams["axes.prop_cycle"].by_key()["color"]):
        stable = sorted((r for r in rows if r["walls"] == "smooth" and r["stable"]
                         and r["aperture"] == summary["aperture"]), key=lambda r: -r["h"])
        order = summary["observed_order"]
        label = f"w = {summary['aperture'] * 1e3:g} mm: order {'n/a' if order is None else f'{order:.2f}'}"
        by_size.loglog([r["h"] for r in stable], [r["relative_error"] for r in stable], "o-",
                       color=colour, label=label)
        by_time.loglog([r["solver_seconds"] for r in stable], [r["relative_error"] for r in stable],
                       "o-", color=colour, label=f"w = {summary['aperture'] * 1e3:g} mm")
    validation.label_error_axes(by_size, by_time, "|Q - Q_cubic| / Q_cubic", "smooth walls: error against h",
                                "smooth walls: error against run time")
    return fluid_report._png(figure)


def plot_rough(rows: list[dict], study: dict) -> str:
    mu = study["fluid"]["nu"] * study["fluid"]["rho"]
    gradient = -study["driving"]["pressure_gradient"]
    stable = sorted((r for r in rows if r["walls"] == "rough" and r["stable"]), key=lambda r: r["aperture"])
    figure, (rates, ratios) = plt.subplots(1, 2, figsize=(12, 4.6))
    if stable:
        w = np.geomspace(min(r["aperture"] for r in stable) * 0.9, max(r["aperture"] for r in stable) * 1.1, 50)
        rates.loglog(w, w**3 * gradient / (12 * mu), "k--", label="cubic law of the mean aperture")
        rates.loglog([r["aperture"] for r in stable], [r["cubic_law_flow_rate"] for r in stable], "s:",
                     color="tab:green", label="cubic law of the hydraulic aperture <a^-3>^(-1/3)")
        rates.loglog([r["aperture"] for r in stable], [r["flow_rate"] for r in stable], "o-",
                     color="tab:blue", label="immersed rough walls")
        ratios.semilogx([r["aperture"] for r in stable], [r["flow_rate_over_mean_cubic_law"] for r in stable],
                        "o-", label="Q / Q_cubic(mean)")
        ratios.semilogx([r["aperture"] for r in stable],
                        [r["flow_rate_over_hydraulic_cubic_law"] for r in stable], "s-",
                        label="Q / Q_cubic(hydraulic)")
    rates.set_ylabel("Q / W [m^2/s]")
    ratios.set_ylabel("flow rate ratio")
    ratios.axhline(1.0, color="k", linewidth=0.8)
    for axis in (rates, ratios):
        axis.set_xlabel("mean aperture [m]")
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=8)
    rates.set_title("rough walls: flow rate as the fracture closes")
    ratios.set_title("against the cubic-law estimates")
    return fluid_report._png(figure)


def plot_channeling(cases: list[dict]) -> str | None:
    maps = [(case, np.load(case["channeling_map"])) for case in cases
            if case.get("stable") and case.get("channeling_map") and Path(case["channeling_map"]).is_file()]
    if not maps:
        return None
    figure, axes = plt.subplots(len(maps), 1, figsize=(12, 2.8 * len(maps)), squeeze=False)
    figure.subplots_adjust(hspace=0.45)
    for axis, (case, data) in zip(axes[:, 0], maps):
        extent = [0, float(data["length"]) * 1e3, 0, float(data["height"]) * 1e3]
        image = axis.imshow(data["speed"], origin="lower", extent=extent, aspect="auto", cmap="viridis")
        x = np.linspace(0, float(data["length"]), data["y_low"].size, endpoint=False) * 1e3
        axis.plot(x, data["y_low"] * 1e3, "w-", linewidth=0.8)
        axis.plot(x, data["y_up"] * 1e3, "w-", linewidth=0.8)
        axis.set_ylim(extent[2], extent[3])
        axis.set_title(f"{case['case']}: mean aperture {case['apertures']['mean'] * 1e3:.2f} mm, "
                       f"|u| (local flux per area)", fontsize=9)
        axis.set_ylabel("y [mm]")
        figure.colorbar(image, ax=axis, label="|u| [m/s]")
    axes[-1, 0].set_xlabel("x [mm]")
    return fluid_report._png(figure)


def build(metrics_paths, study_name: str, study: dict) -> tuple[str, list[dict], dict]:
    cases = fluid_report.read_metrics(metrics_paths)
    rows = [summary_row(case, study) for case in cases]
    smooth = smooth_summary(rows, study)
    rough = rough_summary(rows, study)
    passed = all(s["passed"] for s in smooth) and rough["passed"]
    failures = [f"smooth w = {s['aperture']:g}: {', '.join(s['failures'])}" for s in smooth if s["failures"]]
    failures += [f"rough: {', '.join(rough['failures'])}"] if rough["failures"] else []
    study_metrics = validation.study_metrics(study_name, study, rows, {"passed": passed, "failures": failures},
                                             {"smooth": smooth, "rough": rough})
    order_rows = [{"aperture": s["aperture"], "observed order": s["observed_order"],
                   "expected": s["expected_order"], "finest error": s["finest_relative_error"],
                   "passed": s["passed"]} for s in smooth]
    sections = [
        "<h2>Smooth walls: cubic law</h2>",
        fluid_report.table(order_rows, list(order_rows[0]) if order_rows else []),
        "<p>The immersed walls hold u = 0 in every cell they cover, so the fluid sees each wall at "
        "the centre of the outermost covered cell: with the wall surfaces on cell faces the gap is "
        "w + h wide (aperture offset about one cell) and Q ~ (w + h)^3, a first-order error.</p>",
        fluid_report.image(plot_smooth(rows, smooth), "Relative flow-rate error against the cubic law, "
                           "against h and against the solver's wall time."),
        "<h2>Rough walls: closing fracture</h2>",
        fluid_report.image(plot_rough(rows, study), "Flow rate of the self-affine fracture against its "
                           "mean aperture, with the cubic-law estimates of the mean and of the hydraulic "
                           "aperture (local cubic law along the flow)."),
    ]
    channeling = plot_channeling([c for c in cases if str(c.get("case", "")).startswith("rough_")])
    if channeling:
        sections.append(fluid_report.image(channeling, "Channeling maps: the flow concentrates in the "
                                           "wide parts of the gap as the fracture closes."))
    page = fluid_report.page_with_cases(study_name, study["description"], study_metrics["verdict"], sections,
                                        rows, COLUMNS)
    return page, rows, study_metrics


if __name__ == "__main__":
    fluid_report.run_report(snakemake, build, COLUMNS)  # noqa: F821 (injected by Snakemake's script: directive)
