"""The coupled benchmark behind `make bench` (coupler/bench/run_bench.sh): the elastic layer in
Couette flow (workflow/scripts/coupled_scenes.py) at about 5e4 fluid cells in 2D and 2e5 in 3D,
a few time steps from rest, with each acceleration scheme and both transports; per coupled
step the wall time split fluid / solid / transfer / exchange (from the coupler's diagnostics)
and the iterations. Figures, not a test: one JSON object per run into the output file, and
the table and the targets of DESIGN.md / issue 8 on stdout."""

import argparse
import io
import json
import os
import sys
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPOSITORY / "workflow" / "scripts"))

import coupled_case  # noqa: E402
import coupled_scenes  # noqa: E402

LAYER = {"length": 0.4, "height": 0.1, "width": 0.2, "layer_thickness": 0.006, "wall_velocity": 0.1,
         "fluid": {"nu": 0.01, "rho": 1000.0},
         "solid": {"youngs_modulus": 3.7e4, "poisson_ratio": 0.3, "density": 1.0e4},
         "viscous_number": 8.0}
# (dim, cells across the height, steps): 448 x 112 = 5.0e4 cells in 2D (3.2e3 solid nodes,
# 6.5e3 dofs); 128 x 32 x 64 = 2.6e5 cells... 3D kept at 112 x 28 x 56 = 1.8e5 cells.
SCENES = [(2, 112, 10), (3, 28, 4)]
SCHEMES = [("constant", {"scheme": "constant", "initial_relaxation": 0.5}),
           ("aitken", {"scheme": "aitken", "initial_relaxation": 0.5}),
           ("iqn-ils", {"scheme": "iqn-ils"})]
CONVERGENCE = {"relative_tolerance": 1e-6, "absolute_tolerance": 1e-6, "maximum_iterations": 40,
               "stop_at_maximum_iterations": False}


def tools(build_dir: Path) -> dict:
    return {"openfoam_project_dir": "/usr/share/openfoam", "openfoam_bin_dir": "/usr/bin",
            "openfoam_user_lib_dir": str(build_dir / "openfoam" / "lib"),
            "openfoam_user_bin_dir": str(build_dir / "openfoam" / "bin"),
            "fsci_coupled_solid": str(build_dir / "coupler" / "solid_driver" / "fsci-coupled-solid"),
            "ompi_server": "ompi-server"}


def record(dim: int, cells_across: int, steps: int, scheme: str, acceleration: dict, transport: str,
           scratch: Path, build_dir: Path) -> dict:
    parameters = {**LAYER, "dim": dim}
    parameters["end_time"] = steps * parameters["viscous_number"] * (LAYER["height"] / cells_across) ** 2 \
        / LAYER["fluid"]["nu"]
    scene = coupled_scenes.couette_layer_scene(
        parameters, cells_across,
        {"transport": transport, "timeout_seconds": 300.0, "acceleration": acceleration,
         "convergence": CONVERGENCE})
    case = f"d{dim}_{scheme}_{transport}"
    metrics = coupled_case.run_coupled_case(scene, scratch / case / "fluid", tools(build_dir),
                                            {"fluid": 1, "solid": 1}, 3600, io.StringIO())
    rows = coupled_case.read_diagnostics(Path(metrics.get("diagnostics_csv", scratch / "none")))
    summary = coupled_case.summarise_iterations(rows)
    accepted = summary["steps"] or 1
    parts = {key: summary[key] / accepted for key in
             ("fluid_seconds", "solid_seconds", "transfer_seconds", "exchange_seconds")}
    step = sum(parts.values())
    solid = scene["solid"]["Mesh"]["Subdivisions"]
    nodes = 1
    for count in solid:
        nodes *= count + 1
    unconverged = sum(1 for row in rows if row["verdict"] == "maximum_iterations")
    return {"case": case, "dim": dim, "fluid_cells": metrics.get("cells"), "solid_dofs": dim * nodes,
            "scheme": scheme, "transport": transport, "stable": metrics["stable"],
            "reason": metrics["reason"], "steps": summary["steps"],
            "iterations_per_step": summary["iterations_per_step"],
            "steps_at_maximum_iterations": unconverged,
            "step_s": step, "fluid_s": parts["fluid_seconds"], "solid_s": parts["solid_seconds"],
            "transfer_s": parts["transfer_seconds"], "exchange_s": parts["exchange_seconds"],
            "transfer_exchange_fraction": (parts["transfer_seconds"] + parts["exchange_seconds"]) / step
            if step else None,
            "exchange_fraction": parts["exchange_seconds"] / step if step else None,
            "force_conservation_defect_max": summary["force_conservation_defect_max"],
            "load_average": os.getloadavg()[0]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build-dir", type=Path, required=True)
    parser.add_argument("--output", type=Path, required=True)
    parser.add_argument("--scratch", type=Path, required=True)
    parser.add_argument("--machine", default="")
    parser.add_argument("--smoke", action="store_true",
                        help="one 2D scene at 16 cells across, 2 steps, IQN-ILS over files: the test of this script")
    arguments = parser.parse_args()
    runs = []
    if arguments.smoke:
        plan = [(2, 16, 2, "iqn-ils", {"scheme": "iqn-ils"}, "files")]
    else:
        plan = [(dim, cells, steps, name, acceleration, "files")
                for dim, cells, steps in SCENES for name, acceleration in SCHEMES]
        plan += [(dim, cells, steps, "iqn-ils", {"scheme": "iqn-ils"}, "mpi-ports") for dim, cells, steps in SCENES]
    arguments.output.parent.mkdir(parents=True, exist_ok=True)
    with arguments.output.open("w") as output:
        for dim, cells, steps, name, acceleration, transport in plan:
            line = {**record(dim, cells, steps, name, acceleration, transport, arguments.scratch,
                             arguments.build_dir.resolve()), "machine": arguments.machine}
            output.write(json.dumps(line) + "\n")
            output.flush()
            runs.append(line)
            print(f"{line['case']:>24}: {line['fluid_cells']} cells, {line['solid_dofs']} solid dofs, "
                  f"{line['iterations_per_step']} iterations/step, step {line['step_s']:.3g} s = fluid "
                  f"{line['fluid_s']:.3g} + solid {line['solid_s']:.3g} + transfer {line['transfer_s']:.3g} "
                  f"+ exchange {line['exchange_s']:.3g}; transfer+exchange {100 * (line['transfer_exchange_fraction'] or 0):.1f} %, "
                  f"exchange {100 * (line['exchange_fraction'] or 0):.1f} %; stable {line['stable']} {line['reason'][:80]}",
                  flush=True)
    print("targets: transfer + exchange <= 10 % of a step; exchange over MPI ports <= 2 %; "
          "IQN-ILS <= 3 iterations per step (here: the quasi-static layer, rho_s/rho_f = 10)")


if __name__ == "__main__":
    main()
