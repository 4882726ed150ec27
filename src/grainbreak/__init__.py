"""grainbreak: executable re-derivation of Liu, Liu, Chen & Fu (2015), CJGE 37(2):276-283.

The package map (the one map; README and docs/glossary.md point here).  Layers, top to bottom; a
module imports only from its own layer's package and from the layers below (the import-linter
contract in pyproject.toml, run by tests/test_architecture.py):

    cli        commands (the `grainbreak` command line: breakage, curve, crosscheck), audit, fit; options
    config     the configuration: schema (typed models; the JSON schema is generated from them),
               fields (the field types), validate (one-line errors, defaults filled in)
    outputs    figdata, figures, plots, robustness_plot, fit_plot, mpl (figure data and drawing);
               report, report_md, report_html, report_extra, corrigendum (the errata report), site
               (results/report.html), offline (MathML at build time, the scan for external loads),
               kernel (the notebook's kernel, without its debugger), captions (every caption in words,
               for Snakemake's report and the page), studies (parameter studies), manifest
               (reproducible bytes, the one list of timing files)
    audit      check (driver), references, compare, correction, edits, context, indices, numeric
               (the equation check), dependencies (which printed equations a reference reads),
               incremental (per-item cache), impact_memo (the impact memoized in parts, one per equation), latex_view
               (printed and corrected LaTeX, the change marked); conventions, parameters, sec3,
               impact, claims, claims_file, release; mechanics, micropolar, mechanics_impact (the
               breakage step and Sec. 3 as mechanics); robustness, robustness_summary (every
               verdict over the unknowns); entry
    verify     precision (50-digit reference), stress_test, stress_cases, benchmark; lammps
               (our DEM: engine, probe, errors; compare, runs, sets, settings: the cross-check); fit, fit_stats
               (calibration from a curve)
    generated  loader (a job's generated module), keys (what produced it), cache (derived, mpmath,
               printed modules)
    paper      files (paper/ read and checked, no sympy), transcription (with sympy), units
               (dimensions), printed (printed closed forms)
    solve      closedform, criteria (one criterion rule, scalar and vector), kinematics, laws (one
               contact-mode classification), assembly, newton, release (at breakage), incremental,
               event_model, events, results                              [never imports sympy]
    symbolic   symbols, grammar (the restricted grammar, no sympy), parsing (restricted parser),
               derivation, codegen (numpy and mpmath code), gcdmemo (sympy's gcd_terms remembered
               while those two run)
    model      geometry, contact (laws (13)-(22)), stiffness (the one table), parameters (the one
               table, Sec. 4 rules), choices, sweeps, route (the paper's route as disc states),
               homogenization (Sec. 3)                                     [never imports sympy]
    core       errors (GrainbreakError), paths, yamlio, jsonio, imports, jobs, lazy, memo, slurm (a
               SLURM that does not answer), ratelimit (Snakemake's job rate limit, off locally),
               selection (greedy job selection, not Snakemake's integer program), quickexit
               (Snakemake's process after a no-op ends without the interpreter's teardown), jobserver
               (a local run's jobs forked from one process that has imported numpy, sympy, matplotlib),
               forkserver (that process), codecache (grainbreak's sources compiled once in it) and
               serverhooks (the workflow's side: start it while the workflow is read, adopt it, stop it),
               parsememo (Snakemake's parse of each rule file, memoized by content)

`paper` and `solve` are independent of each other, and so are `audit` and `verify`.  Each
subpackage re-exports its small public API (`__all__`), imported lazily.  Code names map to the
paper's symbols and equation numbers in docs/glossary.md.
"""

__version__ = "0.1.0"
