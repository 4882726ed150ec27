$schema: https://json-schema.org/draft/2020-12/schema
$comment: Generated from grainbreak.config.schema (python -m grainbreak.config.schema --write); do not edit by hand.
$defs:
  Benchmarks:
    additionalProperties: false
    description: 'results/benchmarks/: the stress test''s size, the random seed, the throughput sample, the sets.'
    properties:
      stress_test_n:
        default: 2000
        description: random parameter sets of the stress test
        minimum: 1
        title: Stress Test N
        type: integer
      seed:
        default: 0
        description: random seed
        minimum: 0
        title: Seed
        type: integer
      throughput_n:
        default: 1000000
        description: parameter sets of the vectorized throughput sample
        minimum: 1
        title: Throughput N
        type: integer
      work_precision_set:
        anyOf:
        - description: 'the set of the work-precision benchmark (default: Fig. 5''s)'
          type: string
        - type: 'null'
        default: null
        title: Work Precision Set
      fixed_step_order_set:
        anyOf:
        - description: 'a set with kinks between the solver''s nodes (default: Fig. 7''s first)'
          type: string
        - type: 'null'
        default: null
        title: Fixed Step Order Set
      stress_test_sets:
        anyOf:
        - description: 'sets given by alpha, beta, k2s that join the stress test''s edge cases (default: Fig. 5''s
            and Fig. 7''s first)'
          items:
            type: string
          minItems: 1
          type: array
        - type: 'null'
        default: null
        title: Stress Test Sets
    title: Benchmarks
    type: object
  Choices:
    additionalProperties: false
    description: 'Values the paper leaves open, gives twice or leaves ambiguous: each our named choice.'
    properties:
      mu_m:
        description: 1; moment friction coefficient
        minimum: 0.0
        title: Mu M
        type: number
      kL_over_k2s:
        description: 1; kL / k2s (our choice; the paper gives no kL)
        minimum: 0.0
        title: Kl Over K2S
        type: number
      muL_sigmaL:
        description: N/m; lateral cap per unit radius
        minimum: 0.0
        title: Mul Sigmal
        type: number
      theta_b_energy:
        description: which rotational energy enters (40)
        enum:
        - paper_38
        - all_contacts
        title: Theta B Energy
      broken_contact_tension:
        description: does a broken contact carry tension ((14))
        enum:
        - spring
        - none
        title: Broken Contact Tension
    required:
    - mu_m
    - kL_over_k2s
    - muL_sigmaL
    - theta_b_energy
    - broken_contact_tension
    title: Choices
    type: object
  Claims:
    additionalProperties: false
    description: How the claims of Sec. 4 are judged (grainbreak.audit.claims).
    properties:
      flat_tolerance_percent:
        default: 1.0
        description: a trend whose change between the paper's two sets is smaller than this (per cent) is reported
          as flat
        maximum: 100
        minimum: 0
        title: Flat Tolerance Percent
        type: number
    title: Claims
    type: object
  Crosscheck:
    additionalProperties: false
    description: 'Our DEM (LAMMPS): the base run of each paper set and the cross-check''s repeats (docs/crosscheck.md).'
    properties:
      parameter_set:
        anyOf:
        - description: 'the set of `grainbreak crosscheck` (default: the Fig. 5 set; the workflow runs every set
            of figures)'
          type: string
        - type: 'null'
        default: null
        title: Parameter Set
      dmax_over_delta_b:
        default: 1.6
        description: final push / the solver's Delta_b
        exclusiveMinimum: 1
        maximum: 10
        title: Dmax Over Delta B
        type: number
      loading_steps:
        default: 400000
        description: LAMMPS time steps from Delta = 0 to dmax
        maximum: 100000000
        minimum: 1000
        title: Loading Steps
        type: integer
      checks:
        default: 400
        description: criterion checks (recorded points) over the loading
        maximum: 1000000
        minimum: 10
        title: Checks
        type: integer
      relax_steps:
        default: 20000
        description: time steps at fixed Delta after the bonds are deleted
        maximum: 100000000
        minimum: 0
        title: Relax Steps
        type: integer
      timestep_fraction:
        default: 0.025
        description: dt / shortest period 2 pi sqrt(m / k_max)
        exclusiveMinimum: 0
        maximum: 0.1
        title: Timestep Fraction
        type: number
      cundall_damping:
        default: 0.7
        description: fix damping/cundall coefficient (forces and torques)
        exclusiveMinimum: 0
        maximum: 1
        title: Cundall Damping
        type: number
      density:
        default: 2650.0
        description: kg/m^3; the mass only sets the time scale
        exclusiveMinimum: 0
        maximum: 1000000.0
        title: Density
        type: number
      solver_steps:
        default: 400
        description: steps of the incremental solver on the same push
        maximum: 100000
        minimum: 10
        title: Solver Steps
        type: integer
      rate_check:
        default: true
        description: repeat the LAMMPS run at half the loading rate
        title: Rate Check
        type: boolean
      scaling_factor:
        default: 10.0
        description: 'repeat with every stiffness x this (0: off)'
        maximum: 1000000.0
        minimum: 0
        title: Scaling Factor
        type: number
    title: Crosscheck
    type: object
  Fig5:
    additionalProperties: false
    properties:
      parameter_set:
        description: the parameter set of Fig. 5
        title: Parameter Set
        type: string
      delta_max_over_delta_b:
        default: 1.25
        description: x-axis extent / the largest breakage displacement of the closed forms and the solver
        exclusiveMinimum: 1
        maximum: 10
        title: Delta Max Over Delta B
        type: number
    required:
    - parameter_set
    title: Fig5
    type: object
  Figures:
    additionalProperties: false
    properties:
      fig5:
        $ref: '#/$defs/Fig5'
      fig6:
        $ref: '#/$defs/Sec3Figure'
      fig7:
        $ref: '#/$defs/Sec3Figure'
    required:
    - fig5
    - fig6
    - fig7
    title: Figures
    type: object
  FitEntry:
    additionalProperties: false
    description: A curve fit inside the pipeline (results/fits/<name>/), as `grainbreak fit` does it.
    properties:
      curve:
        description: CSV file, columns Delta (m) and F (N), relative to the repository
        title: Curve
        type: string
      parameter_set:
        description: the set whose values the fixed parameters keep and the free ones start from
        title: Parameter Set
        type: string
      free:
        default:
        - k2s
        - alpha
        - beta
        description: the free parameters (model symbols or alpha, beta, kL_over_k2s)
        items:
          type: string
        minItems: 1
        title: Free
        type: array
      derive:
        default: auto
        description: 'strength set from the data''s breakage point (auto: the governing criterion''s)'
        enum:
        - auto
        - C_S
        - C_N
        - M_C
        - none
        title: Derive
      rotations:
        default: free
        description: discs free to rotate or locked
        enum:
        - free
        - locked
        title: Rotations
      broken_history:
        default: reference
        description: broken bonds' springs from the reference or unstretched at breakage
        enum:
        - reference
        - breakage
        title: Broken History
      broken_contact_tension:
        anyOf:
        - description: 'default: choices.broken_contact_tension'
          enum:
          - spring
          - none
        - type: 'null'
        default: null
        title: Broken Contact Tension
      check:
        default: profile
        description: profile check of the Jacobian intervals
        enum:
        - profile
        - none
        title: Check
    required:
    - curve
    - parameter_set
    title: FitEntry
    type: object
  PaperConstants:
    additionalProperties: false
    description: Values printed in Sec. 4 that we take as printed (units converted to SI where printed wrongly).
    properties:
      R:
        description: m; disc radius
        exclusiveMinimum: 0.0
        title: R
        type: number
      C_N:
        description: N; tensile strength
        exclusiveMinimum: 0.0
        title: C N
        type: number
      C_S:
        description: N; brittle shear strength
        exclusiveMinimum: 0.0
        title: C S
        type: number
      mu_s:
        description: 1; sliding friction coefficient
        minimum: 0.0
        title: Mu S
        type: number
      M_C:
        description: N*m; moment strength
        exclusiveMinimum: 0.0
        title: M C
        type: number
    required:
    - R
    - C_N
    - C_S
    - mu_s
    - M_C
    title: PaperConstants
    type: object
  ParameterSet:
    additionalProperties: false
    description: k2s and the ratios of Sec. 4; any model symbol may also be given directly and then wins.
    properties:
      k2s:
        description: N/m; shear stiffness after breakage
        exclusiveMinimum: 0.0
        title: K2S
        type: number
      alpha:
        anyOf:
        - description: 1; k1/k2 ratio of Sec. 4
          exclusiveMinimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: Alpha
      beta:
        anyOf:
        - description: 1; k2n/k2s ratio of Sec. 4
          exclusiveMinimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: Beta
      kL_over_k2s:
        anyOf:
        - description: 1; kL / k2s (our choice; the paper gives no kL)
          minimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: Kl Over K2S
      R:
        anyOf:
        - description: m; disc radius
          exclusiveMinimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: R
      k1n:
        anyOf:
        - description: N/m; normal stiffness before breakage
          exclusiveMinimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: K1N
      k1s:
        anyOf:
        - description: N/m; shear stiffness before breakage
          exclusiveMinimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: K1S
      k1m:
        anyOf:
        - description: N/m; rotational coefficient before breakage
          exclusiveMinimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: K1M
      k2n:
        anyOf:
        - description: N/m; normal stiffness after breakage
          exclusiveMinimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: K2N
      k2m:
        anyOf:
        - description: N/m; rotational coefficient after breakage
          exclusiveMinimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: K2M
      kL:
        anyOf:
        - description: 'N/m; lateral spring coefficient (0: no lateral support)'
          minimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: Kl
      mu_s:
        anyOf:
        - description: 1; sliding friction coefficient
          minimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: Mu S
      mu_m:
        anyOf:
        - description: 1; moment friction coefficient
          minimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: Mu M
      muL_sigmaL:
        anyOf:
        - description: N/m; lateral cap per unit radius
          minimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: Mul Sigmal
      C_N:
        anyOf:
        - description: N; tensile strength
          exclusiveMinimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: C N
      C_S:
        anyOf:
        - description: N; brittle shear strength
          exclusiveMinimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: C S
      M_C:
        anyOf:
        - description: N*m; moment strength
          exclusiveMinimum: 0.0
          type: number
        - type: 'null'
        default: null
        title: M C
    required:
    - k2s
    title: ParameterSet
    type: object
  Robustness:
    additionalProperties: false
    description: 'results/robustness/: every verdict of the errata report over the box of what the paper leaves
      open.'
    properties:
      in_report:
        default: false
        description: 'build the study with the default target and show its table in the errata report (about 0.05
          s of CPU per point; off: `snakemake -j2 robustness` builds it alone)'
        title: In Report
        type: boolean
      n:
        default: 2048
        description: 'points of the space-filling sample (Sobol: a power of 2 keeps its balance)'
        maximum: 10000000
        minimum: 2
        title: N
        type: integer
      design:
        default: sobol
        description: scrambled Sobol sequence or Latin hypercube (scipy.stats.qmc)
        enum:
        - sobol
        - lhs
        title: Design
      seed:
        default: 0
        description: random seed of the scrambling
        minimum: 0
        title: Seed
        type: integer
      chunks:
        default: 4
        description: 'jobs the sample is split into (cluster: raise it)'
        minimum: 1
        title: Chunks
        type: integer
      oat_values:
        default: 9
        description: values per continuous unknown of the one-at-a-time scan around our choices
        maximum: 1000
        minimum: 2
        title: Oat Values
        type: integer
      bins:
        default: 8
        description: bins per continuous unknown of the first-order (correlation-ratio) indices
        maximum: 100
        minimum: 2
        title: Bins
        type: integer
      box:
        $ref: '#/$defs/RobustnessBox'
    title: Robustness
    type: object
  RobustnessBox:
    additionalProperties: false
    description: 'What the paper leaves open, as the box of the robustness study; an unknown left out stays at our

      choice.'
    properties:
      kL_over_k2s:
        anyOf:
        - description: 'k^L / k2s (not given): a list of values of kL_over_k2s (a finite number >= 0 (1; kL / k2s
            (our choice; the paper gives no kL))) or {log: [a, b]} / {lin: [a, b]}'
        - type: 'null'
        default: null
        title: Kl Over K2S
      muL_sigmaL:
        anyOf:
        - description: 'mu^L sigma^L, N/m (not given): a list of values of muL_sigmaL (a finite number >= 0 (N/m;
            lateral cap per unit radius)) or {log: [a, b]} / {lin: [a, b]}'
        - type: 'null'
        default: null
        title: Mul Sigmal
      mu_m:
        anyOf:
        - description: 'mu^m (printed twice): a list of values of mu_m (a finite number >= 0 (1; moment friction
            coefficient)) or {log: [a, b]} / {lin: [a, b]}'
        - type: 'null'
        default: null
        title: Mu M
      theta_b_energy:
        anyOf:
        - description: 'which rotational energy enters (40): a list of values of paper_38, all_contacts'
        - type: 'null'
        default: null
        title: Theta B Energy
      broken_contact_tension:
        anyOf:
        - description: 'does a broken contact carry tension: a list of values of spring, none'
        - type: 'null'
        default: null
        title: Broken Contact Tension
      contacts_per_particle:
        anyOf:
        - description: 'N of (56): a list of whole numbers >= 1'
        - type: 'null'
        default: null
        title: Contacts Per Particle
      cell_area:
        anyOf:
        - description: 'V of (56), as a multiple of R^2 (''hexagonal'': 2 sqrt(3)): a list of ''hexagonal'' or multiples
            of R^2 > 0'
        - type: 'null'
        default: null
        title: Cell Area
      stiffness_in_56:
        anyOf:
        - description: 'kn, kt of (56): a list of values of current, k2'
        - type: 'null'
        default: null
        title: Stiffness In 56
      tangential_from:
        anyOf:
        - description: 'which of (54), (55): a list of values of 4-3, 1-3, mean'
        - type: 'null'
        default: null
        title: Tangential From
      eps1_sign:
        anyOf:
        - description: 'the sign of eps1 in (44): a list of values of literal, expansion_positive'
        - type: 'null'
        default: null
        title: Eps1 Sign
    title: RobustnessBox
    type: object
  Sec3:
    additionalProperties: false
    description: 'Sec. 3 homogenization: what the paper leaves open in (44)-(56).'
    properties:
      contacts_per_particle:
        default: 4
        description: N of (56)
        minimum: 1
        title: Contacts Per Particle
        type: integer
      cell_area:
        default: hexagonal
        description: 'V of (56): ''hexagonal'' (2 sqrt(3) R^2) or an area in m^2'
        oneOf:
        - enum:
          - hexagonal
        - exclusiveMinimum: 0
          type: number
        title: Cell Area
      stiffness_in_56:
        default: current
        description: 'kn, kt of (56): the current ones (k1 before breakage) or k2'
        enum:
        - current
        - k2
        title: Stiffness In 56
      tangential_from:
        default: 4-3
        description: which of (54), (55) gives eps2^pt - eps1^pt
        enum:
        - 4-3
        - 1-3
        - mean
        title: Tangential From
      eps1_sign:
        default: literal
        description: (44) as printed, or lateral expansion counted positive
        enum:
        - literal
        - expansion_positive
        title: Eps1 Sign
      internal_variables:
        default: paper_50_51
        description: 'the elastic strain of (56): (50), (51), (54)/(55) as printed, eps^p = 0, or the least-squares
          field over disc 3''s contacts'
        enum:
        - paper_50_51
        - zero
        - least_squares
        title: Internal Variables
      eps2_gauge:
        default: 2R
        description: 'gauge length of (45): 2R as printed or sqrt(3) R (centres of 3 and 4)'
        enum:
        - 2R
        - sqrt3R
        title: Eps2 Gauge
      volumetric_strain:
        default: half_trace
        description: 'eps_v: (eps1 + eps2)/2 as Sec. 4 defines it, or the areal strain eps1 + eps2'
        enum:
        - half_trace
        - trace
        title: Volumetric Strain
      fL_sign:
        default: separation_positive
        description: 'f^L of (50): separation-positive force of contact 5-3, or F^L of (18)'
        enum:
        - separation_positive
        - compression_positive
        title: Fl Sign
      fabric:
        default: isotropic
        description: 'Phi of (11): isotropic N/(2 pi) as (56), or disc 3''s four contacts'
        enum:
        - isotropic
        - disc3
        title: Fabric
      omega_at:
        default: centre_b
        description: 'where omega is taken in (9): centre of b (as printed), contact point, centre of a'
        enum:
        - centre_b
        - contact_point
        - centre_a
        title: Omega At
    title: Sec3
    type: object
  Sec3Figure:
    additionalProperties: false
    properties:
      parameter_sets:
        description: the parameter sets drawn, in order
        items:
          type: string
        minItems: 1
        title: Parameter Sets
        type: array
    required:
    - parameter_sets
    title: Sec3Figure
    type: object
  Solver:
    additionalProperties: false
    description: 'The solver (the mechanical route through breakage: the exact event-driven path) as Figs. 5-7 and

      the studies of route events or incremental use it.'
    properties:
      rotations:
        default: free
        description: boundary condition 3 of Sec. 2.1 (free) or the paper's omega = 0 (locked)
        enum:
        - free
        - locked
        title: Rotations
      dmax_over_delta_b:
        default: 1.6
        description: final push / the closed-form breakage displacement
        exclusiveMinimum: 1
        maximum: 10
        title: Dmax Over Delta B
        type: number
      steps:
        default: 200
        description: load steps of the incremental solver where its energy bookkeeping is needed (the energy released
          at breakage in the errata report)
        maximum: 100000
        minimum: 1
        title: Steps
        type: integer
      breakage_release:
        default: instantaneous
        description: 'how the bonds'' force is released at breakage: one implicit step of the return mapping, or
          in release_substeps steps (grainbreak.solve.release)'
        enum:
        - instantaneous
        - gradual
        title: Breakage Release
      release_substeps:
        default: 100
        description: steps of the gradual release
        maximum: 100000
        minimum: 1
        title: Release Substeps
        type: integer
    title: Solver
    type: object
  Study:
    additionalProperties: false
    description: A parameter study (results/studies/<name>/); `vary` is checked in grainbreak.config.validate.
    properties:
      base:
        description: a parameter set of parameter_sets
        title: Base
        type: string
      vary:
        description: 'one or two parameters: a list, {lin: [a, b, n]} or {log: [a, b, n]} (optionally with extra:
          [values])'
        maxProperties: 2
        minProperties: 1
        title: Vary
        type: object
      route:
        default: closed
        description: closed form, exact event-driven path, or incremental solver
        enum:
        - closed
        - events
        - incremental
        title: Route
      plot:
        anyOf:
        - description: 'the figure (default: lines for one varied parameter, map for two)'
          enum:
          - lines
          - map
          - force_displacement
          - stress_strain
        - type: 'null'
        default: null
        title: Plot
      chunks:
        default: 1
        description: jobs the study is split into
        minimum: 1
        title: Chunks
        type: integer
      dmax_over_delta_b:
        default: 1.5
        description: final push / Delta_b (routes events, incremental)
        exclusiveMinimum: 1
        title: Dmax Over Delta B
        type: number
      steps:
        default: 200
        description: load steps (route incremental)
        minimum: 1
        title: Steps
        type: integer
    required:
    - base
    - vary
    title: Study
    type: object
additionalProperties: false
description: grainbreak configuration (config/config.yaml).
properties:
  paper_constants:
    $ref: '#/$defs/PaperConstants'
  choices:
    $ref: '#/$defs/Choices'
  parameter_sets:
    additionalProperties:
      $ref: '#/$defs/ParameterSet'
    minProperties: 1
    title: Parameter Sets
    type: object
  figures:
    $ref: '#/$defs/Figures'
  solver:
    $ref: '#/$defs/Solver'
  sec3:
    $ref: '#/$defs/Sec3'
  claims:
    $ref: '#/$defs/Claims'
  crosscheck:
    $ref: '#/$defs/Crosscheck'
  benchmarks:
    $ref: '#/$defs/Benchmarks'
  robustness:
    $ref: '#/$defs/Robustness'
  fits:
    additionalProperties:
      $ref: '#/$defs/FitEntry'
    title: Fits
    type: object
  studies:
    additionalProperties:
      $ref: '#/$defs/Study'
    title: Studies
    type: object
required:
- paper_constants
- choices
- parameter_sets
- figures
title: Config
type: object
