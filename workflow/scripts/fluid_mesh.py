"""Fluid box meshes: fill the blockMeshDict template of
openfoam_cases/cases/box/ from the study file and run Debian's blockMesh.

2D boxes are one cell thick in z with `empty` zMin/zMax patches, which is how
OpenFOAM (and transfer_lib's reader) recognise a 2D mesh.
"""

import os
import re
import shutil
import subprocess
from pathlib import Path

PLACEHOLDER = re.compile(r"@([A-Z0-9_]+)@")


def cells_along(length: float, cell_size: float) -> int:
    """Number of cells of about `cell_size` along `length` (at least 1)."""
    if length <= 0 or cell_size <= 0:
        raise ValueError(f"fluid box: length {length} and cell size {cell_size} must be positive")
    return max(1, round(length / cell_size))


def box_placeholders(
    dim: int, lower: list[float], upper: list[float], thickness_2d: float, cell_size: float
) -> dict[str, str]:
    """Values of the template's @NAME@ placeholders for one box."""
    if dim not in (2, 3):
        raise ValueError(f"fluid box: dim must be 2 or 3, not {dim}")
    for axis in range(dim):
        if not upper[axis] > lower[axis]:
            raise ValueError(
                f"fluid box: upper[{axis}] = {upper[axis]} must exceed lower[{axis}] = {lower[axis]}"
            )
    z0 = lower[2]
    z1 = upper[2] if dim == 3 else lower[2] + thickness_2d
    counts = [cells_along(upper[axis] - lower[axis], cell_size) for axis in range(2)]
    counts.append(cells_along(z1 - z0, cell_size) if dim == 3 else 1)
    # repr() keeps every digit: the points blockMesh writes are the box itself.
    return {
        "X0": repr(float(lower[0])), "X1": repr(float(upper[0])),
        "Y0": repr(float(lower[1])), "Y1": repr(float(upper[1])),
        "Z0": repr(float(z0)), "Z1": repr(float(z1)),
        "NX": str(counts[0]), "NY": str(counts[1]), "NZ": str(counts[2]),
        "Z_PATCH_TYPE": "empty" if dim == 2 else "patch",
    }


def fill_template(template: str, values: dict[str, str]) -> str:
    """Replaces every @NAME@; a placeholder without a value, or a value
    without a placeholder, is an error (the template and the script drifted)."""
    used = set(PLACEHOLDER.findall(template))
    missing = sorted(used - set(values))
    unused = sorted(set(values) - used)
    if missing or unused:
        raise ValueError(
            f"blockMeshDict template: placeholders without a value: {missing}, "
            f"values without a placeholder: {unused}"
        )
    return PLACEHOLDER.sub(lambda match: values[match.group(1)], template)


def prepare_case(template_dir: str | Path, case_dir: str | Path, values: dict[str, str]) -> Path:
    """Copies the template case to `case_dir` and writes its blockMeshDict."""
    template_dir, case_dir = Path(template_dir), Path(case_dir)
    if case_dir.exists():
        shutil.rmtree(case_dir)
    shutil.copytree(template_dir, case_dir)
    dictionary = case_dir / "system" / "blockMeshDict"
    dictionary.write_text(fill_template(dictionary.read_text(), values))
    return case_dir


def run_blockmesh(case_dir: Path, blockmesh: str, project_dir: str, log) -> None:
    environment = dict(os.environ, WM_PROJECT_DIR=project_dir)
    completed = subprocess.run(
        [blockmesh, "-case", str(case_dir)],
        env=environment, stdout=log, stderr=subprocess.STDOUT, check=False,
    )
    if completed.returncode != 0:
        raise RuntimeError(f"{blockmesh} -case {case_dir} failed with exit code {completed.returncode}")
    if not (case_dir / "constant" / "polyMesh" / "owner").exists():
        raise RuntimeError(f"{blockmesh} wrote no constant/polyMesh in {case_dir}")


def main(snakemake) -> None:
    box = snakemake.params.fluid_box
    values = box_placeholders(
        int(snakemake.wildcards.dim), box["lower"], box["upper"], box["thickness_2d"],
        snakemake.params.cell_size,
    )
    with open(snakemake.log[0], "w") as log:
        print(f"blockMeshDict values: {values}", file=log, flush=True)
        case_dir = prepare_case(snakemake.params.template, snakemake.output.case, values)
        run_blockmesh(case_dir, snakemake.params.blockmesh, snakemake.params.project_dir, log)


if __name__ == "__main__":
    main(snakemake)  # noqa: F821 (injected by Snakemake's script: directive)
