$schema: "https://json-schema.org/draft/2020-12/schema"
title: fsci study file (config/studies/<study>.yaml)
description: >
  One study = one parameter sweep and its report. `kind` selects the rules that
  run it and the schema of the keys it may hold: workflow/schemas/studies/<kind>.schema.yaml.
  An unknown kind, or an unknown or ill-typed key of the kind, is an error.
type: object
required: [kind]
properties:
  kind:
    type: string
    pattern: "^[a-z0-9_]+$"
