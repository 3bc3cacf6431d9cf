# Defaults for every run. Override a key with `--config`, e.g.
#   snakemake --cores 2 --config 'tools={fsci_transfer: /tmp/build/transfer_lib/cli/fsci-transfer}'
#   snakemake --cores 2 --config 'studies=[transfer_convergence]'
# Snakemake reads nested --config values as strings, so nested numbers (threads, limits) go
# through a file: `--configfile my.yaml` with only the keys to change, or `--set-threads`.
# Every key is checked against workflow/schemas/config.schema.yaml before any rule runs.

# Studies that `snakemake` (rule all) runs; `snakemake all_studies` runs every file in config/studies/.
studies: [transfer_convergence, poiseuille_immersed]

tools:
  # Relative paths are taken from the working directory (the repository root);
  # ${FSCI_BUILD_DIR} is the build directory (`build` unless make says otherwise).
  fsci_transfer: ${FSCI_BUILD_DIR}/transfer_lib/cli/fsci-transfer
  fsci_solid: ${FSCI_BUILD_DIR}/solid_dealii/fsci-solid
  # The solid of a coupled run and the coupler (fluid: fictitiousDomainFoam below).
  fsci_coupled_solid: ${FSCI_BUILD_DIR}/coupler/solid_driver/fsci-coupled-solid
  ompi_server: /usr/bin/ompi-server
  blockmesh: /usr/bin/blockMesh
  openfoam_project_dir: /usr/share/openfoam
  # Debian's OpenFOAM applications (pimpleFoam, decomposePar, foamToVTK, gmshToFoam, ...).
  openfoam_bin_dir: /usr/bin
  # What `make build` compiles with wmake: libfictitiousDomain.so and fictitiousDomainFoam.
  openfoam_user_lib_dir: ${FSCI_BUILD_DIR}/openfoam/lib
  openfoam_user_bin_dir: ${FSCI_BUILD_DIR}/openfoam/bin

# Threads per job. The transfer rule passes its `threads:` to the tool as --threads,
# so this is the one place the thread count of a case is set.
threads:
  transfer: 2
  mesh: 1

# The one place MPI rank counts live. A fluid case with more than one rank gets a
# decomposeParDict with this many subdomains and runs `mpirun -np N <solver> -parallel`; a solid
# case runs `mpirun -np N fsci-solid`. Rules pass it on as their `threads:`, so the scheduler
# counts every rank as a core.
ranks:
  fluid: 1
  solid: 1

limits:
  transfer_timeout_seconds: 600
  fluid_timeout_seconds: 1800
  solid_timeout_seconds: 1800
