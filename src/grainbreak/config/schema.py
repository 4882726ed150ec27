"""The one declaration of the configuration: every key of config/config.yaml with its type, range,
default and meaning, as typed models (pydantic).

The numbers' rules come from the tables they belong to (grainbreak.model.parameters for the model
parameters, grainbreak.model.choices for the named choices and the study routes and plots); the JSON
schema workflow/schemas/config.schema.yaml is generated from these models (`python -m
grainbreak.config.schema --write`; tests/test_config.py checks that it is current).
Checks that relate keys to each other (a figure names an existing parameter set, a parameter set
determines all 14 parameters, a study's range is not reversed, ...) are in grainbreak.config.validate.
"""

from __future__ import annotations

import argparse
import sys
from typing import Annotated, Optional

import yaml
from pydantic import BaseModel, ConfigDict, Field, WithJsonSchema

from ..core.jsonio import write_text
from ..core.paths import SCHEMA_FILE
from ..model.choices import (BREAKAGE_RELEASE, BROKEN_CONTACT_TENSION, BROKEN_HISTORY, EPS1_SIGN,
                             EPS2_GAUGE, FABRIC, FIT_CHECK, FIT_DERIVE, FL_SIGN, INTERNAL_VARIABLES, OMEGA_AT,
                             PLOTS, ROTATIONS, ROUTES, STIFFNESS_IN_56, TANGENTIAL_FROM, THETA_B_ENERGY,
                             VOLUMETRIC_STRAIN)
from .fields import BoxDim, CellArea, Choice, Flag, Name, Names, Num, Param, fail

__all__ = ["Config", "json_schema", "fail"]


class Section(BaseModel):
    model_config = ConfigDict(extra="forbid")


class PaperConstants(Section):
    """Values printed in Sec. 4 that we take as printed (units converted to SI where printed wrongly)."""

    R: Param("R")
    C_N: Param("C_N")
    C_S: Param("C_S")
    mu_s: Param("mu_s")
    M_C: Param("M_C")


class Choices(Section):
    """Values the paper leaves open, gives twice or leaves ambiguous: each our named choice."""

    mu_m: Param("mu_m")
    kL_over_k2s: Param("kL_over_k2s")
    muL_sigmaL: Param("muL_sigmaL")
    theta_b_energy: Choice(THETA_B_ENERGY, "which rotational energy enters (40)")
    broken_contact_tension: Choice(BROKEN_CONTACT_TENSION, "does a broken contact carry tension ((14))")


class ParameterSet(Section):
    """k2s and the ratios of Sec. 4; any model symbol may also be given directly and then wins."""

    k2s: Param("k2s")
    alpha: Optional[Param("alpha")] = None
    beta: Optional[Param("beta")] = None
    kL_over_k2s: Optional[Param("kL_over_k2s")] = None
    R: Optional[Param("R")] = None
    k1n: Optional[Param("k1n")] = None
    k1s: Optional[Param("k1s")] = None
    k1m: Optional[Param("k1m")] = None
    k2n: Optional[Param("k2n")] = None
    k2m: Optional[Param("k2m")] = None
    kL: Optional[Param("kL")] = None
    mu_s: Optional[Param("mu_s")] = None
    mu_m: Optional[Param("mu_m")] = None
    muL_sigmaL: Optional[Param("muL_sigmaL")] = None
    C_N: Optional[Param("C_N")] = None
    C_S: Optional[Param("C_S")] = None
    M_C: Optional[Param("M_C")] = None


class Fig5(Section):
    parameter_set: Name("the parameter set of Fig. 5")
    delta_max_over_delta_b: Num("x-axis extent / the largest breakage displacement of the closed forms and the solver",
                                1, 10, lo_open=True) = 1.25


class Sec3Figure(Section):
    parameter_sets: Names("the parameter sets drawn, in order")


class Figures(Section):
    fig5: Fig5
    fig6: Sec3Figure
    fig7: Sec3Figure


class Solver(Section):
    """The solver (the mechanical route through breakage: the exact event-driven path) as Figs. 5-7 and
    the studies of route events or incremental use it."""

    rotations: Choice(ROTATIONS, "boundary condition 3 of Sec. 2.1 (free) or the paper's omega = 0 (locked)") = "free"
    dmax_over_delta_b: Num("final push / the closed-form breakage displacement", 1, 10, lo_open=True) = 1.6
    steps: Num("load steps of the incremental solver where its energy bookkeeping is needed (the energy "
               "released at breakage in the errata report)", 1, 100000, integer=True) = 200
    breakage_release: Choice(BREAKAGE_RELEASE, "how the bonds' force is released at breakage: one implicit step "
                             "of the return mapping, or in release_substeps steps (grainbreak.solve.release)"
                             ) = "instantaneous"
    release_substeps: Num("steps of the gradual release", 1, 100000, integer=True) = 100


