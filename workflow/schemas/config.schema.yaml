$schema: "https://json-schema.org/draft/2020-12/schema"
description: grainbreak configuration (config/config.yaml)
type: object
additionalProperties: false
required: [paper_constants, choices, parameter_sets]
definitions:
  positive: {type: number, exclusiveMinimum: 0}
  nonnegative: {type: number, minimum: 0}
properties:
  paper_constants:
    type: object
    additionalProperties: false
    required: [R, C_N, C_S, M_C, mu_s]
    properties:
      R: {$ref: "#/definitions/positive", description: "disc radius, m"}
      C_N: {$ref: "#/definitions/positive", description: "tensile strength, N"}
      C_S: {$ref: "#/definitions/positive", description: "brittle shear strength, N"}
      M_C: {$ref: "#/definitions/positive", description: "moment strength, N*m"}
      mu_s: {$ref: "#/definitions/nonnegative", description: "sliding friction"}
  choices:
    type: object
    additionalProperties: false
    required: [mu_m, kL_over_k2s, muL_sigmaL, theta_b_energy, broken_contact_tension]
    properties:
      mu_m: {$ref: "#/definitions/nonnegative"}
      kL_over_k2s: {$ref: "#/definitions/positive"}
      muL_sigmaL: {$ref: "#/definitions/nonnegative"}
      theta_b_energy: {enum: [paper_38, all_contacts]}
      broken_contact_tension: {enum: [spring, none]}
  parameter_sets:
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      additionalProperties: false
      required: [k2s]
      properties:
        alpha: {$ref: "#/definitions/positive"}
        beta: {$ref: "#/definitions/positive"}
        kL_over_k2s: {$ref: "#/definitions/positive"}
        R: {$ref: "#/definitions/positive"}
        k1n: {$ref: "#/definitions/positive"}
        k1s: {$ref: "#/definitions/positive"}
        k1m: {$ref: "#/definitions/positive"}
        k2n: {$ref: "#/definitions/positive"}
        k2s: {$ref: "#/definitions/positive"}
        k2m: {$ref: "#/definitions/positive"}
        kL: {$ref: "#/definitions/positive"}
        mu_s: {$ref: "#/definitions/nonnegative"}
        mu_m: {$ref: "#/definitions/nonnegative"}
        muL_sigmaL: {$ref: "#/definitions/nonnegative"}
        C_N: {$ref: "#/definitions/positive"}
        C_S: {$ref: "#/definitions/positive"}
        M_C: {$ref: "#/definitions/positive"}
  studies:
    type: object
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties:
      type: object
      required: [base, vary]
      properties:
        base: {type: string}
        vary: {type: object, minProperties: 1, maxProperties: 2}
        route: {enum: [closed, events, incremental]}
        plot: {enum: [lines, map, force_displacement, stress_strain]}
        chunks: {type: integer, minimum: 1}
        dmax_over_delta_b: {type: number, exclusiveMinimum: 1}
        steps: {type: integer, minimum: 1}
  benchmarks:
    type: object
    additionalProperties: false
    properties:
      stress_test_n: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0}
      throughput_n: {type: integer, minimum: 1}
  crosscheck:
    type: object
    additionalProperties: false
    properties:
      parameter_set: {type: string}
      dmax_over_delta_b: {type: number, exclusiveMinimum: 1, maximum: 10}
      loading_steps: {type: integer, minimum: 1000}
      checks: {type: integer, minimum: 10}
      relax_steps: {type: integer, minimum: 0}
      timestep_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.1}
      cundall_damping: {type: number, exclusiveMinimum: 0, maximum: 1}
      density: {type: number, exclusiveMinimum: 0}
      solver_steps: {type: integer, minimum: 10}
      rate_check: {type: boolean}
      scaling_factor: {type: number, minimum: 0}
  solver:
    type: object
    additionalProperties: false
    properties:
      rotations: {enum: [free, locked]}
      steps: {type: integer, minimum: 1, maximum: 100000}
      dmax_over_delta_b: {type: number, exclusiveMinimum: 1, maximum: 10}
  sec3:
    type: object
    additionalProperties: false
    properties:
      contacts_per_particle: {type: integer, minimum: 1}
      cell_area:
        oneOf:
          - {const: hexagonal}
          - {type: number, exclusiveMinimum: 0}
      stiffness_in_56: {enum: [current, k2]}
      tangential_from: {enum: ["4-3", "1-3", mean]}
      eps1_sign: {enum: [literal, expansion_positive]}
  figures:
    type: object
    properties:
      fig6: &sec3fig
        type: object
        additionalProperties: false
        required: [parameter_sets]
        properties:
          parameter_sets: {type: array, minItems: 1, items: {type: string}}
      fig7: *sec3fig
      fig5:
        type: object
        additionalProperties: false
        required: [parameter_set]
        properties:
          parameter_set: {type: string}
          delta_max_over_delta_b: {type: number, exclusiveMinimum: 1, maximum: 10}
