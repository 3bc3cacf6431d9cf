"""One case of a coupled study (rule coupled_case): run the coupled case driver on the case's
scene, add the study's own measurements (its module's case_metrics) and write metrics.json.

A failed run, and measurements that fail on what the run wrote, are recorded in metrics.json
(stable: false and the reason); the job itself succeeds so the sweep goes on.
"""

import signal
import sys
import traceback
from pathlib import Path

import coupled_case
from fluid_run_case import finish_case


def run(scene: dict, study_name: str, study: dict, case: str, analysis: str, output: Path,
        tools: dict, ranks: dict, timeout: float, log) -> dict:
    case_dir = output.parent / "fluid"
    try:
        metrics = coupled_case.run_coupled_case(scene, case_dir, tools, ranks, timeout, log)
    except Exception as error:  # noqa: BLE001 (the driver's own failure is the case's verdict)
        print(traceback.format_exc(), file=log)
        metrics = {"stable": False, "reason": f"driver failed: {type(error).__name__}: {error}",
                   "ranks": ranks, "cells": None, "wall_seconds": {"total": 0.0},
                   "coupling": {}}
    return finish_case(metrics, study_name, case, analysis, scene, case_dir, study, output, log)


def main(snakemake) -> None:
    # Snakemake stops a job with SIGTERM: exit through the driver's cleanup, which ends both
    # programs too.
    signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(128 + signum))
    with open(snakemake.log[0], "w") as log:
        run(snakemake.params.scene, snakemake.wildcards.study, snakemake.params.study,
            snakemake.wildcards.case, snakemake.params.analysis, Path(snakemake.output.metrics),
            snakemake.params.tools, snakemake.params.ranks, snakemake.params.timeout, log)


if __name__ == "__main__":
    main(snakemake)  # noqa: F821 (injected by Snakemake's script: directive)
