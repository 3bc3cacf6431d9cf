"""The fields of one fluid case for ParaView (rule fluid_vtk): foamToVTK writes
<case>/VTK/ (VTU files and a .vtm.series per time); vtk.json lists them. A case that wrote no
fields, or a failing foamToVTK, gives an empty list and the reason, not a failed job."""

import json
from pathlib import Path

import fluid_case


def convert(case_dir: Path, tools: dict, timeout: float, log) -> dict:
    if not (case_dir / "constant" / "polyMesh").is_dir():
        return {"files": [], "reason": f"no mesh in {case_dir}"}
    environment = fluid_case.openfoam_environment(tools)
    command = [str(Path(tools["openfoam_bin_dir"]) / "foamToVTK")]
    status, seconds = fluid_case.run_application(command, case_dir, environment, timeout, log)
    files = sorted(str(path) for path in (case_dir / "VTK").rglob("*") if path.is_file()) \
        if (case_dir / "VTK").is_dir() else []
    reason = "converted" if status == 0 else f"foamToVTK exit code {status} (see {case_dir}/log.foamToVTK)"
    return {"files": files, "reason": reason, "wall_seconds": seconds}


def main(snakemake) -> None:
    case_dir = Path(snakemake.input.metrics).parent / "case"
    with open(snakemake.log[0], "w") as log:
        listing = convert(case_dir, snakemake.params.tools, snakemake.params.timeout, log)
        print(f"{len(listing['files'])} files: {listing['reason']}", file=log)
    Path(snakemake.output.listing).write_text(json.dumps(listing, indent=2) + "\n")


if __name__ == "__main__":
    main(snakemake)  # noqa: F821 (injected by Snakemake's script: directive)
