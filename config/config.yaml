# grainbreak configuration: the paper's values (Sec. 4, SI units) and every choice we had to make.
# Validated before any job runs; every key, its type, range, default and meaning is declared in
# src/grainbreak/config/schema.py (workflow/schemas/config.schema.yaml is generated from it).
# YAML note: write 5.25e+5, not 5.25e5 (YAML 1.1 reads the latter as a string).

# Values printed in Sec. 4 that we take as printed (units converted to SI where printed wrongly).
paper_constants:
  R: 1.14e-3 # m, disc radius
  C_N: 3.58 # N, tensile strength of a bonded contact
  C_S: 0.7756 # N, brittle shear strength of a bonded contact
  mu_s: 0.7 # -, sliding friction coefficient
  M_C: 0.00585 # N*m: printed "N/m", but M_C bounds the moment M = k1m R^2 dw of (16), a N*m quantity

# Values the paper leaves open, gives twice or leaves ambiguous: each is our named choice, listed in
# the errata report (results/errata) with its effect on the results.
choices:
  # mu^m is printed twice in Sec. 4 ("mu^m = 0.55" and "mu^m = 0.02"). 0.02 is the order of magnitude
  # of rolling-friction coefficients in the DEM work the paper cites; 0.55 is the alternative.
  mu_m: 0.02
  # k^L is listed among the parameters but no value is given. We tie it to k2s (ratio 1) so that it
  # scales with the Fig. 5 / Fig. 6-7 stiffness level and does not change with alpha or beta.
  kL_over_k2s: 1.0
  # mu^L sigma^L is listed but not given. N/m, so that R mu^L sigma^L of (18) is a force. 1000 N/m
  # puts the cap (1.14 N) far above the lateral force at breakage (0.06 N in Fig. 5): inactive.
  muL_sigmaL: 1000.0
  # Which rotational energy enters psi_after of (40): "paper_38" counts the two relative rotations
  # that (38) lists (4-3, 3-1); "all_contacts" applies the stated disc rotations to all seven contacts
  # through (19)-(22) (moments at 4-2, 2-1, 3-2 and the R(w_a + w_b) shear terms).
  theta_b_energy: paper_38
  # What a broken contact does in tension: "spring" = (14) as printed (k2n also in tension, as (40)
  # assumes for the 3-2 contact); "none" = a broken contact carries no tensile force.
  broken_contact_tension: spring
  # Sign convention for reported values: displacements and forces are reported as the magnitude of
  # the downward push and of the compressive force (the derivation uses the signed Delta < 0).

# Parameter sets: k2s plus the ratios of Sec. 4 (k1n = alpha k2n, k2n = beta k2s, k1s = alpha k2s,
# k1m = alpha k2s, k2m = k2s). Any model symbol may also be given directly and then wins.
parameter_sets:
  fig5: {alpha: 3.0, beta: 2.0, k2s: 5.25e+5}
  fig6_alpha1.5: {alpha: 1.5, beta: 2.0, k2s: 5.25e+4}
  fig6_alpha3: {alpha: 3.0, beta: 2.0, k2s: 5.25e+4}
  fig7_beta0.6: {alpha: 3.0, beta: 0.6, k2s: 5.25e+4}
  fig7_beta2: {alpha: 3.0, beta: 2.0, k2s: 5.25e+4}

figures:
  fig5:
    parameter_set: fig5
    # x-axis extent as a multiple of the largest breakage displacement of the closed forms and the solver
    delta_max_over_delta_b: 1.25
  fig6: # alpha varied (beta = 2, k2s = 5.25e4 N/m)
    parameter_sets: [fig6_alpha1.5, fig6_alpha3]
  fig7: # beta varied (alpha = 3, k2s = 5.25e4 N/m)
    parameter_sets: [fig7_beta0.6, fig7_beta2]

