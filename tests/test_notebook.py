"""The narrative notebook paper/notebook.py: it parses, and it reads the artefacts instead of
recomputing them.  Fast (not marked slow): executing it is the pipeline's rule `notebook`."""

import re
from pathlib import Path

import jupytext

NOTEBOOK = Path(__file__).resolve().parents[1] / "paper" / "notebook.py"


def test_notebook_parses_into_cells():
    nb = jupytext.read(NOTEBOOK)
    assert len(nb.cells) >= 8
    kinds = {c.cell_type for c in nb.cells}
    assert kinds == {"markdown", "code"}
    assert nb.metadata["jupytext"]["formats"] == "py:percent,ipynb"


def test_notebook_reads_artefacts_and_recomputes_nothing():
    nb = jupytext.read(NOTEBOOK)
    code = "\n".join(c.source for c in nb.cells if c.cell_type == "code")
    assert not re.search(r"^\s*(import sympy|from sympy\b)", code, re.M)
    assert "derive(" not in code and "solve(" not in code
    assert "GRAINBREAK_RESULTS" in code
    for artefact in ("errata/errata.json", "data/fig5.json", "data/fig6.json", "data/fig7.json",
                     "benchmarks/work_precision.json", "fig5.png", "fig6.png", "fig7.png"):
        assert artefact in code, artefact
