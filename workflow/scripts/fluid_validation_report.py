"""What the reports of the resolution sweeps of the fluid validation studies (taylor_couette,
stokes_layer, heated_channel) share: per-error observed orders and pass/fail against the
study's references, the plot of every error against h and against the solver's wall time, and
the study-level metrics.json. The page, tables and CSV come from fluid_report."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import fluid_report  # noqa: E402
from convergence import fitted_order, pairwise_orders  # noqa: E402


def case_row(case: dict, keys: list[str], h: float) -> dict:
    """A summary row; a failed case has no errors but its h from the study file."""
    wall = case.get("wall_seconds") or {}
    return {**{key: case.get(key) for key in keys}, "case": case.get("case"), "h": h,
            "cells": case.get("cells"), "steps": case.get("steps"),
            "solver_seconds": wall.get("solver"), "total_seconds": wall.get("total"),
            "stable": bool(case.get("stable")), "reason": case.get("reason", "")}


def convergence(rows: list[dict], errors: list[str], study: dict) -> dict:
    """Observed order of each error over the stable cases (coarse to fine), with the checks
    of references.expected_order / order_tolerance / max_relative_error[error]."""
    references, fit_points = study["references"], study["report"]["fit_points"]
    ordered = sorted(rows, key=lambda row: -row["h"])
    stable = [row for row in ordered if row["stable"]]
    summary, failures = {}, []
    if len(stable) < len(ordered):
        failures.append(f"{len(ordered) - len(stable)} failed case(s)")
    for error in errors:
        h = [row["h"] for row in stable]
        values = [row[error] for row in stable]
        order = fitted_order(h, values, fit_points)
        expected = references["expected_order"][error]
        finest = stable[-1][error] if stable and stable[-1] is ordered[-1] else None
        limit = references["max_relative_error"][error]
        if order is None or order < expected - references["order_tolerance"]:
            failures.append(f"{error}: observed order {order} below {expected} - {references['order_tolerance']}")
        if finest is None or finest > limit:
            failures.append(f"{error}: finest {finest} above {limit}")
        summary[error] = {"h": h, "errors": values, "observed_order": order,
                          "pairwise_orders": pairwise_orders(h, values), "expected_order": expected,
                          "finest": finest, "max_relative_error": limit}
    return {"errors": summary, "passed": not failures, "failures": failures}


def plot_convergence(rows: list[dict], errors: list[str], orders: dict, labels: dict) -> str:
    figure, (by_size, by_time) = plt.subplots(1, 2, figsize=(12, 4.6))
    stable = sorted((row for row in rows if row["stable"]), key=lambda row: -row["h"])
    for error in errors:
        order = orders["errors"][error]["observed_order"]
        text = "n/a" if order is None else f"{order:.2f}"
        by_size.loglog([r["h"] for r in stable], [r[error] for r in stable], "o-",
                       label=f"{labels[error]}: order {text}")
        by_time.loglog([r["solver_seconds"] for r in stable], [r[error] for r in stable], "o-",
                       label=labels[error])
    by_size.set_xlabel("cell size h [m]")
    by_time.set_xlabel("solver wall time [s]")
    for axis in (by_size, by_time):
        axis.set_ylabel("relative error")
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=8)
    by_size.set_title("error against mesh size")
    by_time.set_title("error against run time")
    return fluid_report._png(figure)


def study_metrics(study_name: str, study: dict, rows: list[dict], orders: dict, extra: dict | None = None) -> dict:
    failed = [row["case"] for row in rows if not row["stable"]]
    verdict = {"passed": orders["passed"], "cases": len(rows), "failed_cases": failed,
               "summary": "all checks passed" if orders["passed"] else "; ".join(orders["failures"])}
    return {
        "study": study_name, "kind": study["kind"], "cases": len(rows),
        "stable_cases": len(rows) - len(failed), "stable": not failed,
        "reason": "all cases completed" if not failed else f"{len(failed)} case(s) failed: {', '.join(failed)}",
        "convergence": orders["errors"], "verdict": verdict, "references": study["references"],
        "total_solver_seconds": sum(row["solver_seconds"] or 0 for row in rows),
        **(extra or {}),
    }


def order_table(orders: dict) -> str:
    rows = [{"error": error, "observed order": s["observed_order"], "expected": s["expected_order"],
             "finest": s["finest"], "limit": s["max_relative_error"]} for error, s in orders["errors"].items()]
    return fluid_report.table(rows, ["error", "observed order", "expected", "finest", "limit"])


def write_outputs(snakemake, page: str, rows: list[dict], columns: list[str], metrics: dict) -> None:
    Path(snakemake.output.html).write_text(page)
    fluid_report.write_summary(rows, columns, snakemake.output.csv)
    fluid_report.write_study_metrics(metrics, snakemake.output.metrics)