# The solver (mechanical route through breakage: the exact event-driven path) as Figs. 5-7 use it.
solver:
  rotations: free # boundary condition 3 of Sec. 2.1 (free) or the paper's omega = 0 (locked)
  dmax_over_delta_b: 1.6 # final push of Figs. 6, 7 as a multiple of the closed-form breakage displacement
  steps: 200 # the incremental solver's load steps where its energy bookkeeping is used (energy released)
  # How the force the bonds carried is released at breakage (the paper does not say; where a friction
  # or rolling cap is active, the laws are path-dependent): "instantaneous" = one implicit step of the
  # return mapping; "gradual" = the out-of-balance force released in release_substeps steps.
  breakage_release: instantaneous
  release_substeps: 100

# Sec. 3 homogenization: what the paper leaves open in (44)-(56) (grainbreak.homogenization).
sec3:
  contacts_per_particle: 4 # N of (56): disc 3 touches discs 4, 2, 1 and 5
  cell_area: hexagonal # V of (56): 2 sqrt(3) R^2, the Voronoi cell of a disc in a triangular packing
  stiffness_in_56: current # kn, kt of (56): k1n, k1s before breakage and k2n, k2s after; or k2
  tangential_from: "4-3" # (54) (contact 4-3), (55) (contact 1-3) or their mean gives eps2^pt - eps1^pt
  eps1_sign: literal # (44) as printed, or expansion_positive (lateral expansion counted positive)
  # The elastic strain entering (56): paper_50_51 = (50), (51), (54)/(55) as printed (one homogeneous field
  # fitted to contacts 5-3 and 4-3: "plastic" strain already in the elastic stage), zero = eps^p = 0 (the
  # strains of (44)-(45) are elastic), least_squares = the least-squares field over all of disc 3's
  # contacts (eps^p = 0 wherever no contact slides).
  internal_variables: paper_50_51
  eps2_gauge: 2R # (45) as printed; sqrt3R = the vertical centre spacing of discs 3 and 4
  volumetric_strain: half_trace # eps_v = (eps1 + eps2)/2 as Sec. 4 defines it; trace = eps1 + eps2 (areal)
  fL_sign: separation_positive # f^L of (50): normal force of 5-3, tension positive; or compression_positive (F^L of (18))
  fabric: isotropic # Phi of (11): N/(2 pi) as (56); disc3 = disc 3's own four contacts
  omega_at: centre_b # where omega is taken in (9): centre of b (as printed), contact_point, centre_a

# How the claims of Sec. 4 are judged: a trend that changes by less than this between the paper's two
# parameter sets is reported as flat (the per-cent change is given beside every verdict).
claims:
  flat_tolerance_percent: 1.0

# Our DEM (LAMMPS): the base run of the Fig. 5 set is part of the default build (Fig. 5 draws it); the
# cross-check at every paper set with the rate and scaling repeats is `snakemake -j2 crosscheck`;
# `grainbreak crosscheck` runs one set (parameter_set). docs/crosscheck.md maps our parameters onto LAMMPS's.
crosscheck:
  parameter_set: fig5 # the set of `grainbreak crosscheck` (the workflow runs the sets of `figures`)
  dmax_over_delta_b: 1.6 # final push as a multiple of the solver's Delta_b
  loading_steps: 400000 # LAMMPS time steps from 0 to dmax (quasi-static: ~4500 shortest periods)
  checks: 400 # increments after which the paper's criteria are checked (and the state recorded)
  relax_steps: 20000 # time steps at fixed Delta after the bonds are deleted (F after breakage)
  timestep_fraction: 0.025 # dt as a fraction of the shortest period 2 pi sqrt(m / k_max)
  cundall_damping: 0.7 # fix damping/cundall: non-viscous, vanishes at equilibrium
  density: 2650.0 # kg/m^3 (quartz); the mass only sets the time scale
  solver_steps: 400
  rate_check: true # repeat at half the loading rate: how quasi-static the run is
  scaling_factor: 10.0 # repeat with every stiffness x 10: a geometric difference shrinks 10 x

# Benchmarks (results/benchmarks/): the stress test's size in the default build (a larger run:
# raise stress_test_n, e.g. 100000, about 40 s on 2 cores), the throughput sample, and the sets
# they use (if not given: the Fig. 5 set, and Fig. 7's first).
benchmarks:
  stress_test_n: 2000
  seed: 0
  throughput_n: 1000000
  work_precision_set: fig5 # rotations locked; nothing slides or opens but the broken 3-2 bond
  fixed_step_order_set: fig7_beta0.6 # the base contacts slide: kinks between the solver's nodes
  stress_test_sets: [fig5, fig7_beta0.6] # exact sets among the stress test's edge cases

