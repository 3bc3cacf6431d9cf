$schema: "https://json-schema.org/draft/2020-12/schema"
title: fsci workflow configuration (config/config.yaml, --config, --configfile)
type: object
additionalProperties: false
required: [studies, tools, threads, ranks, limits]
properties:
  studies:
    description: studies that `rule all` runs; each is config/studies/<name>.yaml
    type: array
    items: {type: string, pattern: "^[A-Za-z0-9_-]+$"}
    minItems: 1
    uniqueItems: true
  tools:
    type: object
    additionalProperties: false
    required: [fsci_transfer, fsci_solid, fsci_coupled_solid, ompi_server, blockmesh,
               openfoam_project_dir, openfoam_bin_dir, openfoam_user_lib_dir, openfoam_user_bin_dir]
    properties:
      fsci_transfer:
        description: the transfer_lib command line tool (relative to the working directory or absolute)
        type: string
        minLength: 1
      fsci_solid:
        description: the deal.II solid application
        type: string
        minLength: 1
      fsci_coupled_solid:
        description: the solid side of a coupled run, with the coupler's Picard loop
        type: string
        minLength: 1
      ompi_server:
        description: Open MPI's name server, which coupled runs over MPI ports need
        type: string
        minLength: 1
      openfoam_bin_dir:
        description: directory of Debian's OpenFOAM applications
        type: string
        minLength: 1
      openfoam_user_lib_dir:
        description: FOAM_USER_LIBBIN, where make build puts libfictitiousDomain.so
        type: string
        minLength: 1
      openfoam_user_bin_dir:
        description: FOAM_USER_APPBIN, where make build puts fictitiousDomainFoam
        type: string
        minLength: 1
      blockmesh:
        type: string
        minLength: 1
      openfoam_project_dir:
        description: WM_PROJECT_DIR for Debian's OpenFOAM binaries
        type: string
        minLength: 1
  threads:
    description: the one place thread counts live; rules pass them on as `threads:`
    type: object
    additionalProperties: false
    required: [transfer, mesh]
    properties:
      transfer: {type: integer, minimum: 1, maximum: 256}
      mesh: {type: integer, minimum: 1, maximum: 256}
  ranks:
    description: the one place MPI rank counts live; rules pass them on as `threads:`
    type: object
    additionalProperties: false
    required: [fluid, solid]
    properties:
      fluid: {type: integer, minimum: 1, maximum: 4096}
      solid: {type: integer, minimum: 1, maximum: 4096}
  limits:
    type: object
    additionalProperties: false
    required: [transfer_timeout_seconds, fluid_timeout_seconds, solid_timeout_seconds]
    properties:
      fluid_timeout_seconds:
        description: an OpenFOAM case still running after this is stopped and reported as failed
        type: number
        exclusiveMinimum: 0
      solid_timeout_seconds:
        description: an fsci-solid case still running after this is stopped and reported as failed
        type: number
        exclusiveMinimum: 0
      transfer_timeout_seconds:
        description: a case still running after this is stopped and reported as failed
        type: number
        exclusiveMinimum: 0
