"""The named choices: every reading the paper leaves open that the code implements, each with its
allowed values (the first listed is not necessarily our default: config/config.yaml says which).

The configuration schema (grainbreak.config.schema) takes its allowed values from here, and the
code that implements a choice branches on these names.
"""

from __future__ import annotations

__all__ = ["CHOICES", "THETA_B_ENERGY", "BROKEN_CONTACT_TENSION", "ROTATIONS", "BROKEN_HISTORY", "BREAKAGE_RELEASE",
           "STIFFNESS_IN_56", "TANGENTIAL_FROM", "EPS1_SIGN", "CELL_AREA", "ROUTES", "PLOTS", "FIT_DERIVE", "FIT_CHECK"]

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

# curve fits (config `fits`, `grainbreak fit`; grainbreak.verify.fit): the strength set from the data's
# breakage point (auto: the governing criterion's), and the check of the intervals
FIT_DERIVE = ("auto", "C_S", "C_N", "M_C", "none")
FIT_CHECK = ("profile", "none")

# parameter studies (config `studies`; grainbreak.outputs.studies implements them)
ROUTES = ("closed", "events", "incremental")
PLOTS = ("lines", "map", "force_displacement", "stress_strain")
