"""Report of a poiseuille_immersed study from the cases' metrics.json files: report.html
(profiles, error against h and against run time for both methods), summary.csv and the
study-level metrics.json (errors, observed orders, wall times, verdict)."""

import html

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import fluid_report  # noqa: E402
from convergence import fitted_order, pairwise_orders  # noqa: E402
from fluid_poiseuille import analytic_profile, parse_case  # noqa: E402

COLUMNS = ["case", "method", "cells_across_gap", "h", "cells", "steps", "solver_seconds",
           "total_seconds", "profile_error", "profile_l2_error", "flow_rate_error",
           "effective_gap", "wall_offset_cells", "stable", "reason"]
ERRORS = ("profile_error", "profile_l2_error", "flow_rate_error")
LABELS = {"immersed": "immersed slabs, surfaces on cell faces",
          "immersed_centred": "immersed slabs, surfaces through cell centres",
          "body_fitted": "body-fitted pimpleFoam"}
COLOURS = {"immersed": "tab:blue", "immersed_centred": "tab:green", "body_fitted": "tab:orange"}
MARKERS = {"profile_error": "o", "profile_l2_error": "s", "flow_rate_error": "^"}


def summary_row(case: dict, study: dict) -> dict:
    """A failed case has no errors, but its method and resolution come from its id."""
    method, index = parse_case(case["case"])
    cells_across_gap = study["sweep"]["cells_across_gap"][index]
    return {**{key: case.get(key) for key in COLUMNS}, "method": method,
            "cells_across_gap": cells_across_gap, "h": study["geometry"]["gap"] / cells_across_gap,
            "solver_seconds": case["wall_seconds"]["solver"],
            "total_seconds": case["wall_seconds"].get("total")}


def method_summary(method: str, rows: list[dict], study: dict) -> dict:
    references = study["references"]
    fit_points = study["report"]["fit_points"]
    mine = sorted((row for row in rows if row["method"] == method), key=lambda row: -row["h"])
    stable = [row for row in mine if row["stable"]]
    h = [row["h"] for row in stable]
    summary = {"method": method, "cases": len(mine), "stable_cases": len(stable),
               "expected_order": references["expected_order"].get(method),
               "max_relative_error": references["max_relative_error"].get(method),
               "solver_seconds": [row["solver_seconds"] for row in mine]}
    for key in ERRORS:
        errors = [row[key] for row in stable]
        # Errors at the solver tolerance at every resolution (the slab surfaces through cell
        # centres) have no order: their slope is noise.
        exact = bool(errors) and summary["max_relative_error"] is not None and \
            max(errors) <= summary["max_relative_error"]
        summary[key] = {"h": h, "errors": errors, "exact_to_tolerance": exact,
                        "observed_order": None if exact else fitted_order(h, errors, fit_points),
                        "pairwise_orders": [] if exact else pairwise_orders(h, errors)}
    finest = stable[-1] if stable and stable[-1] is mine[-1] else None
    summary["finest_profile_error"] = finest["profile_error"] if finest else None
    failures = []
    if len(stable) < len(mine):
        failures.append(f"{len(mine) - len(stable)} failed case(s)")
    expected = summary["expected_order"]
    for key in ("profile_error", "flow_rate_error"):
        order = summary[key]["observed_order"]
        if expected is not None and (order is None or order < expected - references["order_tolerance"]):
            failures.append(f"{key} order {order if order is None else round(order, 3)} below "
                            f"{expected} - {references['order_tolerance']}")
    limit = summary["max_relative_error"]
    if limit is not None and (finest is None or finest["profile_error"] > limit):
        failures.append(f"finest profile error {summary['finest_profile_error']} exceeds {limit}")
    summary["passed"] = not failures
    summary["failures"] = failures
    return summary


def plot_errors(rows: list[dict]) -> str:
    figure, (by_size, by_time) = plt.subplots(1, 2, figsize=(12, 4.8))
    for method in LABELS:
        mine = sorted((r for r in rows if r["method"] == method and r["stable"]), key=lambda r: r["h"])
        if not mine:
            continue
        for key, marker in MARKERS.items():
            label = f"{LABELS[method]}: {key.replace('_', ' ')}"
            by_size.loglog([r["h"] for r in mine], [r[key] for r in mine], marker=marker,
                           color=COLOURS[method], label=label)
            by_time.loglog([r["solver_seconds"] for r in mine], [r[key] for r in mine],
                           marker=marker, color=COLOURS[method], label=label)
    by_size.set_xlabel("h [m]")
    by_time.set_xlabel("solver wall time [s]")
    for axis, title in ((by_size, "error against mesh size"), (by_time, "error against run time")):
        axis.set_ylabel("relative error")
        axis.set_title(title)
        axis.grid(True, which="both", alpha=0.3)
        if axis.lines:
            axis.legend(fontsize=7)
    return fluid_report._png(figure)


