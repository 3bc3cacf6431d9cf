"""Rule fracture_flow_walls: the wall body mesh of one fracture case and its aperture
statistics (JSON)."""

import json

import fracture_flow


def main(snakemake) -> None:
    with open(snakemake.log[0], "w") as log:
        apertures = fracture_flow.write_walls(snakemake.params.study, snakemake.wildcards.case,
                                              snakemake.output.mesh)
        with open(snakemake.output.apertures, "w") as stream:
            json.dump(apertures, stream, indent=2)
        print(f"{snakemake.output.mesh}: apertures {apertures}", file=log)


if __name__ == "__main__":
    main(snakemake)  # noqa: F821 (injected by Snakemake's script: directive)
