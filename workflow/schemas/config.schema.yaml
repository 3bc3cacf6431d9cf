$schema: "https://json-schema.org/draft/2020-12/schema"
title: fsci workflow configuration (config/config.yaml, --config, --configfile)
type: object
additionalProperties: false
required: [studies, tools, threads, limits]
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
    required: [fsci_transfer, blockmesh, openfoam_project_dir]
    properties:
      fsci_transfer:
        description: the transfer_lib command line tool (relative to the working directory or absolute)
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
  limits:
    type: object
    additionalProperties: false
    required: [transfer_timeout_seconds]
    properties:
      transfer_timeout_seconds:
        description: a case still running after this is stopped and reported as failed
        type: number
        exclusiveMinimum: 0
