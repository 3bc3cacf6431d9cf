"""Report of an immersed_body study from the cases' metrics.json files: report.html (force
coefficient histories, c_D and c_L against h and run time with the references), summary.csv
(and one force-history CSV per case, next to its metrics.json), study-level metrics.json."""

import html
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import fluid_report  # noqa: E402
from convergence import fitted_order, pairwise_orders  # noqa: E402

COLUMNS = ["case", "h", "cells", "steps", "solver_seconds", "drag_coefficient", "lift_coefficient",
           "drag_error", "lift_error", "drag_drift_in_window", "max_constraint_violation",
           "stable", "reason"]


def richardson(h: list[float], values: list[float]) -> tuple[float | None, float | None]:
    """Observed order p and extrapolated value of a quantity on the three finest meshes:
    the p with (c0 - c1) / (c1 - c2) = (h0^p - h1^p) / (h1^p - h2^p) (any mesh ratios), found
    by bisection on (0.05, 8); (None, None) for non-monotone convergence."""
    if len(h) < 3:
        return None, None
    (h0, h1, h2), (c0, c1, c2) = h[-3:], values[-3:]
    if (c0 - c1) * (c1 - c2) <= 0:
        return None, None
    ratio = (c0 - c1) / (c1 - c2)

    def mismatch(p):
        return (h0**p - h1**p) / (h1**p - h2**p) - ratio

    low, high = 0.05, 8.0
    if mismatch(low) * mismatch(high) > 0:
        return None, None
    for _ in range(200):
        middle = 0.5 * (low + high)
        if mismatch(low) * mismatch(middle) <= 0:
            high = middle
        else:
            low = middle
    p = 0.5 * (low + high)
    return p, c2 + (c2 - c1) * h2**p / (h1**p - h2**p)


def summary_row(case: dict) -> dict:
    return {**{key: case.get(key) for key in COLUMNS}, "solver_seconds": case["wall_seconds"]["solver"]}


def plot_histories(cases: list[dict], references: dict) -> str:
    figure, (drag, lift) = plt.subplots(1, 2, figsize=(12, 4.5))
    for case in cases:
        history = case.get("coefficient_history")
        if history:
            drag.plot(history["time"], history["drag"], label=f"{case['case']} (h = {case['h']:.4g})")
            lift.plot(history["time"], history["lift"], label=case["case"])
    drag.axhline(references["drag_coefficient"], color="black", linestyle="--", label="reference")
    lift.axhline(references["lift_coefficient"], color="black", linestyle="--", label="reference")
    for axis, name in ((drag, "c_D"), (lift, "c_L")):
        axis.set_xlabel("t [s]")
        axis.set_ylabel(name)
        axis.set_title(f"{name} history")
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize=8)
    lift.set_ylim(references["lift_coefficient"] - 0.05, references["lift_coefficient"] + 0.05)
    drag.set_ylim(references["drag_coefficient"] * 0.5, references["drag_coefficient"] * 1.5)
    return fluid_report._png(figure)


def plot_convergence(rows: list[dict]) -> str:
    figure, (by_size, by_time) = plt.subplots(1, 2, figsize=(12, 4.5))
    stable = sorted((r for r in rows if r["stable"]), key=lambda r: r["h"])
    for key, marker in (("drag_error", "o"), ("lift_error", "^")):
        label = "relative c_D error" if key == "drag_error" else "absolute c_L error"
        by_size.loglog([r["h"] for r in stable], [r[key] for r in stable], marker=marker, label=label)
        by_time.loglog([r["solver_seconds"] for r in stable], [r[key] for r in stable],
                       marker=marker, label=label)
    by_size.set_xlabel("h [m]")
    by_time.set_xlabel("solver wall time [s]")
    for axis in (by_size, by_time):
        axis.grid(True, which="both", alpha=0.3)
        axis.set_ylabel("error against the reference")
        if axis.lines:
            axis.legend(fontsize=8)
    return fluid_report._png(figure)


def write_histories(cases: list[dict], metrics_paths) -> None:
    for case, path in zip(cases, metrics_paths):
        history = case.get("coefficient_history")
        if history:
            rows = [{"time": t, "drag_coefficient": d, "lift_coefficient": l}
                    for t, d, l in zip(history["time"], history["drag"], history["lift"])]
            fluid_report.write_summary(rows, ["time", "drag_coefficient", "lift_coefficient"],
                                       Path(path).parent / "coefficients.csv")


