"""The fluid benchmark of `make bench` (figures, not tests): the cost per cell
and time step of fictitiousDomainFoam with an immersed body against Debian's
plain pimpleFoam on the same mesh, and the share of a step that recomputing
chi and u_s for a moving body takes.

The case: a 2D channel [0, 2] x [0, 1], periodic in x, no-slip walls in y,
nu = 0.01 m^2/s, driven by a uniform body force (1 0 0) m/s^2, started from a
sinusoidal perturbation so that every solve has work to do; a cylinder of
radius 0.15 at (0.6, 0.5) (gmsh triangles of the cell size) as the immersed
body. Three runs on the same blockMesh mesh, each repeated, in two settings of
the linear solvers:
  - pimpleFoam, no body;
  - fictitiousDomainFoam, the cylinder fixed;
  - fictitiousDomainFoam, the cylinder moving with (0.05 0 0) m/s, so chi and
    u_s are recomputed (transfer_lib's update_points and projection) every step.
"fixed_iterations": a fixed number of iterations (minIter = maxIter,
tolerance 0), so that the three runs do the same solver work per step and
the differences are the method's overhead, not a different flow's
convergence; "converged": p and U to 1e-8, as a production run. A step's
time is the CPU time (OpenFOAM's ExecutionTime) between the end of the
warm-up steps and the last step, divided by the steps; the least disturbed
(smallest) of the repeats counts. The move's time is measured inside the
fvOption (its debug switch prints the CPU time of each move: transfer_lib's
update_points, chi, u_s and the overlap check).

Written: one JSON object per measurement to the output (results/bench/
fluid.jsonl), with the machine, the load average before and after, the mesh
size, the times and the ratio or share; a table on stdout.
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

BLOCK_MESH = "/usr/bin/blockMesh"
PIMPLE_FOAM = "/usr/bin/pimpleFoam"
LENGTH, HEIGHT, THICKNESS = 2.0, 1.0, 0.01
CYLINDER_CENTRE, CYLINDER_RADIUS = (0.6, 0.5), 0.15
TIME_STEP = 0.002
PRESSURE_ITERATIONS, VELOCITY_ITERATIONS = 20, 3
RATIO_TARGET, SHARE_TARGET = 1.2, 0.10

HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    object      {name};
}}
"""


def write(path, cls, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER.format(cls=cls, name=path.name) + text)


def linear_solvers(converged):
    """Fixed iteration counts (the same work in every run), or converged to
    1e-8 (a production run's settings)."""
    if converged:
        controls = {"p": "tolerance 1e-8; relTol 0;", "U": "tolerance 1e-8; relTol 0;"}
    else:
        controls = {
            name: f"tolerance 0; relTol 0; minIter {iterations}; maxIter {iterations};"
            for name, iterations in (("p", PRESSURE_ITERATIONS), ("U", VELOCITY_ITERATIONS))
        }
    return f"""solvers
{{
    "(p|pFinal)" {{ solver PCG; preconditioner DIC; {controls["p"]} }}
    "(U|UFinal)" {{ solver PBiCGStab; preconditioner DILU; {controls["U"]} }}
}}
"""


