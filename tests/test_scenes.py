"""Plotting and figure-data jobs must not import sympy: they run the generated code."""

import json
import subprocess
import sys

from grainbreak.core.paths import REPO
from grainbreak.generated import cache as artefacts


def test_fig5_data_path_imports_no_sympy(tmp_path):
    derived = artefacts.derived_module().__file__
    printed = artefacts.printed_module().__file__
    code = f"""
import json, sys
from grainbreak.generated import loader as codegen
from grainbreak.model import parameters as params
from grainbreak.config import validate as config
from grainbreak.outputs.figdata import fig5_data, sec3_data
from grainbreak.outputs.figures import plot_sec3
cfg = config.load_config({str(REPO + '/config/config.yaml')!r})
fig = cfg["figures"]["fig5"]
p = params.resolve(cfg, fig["parameter_set"])
data = fig5_data(codegen.load_module({derived!r}), codegen.load_module({printed!r}), p,
                 params.resolve_choices(cfg), fig["delta_max_over_delta_b"], rotations=cfg["solver"]["rotations"])
plot_sec3(sec3_data(cfg, "fig6", codegen.load_module({derived!r}), codegen.load_module({printed!r})),
          {str(tmp_path / 'f.pdf')!r}, {str(tmp_path / 'f.png')!r})
from grainbreak.solve import events
from grainbreak.model import homogenization
from grainbreak.solve import incremental as solver
from grainbreak.outputs.figdata import sec3_data
from grainbreak.outputs.figures import plot_sec3
from grainbreak.outputs.plots import plot_work_precision
print(json.dumps({{"sympy": "sympy" in sys.modules, "F_b": data["sets"]["derived"]["result"]["F_b"]}}))
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    res = json.loads(out.stdout.strip().splitlines()[-1])
    assert res["sympy"] is False
    assert res["F_b"] > 0
    assert (tmp_path / "f.pdf").stat().st_size > 0
