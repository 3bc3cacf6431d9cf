"""One case of a fluid study (rule fluid_case): run the case driver on the case's spec, add
the study's own measurements (its analysis module's case_metrics) and write metrics.json.

A failed run, and an analysis that fails on what the run wrote, are recorded in metrics.json
(stable: false and the reason); the job itself succeeds so the sweep goes on.
"""

import importlib
import signal
import sys
import traceback
from pathlib import Path

import fluid_case


def run(spec: dict, study_name: str, study: dict, case: str, analysis: str | None,
        output: Path, tools: dict, ranks: int, timeout: float, log) -> dict:
    case_dir = output.parent / "case"
    try:
        metrics = fluid_case.run_case(spec, case_dir, tools, ranks, timeout, log)
    except fluid_case.CaseSpecError:
        raise
    except Exception as error:  # noqa: BLE001 (the driver's own failure is the case's verdict)
        print(traceback.format_exc(), file=log)
        metrics = {"stable": False, "reason": f"driver failed: {type(error).__name__}: {error}",
                   "ranks": ranks, "steps": 0, "cells": None, "case_dir": str(case_dir),
                   "wall_seconds": {"mesh": 0.0, "decompose": 0.0, "solver": 0.0,
                                    "reconstruct": 0.0, "total": 0.0},
                   "bodies": {}, "spec": spec}
    return finish_case(metrics, study_name, case, analysis, metrics["spec"], case_dir, study, output, log)


def finish_case(metrics: dict, study_name: str, case: str, analysis: str | None, description: dict,
                case_dir: Path, study: dict, output: Path, log) -> dict:
    """A run's metrics with the study's own measurements (the analysis module's
    case_metrics(description, case_dir, metrics, study), description being the case's spec or
    scene), written to `output`. A failing analysis makes the case unstable with the reason."""
    metrics = {"study": study_name, "case": case, **metrics}
    if analysis and metrics["stable"]:
        try:
            extra = importlib.import_module(analysis).case_metrics(description, case_dir, metrics, study)
            metrics.update(extra)
        except Exception as error:  # noqa: BLE001 (any failure is the case's verdict)
            print(traceback.format_exc(), file=log)
            metrics["stable"] = False
            metrics["reason"] = f"analysis failed: {type(error).__name__}: {error}"
    fluid_case.write_metrics(metrics, output)
    print(f"{output}: stable {metrics['stable']} ({metrics['reason']})", file=log, flush=True)
    return metrics


def main(snakemake) -> None:
    # Snakemake stops a job with SIGTERM: exit through the driver's cleanup, which ends the
    # running OpenFOAM application too.
    signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(128 + signum))
    with open(snakemake.log[0], "w") as log:
        run(snakemake.params.spec, snakemake.wildcards.study, snakemake.params.study,
            snakemake.wildcards.case, snakemake.params.analysis, Path(snakemake.output.metrics),
            snakemake.params.tools, snakemake.params.ranks, snakemake.params.timeout, log)


if __name__ == "__main__":
    main(snakemake)  # noqa: F821 (injected by Snakemake's script: directive)