def build(metrics_paths, vtk_paths, study_name: str, study: dict):
    cases = fluid_report.read_metrics(metrics_paths)
    rows = [summary_row(case) for case in cases]
    references = study["references"]
    stable = sorted((r for r in rows if r["stable"]), key=lambda r: -r["h"])
    failed = [row["case"] for row in rows if not row["stable"]]
    h = [r["h"] for r in stable]
    drag_values = [r["drag_coefficient"] for r in stable]
    drag_order, drag_extrapolated = richardson(h, drag_values)
    finest = rows[-1] if rows and rows[-1]["stable"] else None
    failures = []
    if failed:
        failures.append(f"{len(failed)} failed case(s)")
    if finest is None or finest["drag_error"] > references["max_drag_error"]:
        failures.append(f"finest c_D error {finest and finest['drag_error']} exceeds "
                        f"{references['max_drag_error']}")
    if "max_lift_error" in references and (finest is None or finest["lift_error"] > references["max_lift_error"]):
        failures.append(f"finest c_L error {finest and finest['lift_error']} exceeds "
                        f"{references['max_lift_error']}")
    if "expected_order" in references and len(stable) >= 3 and (
            drag_order is None or
            drag_order < references["expected_order"] - references.get("order_tolerance", 0.0)):
        failures.append(f"c_D order {drag_order} below {references['expected_order']} - "
                        f"{references['order_tolerance']}")
    verdict = {"passed": not failures, "cases": len(rows), "failed_cases": failed,
               "summary": "passed" if not failures else "; ".join(failures)}
    study_metrics = {
        "study": study_name, "kind": study["kind"], "cases": len(rows),
        "stable_cases": len(stable), "stable": not failed,
        "reason": "all cases completed" if not failed else f"{len(failed)} case(s) failed: {', '.join(failed)}",
        "drag_coefficient": {
            "h": h, "values": drag_values, "errors": [r["drag_error"] for r in stable],
            "observed_order": drag_order, "extrapolated": drag_extrapolated,
            "extrapolated_error": None if drag_extrapolated is None else
            abs(drag_extrapolated - references["drag_coefficient"]) / references["drag_coefficient"],
            "error_fitted_order": fitted_order(h, [r["drag_error"] for r in stable],
                                               study["report"]["fit_points"]),
            "error_pairwise_orders": pairwise_orders(h, [r["drag_error"] for r in stable])},
        "lift_coefficient": {"h": h, "values": [r["lift_coefficient"] for r in stable],
                             "errors": [r["lift_error"] for r in stable],
                             "observed_order": richardson(h, [r["lift_coefficient"] for r in stable])[0]},
        "finest": finest, "verdict": verdict, "references": references,
        "total_solver_seconds": sum(r["solver_seconds"] or 0 for r in rows),
    }
    vtk = fluid_report.vtk_listing(vtk_paths)
    sections = [
        f"<p>Reference: c_D = {references['drag_coefficient']}, c_L = {references['lift_coefficient']}; "
        f"accepted: relative c_D error ≤ {references['max_drag_error']} on the finest mesh. Observed "
        f"order of convergence of c_D on the three finest meshes (Richardson) "
        f"{'n/a (not monotone)' if drag_order is None else round(drag_order, 2)}"
        + (f" (expected ≥ {references['expected_order']} − {references.get('order_tolerance', 0)})"
           if "expected_order" in references else " (measured, not checked)")
        + f"; extrapolated c_D {'n/a' if drag_extrapolated is None else round(drag_extrapolated, 4)}; "
        "pairwise orders of the c_D error: "
        + ", ".join(f"{order:.2f}" for order in pairwise_orders(h, [r["drag_error"] for r in stable]))
        + ".</p>",
        fluid_report.image(plot_histories(cases, references), "Coefficient histories (steady value = "
                           f"mean over the last {references['averaging_fraction']:.0%} of the run)."),
        fluid_report.image(plot_convergence(rows), "Errors against the reference, by h and by solver wall time."),
        "<h2>Cases</h2>", fluid_report.table(rows, COLUMNS),
        "<p>Force histories: results/" + html.escape(study_name) + "/&lt;case&gt;/case/postProcessing/body/0/force.csv "
        "and coefficients.csv next to each metrics.json; ParaView files: "
        f"{sum(len(v['files']) for v in vtk)} in results/{html.escape(study_name)}/*/case/VTK.</p>",
    ]
    page = fluid_report.page(study_name, study["description"], verdict, sections)
    return page, rows, study_metrics, cases


def main(snakemake) -> None:
    with open(snakemake.log[0], "w") as log:
        page, rows, study_metrics, cases = build(snakemake.input.metrics, snakemake.input.vtk,
                                                 snakemake.wildcards.study, snakemake.params.study)
        write_histories(cases, snakemake.input.metrics)
        fluid_report.write_outputs(snakemake, page, rows, COLUMNS, study_metrics, log)


if __name__ == "__main__":
    main(snakemake)  # noqa: F821 (injected by Snakemake's script: directive)