class Sec3(Section):
    """Sec. 3 homogenization: what the paper leaves open in (44)-(56)."""

    contacts_per_particle: Num("N of (56)", 1, integer=True) = 4
    cell_area: CellArea = "hexagonal"
    stiffness_in_56: Choice(STIFFNESS_IN_56, "kn, kt of (56): the current ones (k1 before breakage) or k2") = "current"
    tangential_from: Choice(TANGENTIAL_FROM, "which of (54), (55) gives eps2^pt - eps1^pt") = "4-3"
    eps1_sign: Choice(EPS1_SIGN, "(44) as printed, or lateral expansion counted positive") = "literal"
    internal_variables: Choice(INTERNAL_VARIABLES, "the elastic strain of (56): (50), (51), (54)/(55) as printed, "
                               "eps^p = 0, or the least-squares field over disc 3's contacts") = "paper_50_51"
    eps2_gauge: Choice(EPS2_GAUGE, "gauge length of (45): 2R as printed or sqrt(3) R (centres of 3 and 4)") = "2R"
    volumetric_strain: Choice(VOLUMETRIC_STRAIN, "eps_v: (eps1 + eps2)/2 as Sec. 4 defines it, or the areal "
                              "strain eps1 + eps2") = "half_trace"
    fL_sign: Choice(FL_SIGN, "f^L of (50): separation-positive force of contact 5-3, or F^L of (18)") = \
        "separation_positive"
    fabric: Choice(FABRIC, "Phi of (11): isotropic N/(2 pi) as (56), or disc 3's four contacts") = "isotropic"
    omega_at: Choice(OMEGA_AT, "where omega is taken in (9): centre of b (as printed), contact point, centre "
                     "of a") = "centre_b"


class Claims(Section):
    """How the claims of Sec. 4 are judged (grainbreak.audit.claims)."""

    flat_tolerance_percent: Num("a trend whose change between the paper's two sets is smaller than this "
                                "(per cent) is reported as flat", 0, 100) = 1.0


class Crosscheck(Section):
    """Our DEM (LAMMPS): the base run of each paper set and the cross-check's repeats (docs/crosscheck.md)."""

    parameter_set: Optional[Name("the set of `grainbreak crosscheck` (default: the Fig. 5 set; the workflow "
                                 "runs every set of figures)")] = None
    dmax_over_delta_b: Num("final push / the solver's Delta_b", 1, 10, lo_open=True) = 1.6
    loading_steps: Num("LAMMPS time steps from Delta = 0 to dmax", 1000, 10**8, integer=True) = 400000
    checks: Num("criterion checks (recorded points) over the loading", 10, 10**6, integer=True) = 400
    relax_steps: Num("time steps at fixed Delta after the bonds are deleted", 0, 10**8, integer=True) = 20000
    timestep_fraction: Num("dt / shortest period 2 pi sqrt(m / k_max)", 0, 0.1, lo_open=True) = 0.025
    cundall_damping: Num("fix damping/cundall coefficient (forces and torques)", 0, 1, lo_open=True) = 0.7
    density: Num("kg/m^3; the mass only sets the time scale", 0, 1e6, lo_open=True) = 2650.0
    solver_steps: Num("steps of the incremental solver on the same push", 10, 100000, integer=True) = 400
    rate_check: Flag("repeat the LAMMPS run at half the loading rate") = True
    scaling_factor: Num("repeat with every stiffness x this (0: off)", 0, 1e6) = 10.0


class Benchmarks(Section):
    """results/benchmarks/: the stress test's size, the random seed, the throughput sample, the sets."""

    stress_test_n: Num("random parameter sets of the stress test", 1, integer=True) = 2000
    seed: Num("random seed", 0, integer=True) = 0
    throughput_n: Num("parameter sets of the vectorized throughput sample", 1, integer=True) = 1000000
    work_precision_set: Optional[Name("the set of the work-precision benchmark (default: Fig. 5's)")] = None
    fixed_step_order_set: Optional[Name("a set with kinks between the solver's nodes (default: Fig. 7's first)")] = None
    stress_test_sets: Optional[Names("sets given by alpha, beta, k2s that join the stress test's edge cases "
                                     "(default: Fig. 5's and Fig. 7's first)")] = None


class RobustnessBox(Section):
    """What the paper leaves open, as the box of the robustness study; an unknown left out stays at our
    choice."""

    kL_over_k2s: Optional[BoxDim("kL_over_k2s", description="k^L / k2s (not given)")] = None
    muL_sigmaL: Optional[BoxDim("muL_sigmaL", description="mu^L sigma^L, N/m (not given)")] = None
    mu_m: Optional[BoxDim("mu_m", description="mu^m (printed twice)")] = None
    theta_b_energy: Optional[BoxDim("theta_b_energy", THETA_B_ENERGY, "which rotational energy enters (40)")] = None
    broken_contact_tension: Optional[BoxDim("broken_contact_tension", BROKEN_CONTACT_TENSION,
                                            "does a broken contact carry tension")] = None
    contacts_per_particle: Optional[BoxDim("contacts_per_particle", "integer", "N of (56)")] = None
    cell_area: Optional[BoxDim("cell_area", "cell", "V of (56), as a multiple of R^2 ('hexagonal': 2 sqrt(3))")] = None
    stiffness_in_56: Optional[BoxDim("stiffness_in_56", STIFFNESS_IN_56, "kn, kt of (56)")] = None
    tangential_from: Optional[BoxDim("tangential_from", TANGENTIAL_FROM, "which of (54), (55)")] = None
    eps1_sign: Optional[BoxDim("eps1_sign", EPS1_SIGN, "the sign of eps1 in (44)")] = None


