# Defaults for every run. Override a key with `--config`, e.g.
#   snakemake --cores 2 --config 'tools={fsci_transfer: /tmp/build/transfer_lib/cli/fsci-transfer}'
#   snakemake --cores 2 --config 'studies=[transfer_convergence]'
# Snakemake reads nested --config values as strings, so nested numbers (threads, limits) go
# through a file: `--configfile my.yaml` with only the keys to change, or `--set-threads`.
# Every key is checked against workflow/schemas/config.schema.yaml before any rule runs.

# Studies that `snakemake` (rule all) runs; `snakemake all_studies` runs every file in config/studies/.
studies: [transfer_convergence]

tools:
  # Relative paths are taken from the working directory (the repository root);
  # ${FSCI_BUILD_DIR} is the build directory (`build` unless make says otherwise).
  fsci_transfer: ${FSCI_BUILD_DIR}/transfer_lib/cli/fsci-transfer
  blockmesh: /usr/bin/blockMesh
  openfoam_project_dir: /usr/share/openfoam

# Threads per job. The transfer rule passes its `threads:` to the tool as --threads,
# so this is the one place the thread count of a case is set.
threads:
  transfer: 2
  mesh: 1

limits:
  transfer_timeout_seconds: 600
