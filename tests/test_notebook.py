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


def _execute(cells, manager=None):
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    kw = {"kernel_manager_class": manager} if manager else {}
    NotebookClient(nb, kernel_name="python3", timeout=60, **kw).execute()
    return nb


def test_the_kernel_runs_without_its_debugger_and_shows_the_same():
    """rule notebook starts IPython's kernel without debugpy (grainbreak.outputs.kernel): debugpy is not
    loaded, ipykernel knows it has no debugger, and what the cells show and the notebook's metadata are
    those of the standard kernel."""
    from grainbreak.outputs.kernel import NoDebuggerKernelManager, settle

    cells = ["import sys, ipykernel.debugger\n"
             "print(sys.modules.get('debugpy') is not None, ipykernel.debugger._is_debugpy_available)",
             "from IPython.display import Markdown\nMarkdown('**(35)** $K_1^e$')",
             "import os\nsorted(p for p in sys.path if p in ('', os.getcwd()))",
             "{'a': 1.5, 'b': [1, 2]}"]
    # settled: a flush timer may split a print into two outputs under load (the next test)
    ours, standard = settle(_execute(cells, NoDebuggerKernelManager)), settle(_execute(cells))
    assert ours.cells[0].outputs[0]["text"] == "False False\n"
    assert standard.cells[0].outputs[0]["text"] == "True True\n"
    for a, b in zip(ours.cells[1:], standard.cells[1:]):
        assert a.outputs == b.outputs and a.outputs
    assert ours.metadata == standard.metadata


def test_settle_gives_one_stream_output_however_the_kernel_flushed():
    """ipykernel sends what a cell prints in pieces: a flush inside one `print` makes two stream
    outputs (in CI, on a loaded host, a timer flush did this to a notebook cell and the .ipynb differed
    between two clean builds).  settle (grainbreak.outputs.kernel) merges consecutive outputs of one stream
    (and numbers the executions 1..n), so the notebook's bytes do not depend on when the flush came.  (The
    order of stdout against stderr is as racy and cannot be settled afterwards: the notebook's cells write
    to stdout only: test_pipeline.test_cold_build.)"""
    from grainbreak.outputs.kernel import NoDebuggerKernelManager, settle

    cells = ["from IPython.display import Markdown, display\n"
             "print('error targets met:', end='', flush=True)\nprint(' {1: True}')\n"
             "display(Markdown('a table'))\nprint('more')",
             "print('one piece')"]
    nb = _execute(cells, NoDebuggerKernelManager)
    raw = [(o["output_type"], o.get("text")) for o in nb.cells[0].outputs]
    assert raw[:2] == [("stream", "error targets met:"), ("stream", " {1: True}\n")]  # the race, forced
    settle(nb)
    assert [(o["output_type"], o.get("text")) for o in nb.cells[0].outputs] == [
        ("stream", "error targets met: {1: True}\n"), ("display_data", None), ("stream", "more\n")]
    assert [(o["name"], o["text"]) for o in nb.cells[1].outputs] == [("stdout", "one piece\n")]
    assert [c.execution_count for c in nb.cells] == [1, 2]
    assert all("execution" not in c.metadata for c in nb.cells)