# Robustness (results/robustness/): every verdict of the errata report (claims C1-C11, the validity
# findings at the paper's sets, the Fig. 5 numbers) evaluated over the box of what the paper leaves
# open -- a space-filling sample (scrambled Sobol, seeded) plus a one-at-a-time scan around our
# choices.  A list is sampled as discrete levels, {log: [a, b]} / {lin: [a, b]} continuously; an
# unknown left out of the box stays at our choice.  About 0.2 s per point on this machine.
robustness:
  # part of the default build and of the errata report? The study costs about 0.05 s of CPU per point
  # (2048 points: ~100 s of CPU in 4 jobs, ~1.5 min on 2 cores); `snakemake -j2 robustness` builds it alone.
  in_report: false
  n: 2048
  design: sobol
  seed: 0
  chunks: 4 # jobs (cluster: raise it)
  box:
    kL_over_k2s: {log: [1.0e-3, 1.0e+3]} # kL = 0 is outside: Sec. 3's (50) needs kL > 0
    muL_sigmaL: {log: [1.0, 1.0e+4]}
    mu_m: [0.02, 0.55]
    theta_b_energy: [paper_38, all_contacts]
    broken_contact_tension: [spring, none]
    contacts_per_particle: [3, 4, 6]
    cell_area: [hexagonal, 4.0] # V of (56) as a multiple of R^2: 2 sqrt(3) (hexagonal) or 4 (square)
    stiffness_in_56: [current, k2]
    tangential_from: ["4-3", "1-3", mean]
    eps1_sign: [literal, expansion_positive]

# Curve fits (results/fits/<name>/): `grainbreak fit` inside the pipeline.  lammps_fig5: the curve of
# the LAMMPS model at the Fig. 5 set (data/curves/, made by tools/lammps_curve.py), fitted with the
# conventions LAMMPS fixes; k2s and alpha free (with beta too the curve determines only two of the three
# well: see the identifiability output of `grainbreak fit`).
fits:
  lammps_fig5:
    curve: data/curves/lammps_fig5.csv
    parameter_set: fig5
    free: [k2s, alpha]
    rotations: free
    broken_history: breakage
    broken_contact_tension: none

# Parameter studies (results/studies/<name>/): see README "Adding a study". Each varies one or two
# parameters (a list, or {lin: [a, b, n]} / {log: [a, b, n]}) around a parameter set.
studies:
  # The values the paper does not give, over decades (the errata report lists them):
  kL_sensitivity: # k^L missing: kL = 0 (no lateral support) and (1e-3 .. 1e3) k2s
    base: fig5
    vary: {kL_over_k2s: {log: [1.0e-3, 1.0e+3, 25], extra: [0.0]}}
    route: events
  muL_sigmaL_sensitivity: # mu^L sigma^L missing: the lateral cap, from binding to inactive
    base: fig5
    vary: {muL_sigmaL: {log: [1.0, 1.0e+4, 25]}}
    route: events
  mu_m_duplicate: # mu^m printed twice (0.02 and 0.55)
    base: fig5
    vary: {mu_m: [0.02, 0.55]}
    route: events
    plot: force_displacement
  theta_b_energy_choice: # which rotational energy enters (40)
    base: fig5
    vary: {theta_b_energy: [paper_38, all_contacts]}
    route: closed
    plot: force_displacement
  broken_tension_choice: # does a broken contact carry tension?
    base: fig5
    vary: {broken_contact_tension: [spring, none]}
    route: events
    plot: force_displacement
  # Where the paper's conclusions hold: the alpha-beta map of the breakage point.
  alpha_beta_map:
    base: fig6_alpha3
    vary: {alpha: {lin: [1.0, 10.0, 37]}, beta: {log: [0.2, 5.0, 37]}}
    route: closed
    chunks: 2