def write_case(case, cells_x, cells_y, steps, body_motion, converged):
    """All dictionaries; body_motion None: no body (pimpleFoam)."""
    write(
        case / "system" / "blockMeshDict",
        "dictionary",
        f"""scale 1;
vertices ((0 0 0) ({LENGTH} 0 0) ({LENGTH} {HEIGHT} 0) (0 {HEIGHT} 0)
          (0 0 {THICKNESS}) ({LENGTH} 0 {THICKNESS}) ({LENGTH} {HEIGHT} {THICKNESS}) (0 {HEIGHT} {THICKNESS}));
blocks (hex (0 1 2 3 4 5 6 7) ({cells_x} {cells_y} 1) simpleGrading (1 1 1));
boundary
(
    left {{ type cyclic; neighbourPatch right; faces ((0 4 7 3)); }}
    right {{ type cyclic; neighbourPatch left; faces ((1 2 6 5)); }}
    walls {{ type wall; faces ((0 1 5 4) (3 7 6 2)); }}
    frontAndBack {{ type empty; faces ((0 3 2 1) (4 5 6 7)); }}
);
""",
    )
    solver = "pimpleFoam" if body_motion is None else "fictitiousDomainFoam"
    libs = "" if body_motion is None else 'libs ("libfictitiousDomain.so");'
    if body_motion:
        # Prints the CPU time of every move of the body.
        libs += "\nDebugSwitches { fictitiousDomainSource 1; }"
    write(
        case / "system" / "controlDict",
        "dictionary",
        f"""application {solver};
{libs}
startFrom startTime; startTime 0; stopAt endTime;
endTime {steps * TIME_STEP:.10g}; deltaT {TIME_STEP};
writeControl timeStep; writeInterval {10 * steps};
writeFormat binary; writePrecision 12; timeFormat general; timePrecision 8;
runTimeModifiable false;
""",
    )
    write(
        case / "system" / "fvSchemes",
        "dictionary",
        """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""",
    )
    write(
        case / "system" / "fvSolution",
        "dictionary",
        linear_solvers(converged)
        + """PIMPLE { momentumPredictor yes; nOuterCorrectors 1; nCorrectors 2;
         nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
""",
    )
    body = ""
    if body_motion is not None:
        body = f"""
cylinder
{{
    type            fictitiousDomainSource;
    bodyMesh        "constant/cylinder.msh";
    motion          {{ velocity ({body_motion} 0 0); }}
}}
"""
    write(
        case / "system" / "fvOptions",
        "dictionary",
        """drive
{
    type            vectorSemiImplicitSource;
    selectionMode   all;
    volumeMode      specific;
    injectionRateSuSp { U ((1 0 0) 0); }
}
"""
        + body,
    )
    write(case / "constant" / "transportProperties", "dictionary", "transportModel Newtonian;\nnu 0.01;\n")
    write(case / "constant" / "turbulenceProperties", "dictionary", "simulationType laminar;\n")
    write(
        case / "0" / "p",
        "volScalarField",
        """dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField { "(left|right)" { type cyclic; } walls { type zeroGradient; } frontAndBack { type empty; } }
""",
    )
    # A smooth perturbation: u = sin(pi y) (1 + 0.1 sin(pi x)), v = 0.05 sin(pi x) sin(pi y).
    x = (np.tile(np.arange(cells_x), cells_y) + 0.5) * LENGTH / cells_x
    y = (np.repeat(np.arange(cells_y), cells_x) + 0.5) * HEIGHT / cells_y
    u = np.sin(np.pi * y) * (1 + 0.1 * np.sin(np.pi * x))
    v = 0.05 * np.sin(np.pi * x) * np.sin(np.pi * y)
    values = "\n".join(f"({a:.8g} {b:.8g} 0)" for a, b in zip(u, v))
    write(
        case / "0" / "U",
        "volVectorField",
        f"""dimensions [0 1 -1 0 0 0 0];
internalField nonuniform List<vector> {u.size}
(
{values}
);
boundaryField {{ "(left|right)" {{ type cyclic; }} walls {{ type noSlip; }} frontAndBack {{ type empty; }} }}
""",
    )


def write_cylinder(path, mesh_size):
    import gmsh

    gmsh.initialize(["-noenv"])
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("cylinder")
        gmsh.model.occ.addDisk(*CYLINDER_CENTRE, 0.0, CYLINDER_RADIUS, CYLINDER_RADIUS)
        gmsh.model.occ.synchronize()
        gmsh.model.addPhysicalGroup(2, [1], 1)
        gmsh.option.setNumber("Mesh.MeshSizeMin", mesh_size)
        gmsh.option.setNumber("Mesh.MeshSizeMax", mesh_size)
        gmsh.model.mesh.generate(2)
        gmsh.write(str(path))
    finally:
        gmsh.finalize()


def run(command, case, environment):
    result = subprocess.run(
        command, cwd=case, env={**environment, "PWD": str(case)}, capture_output=True, text=True
    )
    log = result.stdout + result.stderr
    (case / f"log.{Path(command[0]).name}").write_text(log)
    if result.returncode != 0:
        sys.exit(f"{command[0]} failed in {case}:\n{log[-3000:]}")
    return log


def seconds_per_step(log, warmup):
    """CPU time per step after the warm-up steps, from ExecutionTime."""
    times = [float(t) for t in re.findall(r"^ExecutionTime = (\S+) s", log, flags=re.MULTILINE)]
    if len(times) <= warmup:
        sys.exit(f"only {len(times)} steps in the log")
    return (times[-1] - times[warmup - 1]) / (len(times) - warmup)


def seconds_per_move(log, warmup):
    """Mean CPU time of moving the body (chi and u_s) after the warm-up."""
    moves = [float(t) for t in re.findall(r"moved the body \(chi and u_s\) in (\S+) s", log)]
    if len(moves) <= warmup:
        sys.exit(f"only {len(moves)} moves in the log")
    return float(np.mean(moves[warmup:]))


def load_average():
    return float(Path("/proc/loadavg").read_text().split()[0])


RUNS = {"pimpleFoam": None, "fixed": 0, "moving": 0.05}
LABELS = {
    "pimpleFoam": "pimpleFoam, no body",
    "fixed": "fictitiousDomainFoam, fixed body",
    "moving": "fictitiousDomainFoam, moving body",
}


