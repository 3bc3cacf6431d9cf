"""Report of a heated_channel study from the cases' metrics.json files: the developed Nusselt
number against h (observed order) and run time; the Peclet sweep: decay rate of the bulk
temperature and decay Nusselt number against Pe with the Graetz eigenvalue (axial conduction
included) and the diffusive (lambda H = pi) and convective (lambda H = 2 Nu_oo / Pe) limits,
the outlet effectiveness and the bulk-temperature profiles; summary.csv and metrics.json."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import fluid_report  # noqa: E402
import fluid_validation_report as validation  # noqa: E402
import heated_channel  # noqa: E402
import heated_channel_analytic as analytic  # noqa: E402

ERRORS = ["nusselt_relative_error"]
LABELS = {"nusselt_relative_error": "decay Nusselt number"}
COLUMNS = ["case", "peclet", "h", "cells", "steps", "solver_seconds", "total_seconds", "nusselt",
           "reference_nusselt", "nusselt_relative_error", "decay_rate_times_gap",
           "reference_decay_rate_times_gap", "decay_rate_error", "outlet_effectiveness",
           "heat_flow_per_depth", "stable", "reason"]


def rows_of(cases: list[dict], study: dict) -> list[dict]:
    rows = []
    for case in cases:
        cells = heated_channel.layout(study, case["case"])
        row = validation.case_row(case, COLUMNS, cells["h"])
        row["peclet"], row["series"] = cells["peclet"], cells["series"]
        row["reference_decay_rate_times_gap"] = analytic.decay_rate(cells["peclet"])
        if row["stable"] and row.get("decay_rate_times_gap") is not None:
            row["decay_rate_error"] = (abs(row["decay_rate_times_gap"] - row["reference_decay_rate_times_gap"])
                                       / row["reference_decay_rate_times_gap"])
        rows.append(row)
    return rows


def peclet_summary(rows: list[dict], study: dict) -> dict:
    limit = study["references"]["max_decay_rate_error"]
    sweep = [row for row in rows if row["series"] == "peclet"]
    failures = [f"{row['case']} failed" for row in sweep if not row["stable"]]
    failures += [f"{row['case']}: decay rate error {row['decay_rate_error']:.3g} above {limit}"
                 for row in sweep if row["stable"] and row["decay_rate_error"] > limit]
    return {
        "peclet": [row["peclet"] for row in sweep],
        "decay_rate_times_gap": [row.get("decay_rate_times_gap") for row in sweep],
        "reference_decay_rate_times_gap": [row["reference_decay_rate_times_gap"] for row in sweep],
        "nusselt": [row.get("nusselt") for row in sweep],
        "outlet_effectiveness": [row.get("outlet_effectiveness") for row in sweep],
        "heat_flow_per_depth": [row.get("heat_flow_per_depth") for row in sweep],
        "max_decay_rate_error": limit, "passed": not failures, "failures": failures,
    }


def plot_transition(rows: list[dict], cases: list[dict], study: dict) -> str:
    sweep = sorted((row for row in rows if row["series"] == "peclet" and row["stable"]), key=lambda r: r["peclet"])
    pe = np.geomspace(0.1, 1000, 25)
    reference_rate = np.array([analytic.decay_rate(float(p), points=80) for p in pe])
    figure, axes = plt.subplots(2, 2, figsize=(12, 9))
    rate, nusselt, effectiveness, profiles = axes.ravel()
    rate.loglog(pe, reference_rate, "k-", label="Graetz eigenvalue (axial conduction)")
    rate.loglog(pe, np.full_like(pe, np.pi), "k:", label="diffusive limit lambda H = pi")
    rate.loglog(pe, 2 * analytic.NUSSELT_DEVELOPED / pe, "k--", label="convective limit 2 Nu_oo / Pe")
    rate.loglog([r["peclet"] for r in sweep], [r["decay_rate_times_gap"] for r in sweep], "o", label="immersed walls")
    rate.set_ylim(0.02, 10)
    rate.set_ylabel("lambda H (decay of T_w - T_b)")
    nusselt.semilogx(pe, reference_rate * pe / 2, "k-", label="Graetz eigenvalue")
    nusselt.axhline(analytic.NUSSELT_DEVELOPED, color="k", linestyle="--", label="7.5407 (Pe -> oo)")
    nusselt.semilogx([r["peclet"] for r in sweep], [r["nusselt"] for r in sweep], "o", label="immersed walls")
    nusselt.set_ylabel("decay Nusselt number lambda u_m H^2 / alpha")
    length = study["geometry"]["length_gaps"]
    effectiveness.semilogx(pe, [analytic.outlet_effectiveness(p, length, 1.0, r * p / 2)
                                for p, r in zip(pe, reference_rate)], "k--",
                           label="developed decay from the inlet: 1 - exp(-lambda L)")
    effectiveness.axhline(1.0, color="k", linestyle=":", label="diffusive limit: outlet at T_w")
    effectiveness.semilogx([r["peclet"] for r in sweep], [r["outlet_effectiveness"] for r in sweep], "o",
                           label="immersed walls")
    effectiveness.set_ylabel("(T_b,out - T_in) / (T_w - T_in)")
    for case in sorted((c for c in cases if c.get("stable") and c["case"].startswith("pe_")),
                       key=lambda c: c["parameters"]["peclet"]):
        x = np.array(case["x"]) / study["geometry"]["gap"]
        profiles.semilogy(x, np.maximum(np.array(case["theta_bulk"]), 1e-12),
                          label=f"Pe = {case['parameters']['peclet']:g}")
    profiles.set_ylim(1e-8, 2)
    profiles.set_xlabel("x / H")
    profiles.set_ylabel("(T_w - T_b) / (T_w - T_in)")
    for axis in (rate, nusselt, effectiveness):
        axis.set_xlabel("Peclet number u_m 2H / alpha")
    for axis in axes.ravel():
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=7)
    return fluid_report._png(figure)


def build(metrics_paths, study_name: str, study: dict):
    cases = fluid_report.read_metrics(metrics_paths)
    rows = rows_of(cases, study)
    nusselt_rows = [row for row in rows if row["series"] == "nusselt"]
    orders = validation.convergence(nusselt_rows, ERRORS, study)
    transition = peclet_summary(rows, study)
    checks = {"passed": orders["passed"] and transition["passed"],
              "failures": orders["failures"] + transition["failures"]}
    metrics = validation.study_metrics(study_name, study, rows, checks, {"convergence": orders["errors"]},
                                       {"peclet_sweep": transition,
                                        "developed_nusselt_reference": analytic.NUSSELT_DEVELOPED})
    sections = [
        "<h2>Developed Nusselt number</h2>", validation.order_table(orders),
        f"<p>At Pe = {study['sweep']['nusselt']['peclet']:g}, against the Graetz eigenvalue with axial "
        f"conduction ({analytic.decay_nusselt(study['sweep']['nusselt']['peclet']):.4f}; 7.5407 for "
        "Pe -> infinity). The walls sit at the centres of their outermost covered cells, so the gap "
        "is H + h wide: first order in h.</p>",
        fluid_report.image(validation.plot_convergence(nusselt_rows, ERRORS, orders, LABELS),
                           "Nusselt number error against h and against run time."),
        "<h2>From diffusive to convective transfer</h2>",
        "<p>At small Pe, conduction across the gap sets the decay of the wall-to-bulk temperature "
        "difference (lambda H = pi) and the fluid leaves at the wall temperature; at large Pe the "
        "flow carries the heat downstream (lambda H = 2 Nu / Pe) and the outlet stays cooler.</p>",
        fluid_report.image(plot_transition(rows, cases, study), "Decay rate, decay Nusselt number, outlet "
                           "effectiveness and bulk-temperature profiles against the Peclet number."),
    ]
    page = fluid_report.page_with_cases(study_name, study["description"], metrics["verdict"], sections, rows, COLUMNS)
    return page, rows, metrics


if __name__ == "__main__":
    fluid_report.run_report(snakemake, build, COLUMNS)  # noqa: F821 (injected by Snakemake's script: directive)
