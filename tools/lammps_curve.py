"""Write a force-displacement curve of the LAMMPS model (grainbreak.verify.lammps) as a "measured" CSV
for `grainbreak fit`, with its provenance in '#' comment lines.

    python tools/lammps_curve.py [--parameter-set NAME] [--quick] OUT.csv

The run is the cross-check's (grainbreak.verify.lammps.runs.crosscheck with the crosscheck settings
of config/config.yaml, optionally the CLI's --quick overrides): disc 4 pushed through breakage in a DEM
code we did not write.  Columns: Delta (m, the push), F (N); the breakage increment gives two rows at
the same Delta (before / after the bonds are deleted and the assembly relaxed).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from grainbreak.cli.commands import QUICK  # noqa: E402
from grainbreak.config.validate import load_config  # noqa: E402
from grainbreak.core.jsonio import write_text  # noqa: E402
from grainbreak.core.paths import CONFIG_FILE  # noqa: E402
from grainbreak.model.parameters import resolve  # noqa: E402
from grainbreak.verify.lammps.compare import SOLVER_OPTIONS, crosscheck  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out")
    ap.add_argument("--parameter-set", default=None)
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args(argv)
    cfg = load_config(CONFIG_FILE)
    s = dict(cfg["crosscheck"], rate_check=False, scaling_factor=0.0)  # the curve only: no repeats
    if a.quick:
        s.update(QUICK)
    name = a.parameter_set or s["parameter_set"]
    p = resolve(cfg, name)
    rec = crosscheck(p, s)
    lines = [f"# LAMMPS {rec['lammps_version']} run of the six-disc assembly by grainbreak.verify.lammps "
             f"(tools/lammps_curve.py): parameter set {name} of config/config.yaml",
             "# parameters: " + " ".join(f"{k}={v!r}" for k, v in p.items()),
             "# conventions LAMMPS fixes: " + " ".join(f"{k}={v}" for k, v in SOLVER_OPTIONS.items()),
             "# settings: " + " ".join(f"{k}={v}" for k, v in s.items()),
             "Delta,F"]
    lines += [f"{d:.17g},{f:.17g}" for d, f, _ in rec["lammps_curve"]]
    write_text(a.out, "\n".join(lines) + "\n")
    b = rec["lammps"]["breakage"]
    print(f"{a.out}: {len(rec['lammps_curve'])} points; LAMMPS breakage {b['criterion']} at Delta = {b['Delta_b']:.6g} m, "
          f"F_b {b['F_b']:.6g} N, F after {b['F_after']:.6g} N")
    return 0


if __name__ == "__main__":
    sys.exit(main())
