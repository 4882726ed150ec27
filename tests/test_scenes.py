"""Plotting and figure-data jobs must not import sympy: they run the generated code."""

import json
import subprocess
import sys

from grainbreak import artefacts


def test_fig5_data_path_imports_no_sympy(tmp_path):
    derived = artefacts.derived_module().__file__
    printed = artefacts.printed_module().__file__
    code = f"""
import json, sys
from grainbreak import codegen, params
from grainbreak.figures import fig5_data, plot_fig5
cfg = params.load_config({str(artefacts.REPO + '/config/config.yaml')!r})
p = params.resolve(cfg, "fig5")
data = fig5_data(codegen.load_module({derived!r}, "d"), codegen.load_module({printed!r}, "p"), p,
                 params.resolve_choices(cfg))
plot_fig5(data, {str(tmp_path / 'f.pdf')!r}, {str(tmp_path / 'f.png')!r})
from grainbreak import events, homogenization, solver  # the Fig. 6/7 data path
from grainbreak.figures import plot_sec3, plot_work_precision, sec3_data
print(json.dumps({{"sympy": "sympy" in sys.modules, "F_b": data["sets"]["derived"]["result"]["F_b"]}}))
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    res = json.loads(out.stdout.strip().splitlines()[-1])
    assert res["sympy"] is False
    assert res["F_b"] > 0
    assert (tmp_path / "f.pdf").stat().st_size > 0
