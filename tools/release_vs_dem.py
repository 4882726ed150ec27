"""F after breakage of both release choices (config solver.breakage_release) beside the DEM's (LAMMPS).

    python tools/release_vs_dem.py [--parameter-set NAME] [--quick]

Default set: Fig. 7's first (beta = 0.6, where caps are active when the bonds break).  LAMMPS runs the
cross-check (grainbreak.verify.lammps.runs.crosscheck, the crosscheck settings of config/config.yaml;
--quick: the CLI's QUICK overrides); our incremental solver runs with the conventions LAMMPS fixes
(broken_history = breakage, broken_tension = none) and with ours (reference, the config's tension).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from grainbreak.cli.commands import QUICK  # noqa: E402
from grainbreak.config.validate import load_config  # noqa: E402
from grainbreak.core.paths import CONFIG_FILE  # noqa: E402
from grainbreak.model.choices import BREAKAGE_RELEASE  # noqa: E402
from grainbreak.model.parameters import resolve, resolve_choices  # noqa: E402
from grainbreak.solve.incremental import solve  # noqa: E402
from grainbreak.verify.lammps.compare import SOLVER_OPTIONS, dmax_for  # noqa: E402
from grainbreak.verify.lammps.runs import crosscheck  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--parameter-set", default=None)
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args(argv)
    cfg = load_config(CONFIG_FILE)
    name = a.parameter_set or cfg["figures"]["fig7"]["parameter_sets"][0]
    p = resolve(cfg, name)
    s = dict(cfg["crosscheck"], rate_check=False, scaling_factor=0.0)
    if a.quick:
        s.update(QUICK)
    rec = crosscheck(p, s, cfg["sec3"])
    lb = rec["lammps"]["breakage"]
    dmax = dmax_for(p, s["dmax_over_delta_b"])
    ours = {"rotations": cfg["solver"]["rotations"], "broken_tension": resolve_choices(cfg)["broken_contact_tension"],
            "broken_history": "reference"}
    print(f"parameter set {name}; LAMMPS {rec['lammps_version']}: F after = {lb['F_after']:.6g} N "
          f"(F_b {lb['F_b']:.6g} N, Delta_b {lb['Delta_b']:.6g} m)")
    print(f"{'solver conventions (broken_history, broken_tension)':<54}{'release':<15}{'F after (N)':>12}"
          f"{'LAMMPS / solver - 1':>21}")
    for label, conv in ((f"LAMMPS's ({SOLVER_OPTIONS['broken_history']}, {SOLVER_OPTIONS['broken_tension']})",
                         SOLVER_OPTIONS), (f"ours ({ours['broken_history']}, {ours['broken_tension']})", ours)):
        for how in BREAKAGE_RELEASE:
            c = solve(p, dmax=dmax, steps=s["solver_steps"], breakage_release=how,
                      release_substeps=cfg["solver"]["release_substeps"], **conv)
            Fa = c.breakage["F_after"]
            print(f"{label:<54}{how:<15}{Fa:>12.6g}{100 * (lb['F_after'] / Fa - 1):>+20.2f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main())