def measure(scratch, environment, solver, arguments, converged):
    """The least disturbed seconds per step of every run, and of the moving
    run the seconds per move in that repeat."""
    cells_x, cells_y = arguments.cells
    mode = "converged" if converged else "fixed_iterations"
    for name, motion in RUNS.items():
        case = scratch / mode / name
        write_case(case, cells_x, cells_y, arguments.steps, motion, converged)
        run([BLOCK_MESH], case, environment)
        if motion is not None:
            write_cylinder(case / "constant" / "cylinder.msh", LENGTH / cells_x)
    best, move = {}, None
    for repeat in range(arguments.repeats):
        for name, motion in RUNS.items():
            case = scratch / mode / name
            command = [PIMPLE_FOAM] if motion is None else [str(solver)]
            log = run(command, case, environment)
            seconds = seconds_per_step(log, arguments.warmup)
            if seconds < best.get(name, np.inf):
                best[name] = seconds
                if name == "moving":
                    move = seconds_per_move(log, arguments.warmup)
            print(f"  {mode:>16} {name:>10} repeat {repeat + 1}: {1e3 * seconds:.2f} ms per step", flush=True)
    return best, move


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cells", type=int, nargs=2, default=(200, 100), metavar=("X", "Y"))
    parser.add_argument("--steps", type=int, default=40)
    parser.add_argument("--warmup", type=int, default=8)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--machine", default="")
    parser.add_argument("--output", type=Path, required=True)
    arguments = parser.parse_args()
    cells_x, cells_y = arguments.cells
    cells = cells_x * cells_y
    environment = dict(os.environ)
    solver = Path(environment["FOAM_USER_APPBIN"]) / "fictitiousDomainFoam"
    if not solver.is_file():
        sys.exit(f"{solver} does not exist: run 'make build' first")

    records = []
    table = []
    with tempfile.TemporaryDirectory(prefix="fsci-fluid-bench-") as scratch:
        for converged in (False, True):
            load_start = load_average()
            best, move = measure(Path(scratch), environment, solver, arguments, converged)
            load_end = load_average()
            mode = "converged" if converged else "fixed_iterations"
            common = {
                "machine": arguments.machine,
                "load_average_start": load_start,
                "load_average_end": load_end,
                "cells": cells,
                "mesh": f"{cells_x} x {cells_y} x 1 (2D)",
                "steps_timed": arguments.steps - arguments.warmup,
                "repeats": arguments.repeats,
                "linear_solvers": (
                    "p and U to 1e-8 (absolute)"
                    if converged
                    else f"fixed: p {PRESSURE_ITERATIONS}, U {VELOCITY_ITERATIONS} iterations"
                ),
            }
            ratio = best["fixed"] / best["pimpleFoam"]
            share = move / best["moving"]
            records.append(
                {
                    "measurement": "fixed_body_vs_pimpleFoam",
                    "solver_mode": mode,
                    **common,
                    "seconds_per_step_pimpleFoam": best["pimpleFoam"],
                    "seconds_per_step_fictitiousDomainFoam": best["fixed"],
                    "microseconds_per_cell_step_pimpleFoam": 1e6 * best["pimpleFoam"] / cells,
                    "microseconds_per_cell_step_fictitiousDomainFoam": 1e6 * best["fixed"] / cells,
                    "ratio": ratio,
                    "target": RATIO_TARGET,
                    "met": ratio <= RATIO_TARGET,
                }
            )
            records.append(
                {
                    "measurement": "moving_body_recompute_share",
                    "solver_mode": mode,
                    **common,
                    "seconds_per_step_moving_body": best["moving"],
                    "seconds_per_move": move,
                    "share": share,
                    "target": SHARE_TARGET,
                    "met": share <= SHARE_TARGET,
                }
            )
            table.append((mode, best, move, ratio, share, load_start, load_end))

    arguments.output.parent.mkdir(parents=True, exist_ok=True)
    with open(arguments.output, "w") as output:
        for record in records:
            output.write(json.dumps(record) + "\n")

    print()
    print(f"fluid benchmark: {cells} cells ({cells_x} x {cells_y}, 2D)")
    print("| linear solvers | run | ms per step | µs per cell-step |")
    print("| --- | --- | ---: | ---: |")
    for mode, best, move, ratio, share, load_start, load_end in table:
        for name in RUNS:
            print(f"| {mode} | {LABELS[name]} | {1e3 * best[name]:.2f} | {1e6 * best[name] / cells:.3f} |")
    for mode, best, move, ratio, share, load_start, load_end in table:
        print(
            f"{mode} (load {load_start:.1f} -> {load_end:.1f}): fixed body / pimpleFoam {ratio:.3f} "
            f"(target <= {RATIO_TARGET}: {'met' if ratio <= RATIO_TARGET else 'NOT met'}); "
            f"moving chi and u_s {1e3 * move:.2f} ms = {100 * share:.1f} % of a step "
            f"(target <= {100 * SHARE_TARGET:.0f} %: {'met' if share <= SHARE_TARGET else 'NOT met'})"
        )
    print(f"written: {arguments.output}")


if __name__ == "__main__":
    main()
