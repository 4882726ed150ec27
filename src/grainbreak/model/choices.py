"""The named choices: every reading the paper leaves open that the code implements, each with its
allowed values (the first listed is not necessarily our default: config/config.yaml says which).

The configuration schema (grainbreak.config.schema) takes its allowed values from here, and the
code that implements a choice branches on these names.
"""

from __future__ import annotations

__all__ = ["CHOICES", "THETA_B_ENERGY", "BROKEN_CONTACT_TENSION", "ROTATIONS", "BROKEN_HISTORY", "BREAKAGE_RELEASE",
           "STIFFNESS_IN_56", "TANGENTIAL_FROM", "EPS1_SIGN", "CELL_AREA", "INTERNAL_VARIABLES", "EPS2_GAUGE",
           "VOLUMETRIC_STRAIN", "FL_SIGN", "FABRIC", "OMEGA_AT", "OMEGA_AT_FACTOR", "ROUTES", "PLOTS", "FIT_DERIVE",
           "FIT_CHECK"]

#: which rotational energy enters psi_after of (40)
THETA_B_ENERGY = ("paper_38", "all_contacts")
#: does a broken contact carry tension ((14) as printed) or not
BROKEN_CONTACT_TENSION = ("spring", "none")
#: the config `choices` that the derivation and the solvers implement
CHOICES = {"theta_b_energy": THETA_B_ENERGY, "broken_contact_tension": BROKEN_CONTACT_TENSION}

#: boundary condition 3 of Sec. 2.1 (free) or the paper's omega = 0 (locked)
ROTATIONS = ("free", "locked")
#: where a broken contact's tangential and rolling springs start: the reference configuration, or
#: unstretched at breakage (as a DEM code creates a fresh contact)
BROKEN_HISTORY = ("reference", "breakage")
#: how the force the bonds carried is released at breakage: one implicit step, or in substeps
#: (grainbreak.solve.release)
BREAKAGE_RELEASE = ("instantaneous", "gradual")

# Sec. 3 (config `sec3`)
CELL_AREA = ("hexagonal",)  # or an area in m^2
STIFFNESS_IN_56 = ("current", "k2")
TANGENTIAL_FROM = ("4-3", "1-3", "mean")
EPS1_SIGN = ("literal", "expansion_positive")
#: the elastic strain of (56): (50), (51), (54)/(55) as printed (eps^p fitted to contacts 5-3 and 4-3),
#: eps^p = 0 (the strains of (44)-(45) are elastic), or the least-squares homogeneous field over all of
#: disc 3's contacts (eps^p = 0 wherever no contact slides)
INTERNAL_VARIABLES = ("paper_50_51", "zero", "least_squares")
#: the gauge length of (45): 2R as printed, or sqrt(3) R (the vertical centre spacing of discs 3 and 4)
EPS2_GAUGE = ("2R", "sqrt3R")
#: eps_v of Figs. 6-7: (eps1 + eps2)/2 as Sec. 4 defines it, or the 2-D volumetric (areal) strain eps1 + eps2
VOLUMETRIC_STRAIN = ("half_trace", "trace")
#: f^L of (50): the separation-positive normal force of contact 5-3 (the printed minus sign with (8)), or
#: the compression-positive F^L of (18)
FL_SIGN = ("separation_positive", "compression_positive")
#: Phi of (11): the isotropic N/(2 pi) of (56), or disc 3's own four contacts (a sum of Dirac masses)
FABRIC = ("isotropic", "disc3")
#: where omega is taken in (9): at the centre of disc b (as printed), at the contact point, at the centre of a
OMEGA_AT = ("centre_b", "contact_point", "centre_a")
#: the factor of the 2 R^2 kappa.n term of (9) for each OMEGA_AT (1 - 2 s, s the fraction of the way b -> a)
OMEGA_AT_FACTOR = {"centre_b": 1.0, "contact_point": 0.0, "centre_a": -1.0}

# curve fits (config `fits`, `grainbreak fit`; grainbreak.verify.fit): the strength set from the data's
# breakage point (auto: the governing criterion's), and the check of the intervals
FIT_DERIVE = ("auto", "C_S", "C_N", "M_C", "none")
FIT_CHECK = ("profile", "none")

# parameter studies (config `studies`; grainbreak.outputs.studies implements them)
ROUTES = ("closed", "events", "incremental")
PLOTS = ("lines", "map", "force_displacement", "stress_strain")