def plot_profiles(cases: list[dict], study: dict) -> str:
    figure, axis = plt.subplots(figsize=(7, 4.8))
    acceleration, nu = study["drive"]["acceleration"], study["fluid"]["nu"]
    for case in cases:
        if not case["stable"] or "profile" not in case:
            continue
        profile = case["profile"]
        shift = profile["wall_low"]
        axis.plot(np.array(profile["y"]) - shift, profile["u"], marker=".", linestyle="none",
                  color=COLOURS[case["method"]], alpha=0.4 + 0.6 * (case["h"] == min(
                      c["h"] for c in cases if c.get("method") == case["method"] and c["stable"])),
                  label=f"{case['method']}, {case['cells_across_gap']} cells")
    gap = study["geometry"]["gap"]
    y = np.linspace(0, gap, 200)
    axis.plot(y, analytic_profile(y, 0.0, gap, acceleration, nu), color="black", label="analytic")
    axis.set_xlabel("distance from the lower wall [m]")
    axis.set_ylabel("u [m/s]")
    axis.set_xlim(-0.1 * gap, 1.1 * gap)
    axis.set_title("steady velocity profiles")
    axis.grid(True, alpha=0.3)
    axis.legend(fontsize=7)
    return fluid_report._png(figure)


def build(metrics_paths, vtk_paths, study_name: str, study: dict) -> tuple[str, list[dict], dict]:
    cases = fluid_report.read_metrics(metrics_paths)
    rows = [summary_row(case, study) for case in cases]
    methods = {method: method_summary(method, rows, study) for method in study["sweep"]["methods"]}
    failed = [row["case"] for row in rows if not row["stable"]]
    passed = all(summary["passed"] for summary in methods.values())
    verdict = {
        "passed": passed, "cases": len(rows), "failed_cases": failed,
        "summary": "; ".join(f"{method}: " + ("passed" if s["passed"] else ", ".join(s["failures"]))
                             for method, s in methods.items()),
    }
    study_metrics = {
        "study": study_name, "kind": study["kind"], "cases": len(rows),
        "stable_cases": len(rows) - len(failed), "stable": not failed,
        "reason": "all cases completed" if not failed else f"{len(failed)} case(s) failed: {', '.join(failed)}",
        "methods": methods, "verdict": verdict, "references": study["references"],
        "total_solver_seconds": sum(row["solver_seconds"] or 0 for row in rows),
    }
    vtk = fluid_report.vtk_listing(vtk_paths)
    explanation = (
        "The immersed slabs hold u = 0 in every cell they cover, so the fluid sees each wall at the "
        "centre of the outermost covered cell, h/2 inside the slab (wall offset 0.5 cells): the "
        "immersed channel is H + h wide and its errors are first order in h. The body-fitted "
        "finite-volume channel converges at second order. With the slab surfaces through cell "
        "centres (immersed_centred) the outermost covered cells are centred on the surfaces, the "
        "fluid sees the true walls and the profile is exact to the solver tolerance (the finite-"
        "volume Laplacian is exact for a parabola), so no order is observed; its flow rate, summed "
        "over the cells inside the gap, is then the trapezoidal rule with its (h/H)^2 error. The run times of these small cases "
        "(at most a few hundred cells) are dominated by the solver's start-up.")
    order_rows = [{"method": method, **{f"{key} order": s[key]["observed_order"] for key in ERRORS},
                   "expected": s["expected_order"], "finest profile error": s["finest_profile_error"],
                   "limit": s["max_relative_error"], "passed": s["passed"]}
                  for method, s in methods.items()]
    sections = [
        "<h2>Observed orders</h2>",
        fluid_report.table(order_rows, list(order_rows[0]) if order_rows else []),
        f"<p>{html.escape(explanation)}</p>",
        fluid_report.image(plot_errors(rows), "Relative errors (profile max and L2 norms, flow rate) "
                           "against h and against solver wall time, both methods."),
        fluid_report.image(plot_profiles(cases, study), "Steady profiles against the analytic one."),
        "<h2>Cases</h2>", fluid_report.table(rows, COLUMNS),
        f"<p>ParaView files: {sum(len(v['files']) for v in vtk)} files in results/{html.escape(study_name)}/*/case/VTK.</p>",
    ]
    page = fluid_report.page(study_name, study["description"], verdict, sections)
    return page, rows, study_metrics


def main(snakemake) -> None:
    with open(snakemake.log[0], "w") as log:
        page, rows, study_metrics = build(snakemake.input.metrics, snakemake.input.vtk,
                                          snakemake.wildcards.study, snakemake.params.study)
        fluid_report.write_outputs(snakemake, page, rows, COLUMNS, study_metrics, log)


if __name__ == "__main__":
    main(snakemake)  # noqa: F821 (injected by Snakemake's script: directive)
