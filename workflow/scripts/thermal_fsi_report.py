"""Report of a thermal_fsi study from the cases' metrics.json files: the slab's surface
temperatures against the series resistance (observed order, error against h and run time)
and the block's free expansion, with every error against its tolerance; summary.csv and the
study-level metrics.json."""

import fluid_report
import fluid_validation_report as validation
import thermal_fsi as kind

LABELS = {"surface_temperature_error": "slab surface temperature / drop"}
COLUMNS = ["case", "h", "cells", "steps", "iterations_per_step", "solver_seconds",
           "force_conservation_defect_max", *kind.ERRORS, "stable", "reason"]


def case_row(case: dict, study: dict) -> dict:
    coupling = case.get("coupling") or {}
    return {"case": case["case"], "h": kind.cell_size(study, case["case"]), "cells": case.get("cells"),
            "steps": coupling.get("steps"), "iterations_per_step": coupling.get("iterations_per_step"),
            "solver_seconds": (case.get("wall_seconds") or {}).get("coupled"),
            "force_conservation_defect_max": coupling.get("force_conservation_defect_max"),
            **{error: case.get(error) for error in kind.ERRORS},
            "stable": bool(case.get("stable")), "reason": case.get("reason", "")}


def build(metrics_paths, study_name: str, study: dict):
    cases = fluid_report.read_metrics(metrics_paths)
    rows = [case_row(case, study) for case in cases]
    references = study["references"]
    slab_rows = [row for row in rows if row["case"].startswith("slab_")]
    order, failures = validation.order_check(
        slab_rows, "surface_temperature_error", study["report"]["fit_points"],
        references["expected_order"]["surface_temperature_error"], references["order_tolerance"],
        references["max_relative_error"]["surface_temperature_error"])
    failures = [f"surface_temperature_error: {failure}" for failure in failures]
    failures += validation.failed_cases_check(rows)
    # The surface error's limit is on the finest slab case (order_check), the others' on
    # every case.
    limits = [{"error": "surface_temperature_error", "checked": order["finest"],
               "limit": references["max_relative_error"]["surface_temperature_error"],
               "over": "the finest slab case"}]
    for error, limit in references["max_relative_error"].items():
        if error == "surface_temperature_error":
            continue
        values = [row[error] for row in rows if row[error] is not None]
        worst = max(values) if values else None
        if worst is None or worst > limit:
            failures.append(f"{error}: largest {worst} above {limit}")
        limits.append({"error": error, "checked": worst, "limit": limit, "over": "every case (largest)"})
    checks = {"errors": {"surface_temperature_error": order}, "passed": not failures, "failures": failures}
    metrics = validation.study_metrics(study_name, study, rows, checks,
                                       {"convergence": checks["errors"], "tolerances": limits})
    sections = [
        "<h2>Slab: observed order</h2>", validation.order_table(checks),
        "<p>Conduction through a solid slab between two fluid layers at rest, walls at T_hot and "
        "T_cold, against the series resistance. The slab's surfaces lie on fluid cell faces, where "
        "the cell-wise constraint puts the fluid's walls half a cell off: first order; the mid-plane "
        "is exact by symmetry. The solid carries the excess conductivity k_s - k_f.</p>",
        fluid_report.image(validation.plot_convergence(slab_rows, ["surface_temperature_error"],
                                                       checks, LABELS),
                           "Slab surface temperature error against h and against the coupled run's wall time."),
        "<h2>Every error against its tolerance</h2>",
        fluid_report.table(limits, ["error", "checked", "limit", "over"]),
        "<p>The block: a square heated through the fluid (walls and fluid at T_hot, the block at "
        "T_cold, held only against rigid motion) reaches T_hot and the plane-strain free expansion "
        "(1 + nu) alpha (T_hot - T_cold) of its sides.</p>",
    ]
    page = fluid_report.page_with_cases(study_name, study["description"], metrics["verdict"], sections, rows,
                                        ["case", "h", "cells", "steps", "iterations_per_step", "solver_seconds",
                                         *kind.ERRORS, "stable"])
    return page, rows, metrics


if __name__ == "__main__":
    fluid_report.run_report(snakemake, build, COLUMNS)  # noqa: F821 (injected by Snakemake's script: directive)