class Robustness(Section):
    """results/robustness/: every verdict of the errata report over the box of what the paper leaves open."""

    in_report: Flag("build the study with the default target and show its table in the errata report (about "
                    "0.05 s of CPU per point; off: `snakemake -j2 robustness` builds it alone)") = False
    n: Num("points of the space-filling sample (Sobol: a power of 2 keeps its balance)", 2, 10**7, integer=True) = 2048
    design: Choice(("sobol", "lhs"), "scrambled Sobol sequence or Latin hypercube (scipy.stats.qmc)") = "sobol"
    seed: Num("random seed of the scrambling", 0, integer=True) = 0
    chunks: Num("jobs the sample is split into (cluster: raise it)", 1, integer=True) = 4
    oat_values: Num("values per continuous unknown of the one-at-a-time scan around our choices", 2, 1000,
                    integer=True) = 9
    bins: Num("bins per continuous unknown of the first-order (correlation-ratio) indices", 2, 100, integer=True) = 8
    box: RobustnessBox = Field(default_factory=RobustnessBox)


class FitEntry(Section):
    """A curve fit inside the pipeline (results/fits/<name>/), as `grainbreak fit` does it."""

    curve: Name("CSV file, columns Delta (m) and F (N), relative to the repository")
    parameter_set: Name("the set whose values the fixed parameters keep and the free ones start from")
    free: Names("the free parameters (model symbols or alpha, beta, kL_over_k2s)") = ["k2s", "alpha", "beta"]
    derive: Choice(FIT_DERIVE, "strength set from the data's breakage point (auto: the governing criterion's)") = "auto"
    rotations: Choice(ROTATIONS, "discs free to rotate or locked") = "free"
    broken_history: Choice(BROKEN_HISTORY, "broken bonds' springs from the reference or unstretched at breakage") = \
        "reference"
    broken_contact_tension: Optional[Choice(BROKEN_CONTACT_TENSION, "default: choices.broken_contact_tension")] = None
    check: Choice(FIT_CHECK, "profile check of the Jacobian intervals") = "profile"


class Study(Section):
    """A parameter study (results/studies/<name>/); `vary` is checked in grainbreak.config.validate."""

    base: Name("a parameter set of parameter_sets")
    vary: Annotated[dict, WithJsonSchema({"type": "object", "minProperties": 1, "maxProperties": 2,
                                          "description": "one or two parameters: a list, {lin: [a, b, n]} or "
                                                         "{log: [a, b, n]} (optionally with extra: [values])"})]
    route: Choice(ROUTES, "closed form, exact event-driven path, or incremental solver") = "closed"
    plot: Optional[Choice(PLOTS, "the figure (default: lines for one varied parameter, map for two)")] = None
    chunks: Num("jobs the study is split into", 1, integer=True) = 1
    dmax_over_delta_b: Num("final push / Delta_b (routes events, incremental)", 1, lo_open=True) = 1.5
    steps: Num("load steps (route incremental)", 1, integer=True) = 200


class Config(Section):
    """grainbreak configuration (config/config.yaml)."""

    paper_constants: PaperConstants
    choices: Choices
    parameter_sets: Annotated[dict[str, ParameterSet], Field(min_length=1)]
    figures: Figures
    solver: Solver = Field(default_factory=Solver)
    sec3: Sec3 = Field(default_factory=Sec3)
    claims: Claims = Field(default_factory=Claims)
    crosscheck: Crosscheck = Field(default_factory=Crosscheck)
    benchmarks: Benchmarks = Field(default_factory=Benchmarks)
    robustness: Robustness = Field(default_factory=Robustness)
    fits: dict[str, FitEntry] = Field(default_factory=dict)
    studies: dict[str, Study] = Field(default_factory=dict)


def json_schema() -> dict:
    """The JSON schema (draft 2020-12) of the configuration, generated from Config (what --write stores)."""
    schema = Config.model_json_schema()
    return {"$schema": "https://json-schema.org/draft/2020-12/schema",
            "$comment": "Generated from grainbreak.config.schema (python -m grainbreak.config.schema --write); "
                        "do not edit by hand.", **schema}


def main(argv=None):
    ap = argparse.ArgumentParser(description="print (or --write) the JSON schema of config/config.yaml")
    ap.add_argument("--write", action="store_true", help=f"write {SCHEMA_FILE}")
    a = ap.parse_args(argv)
    text = yaml.safe_dump(json_schema(), sort_keys=False, width=110, allow_unicode=True)
    if a.write:
        write_text(SCHEMA_FILE, text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
