"""The kernel that executes the notebook (rule notebook, workflow/scripts/render_notebook.py):
IPython's own `python3` kernel (ipykernel, the kernel the notebook's metadata names), started without
its debugger.

ipykernel imports debugpy as it starts, for the debugging protocol of JupyterLab's debugger panel; an
unattended execution never uses it, and its import was about a fifth of the kernel process's CPU time
(a py-spy profile of a cold build; importing ipykernel.ipkernel alone: 0.54-0.70 s with it, 0.35-0.50 s
without, on a slow host).  ipykernel runs without it when debugpy cannot be imported (its own fallback,
`_is_debugpy_available`), so the kernel is launched as ipykernel's launcher does, with debugpy marked
absent.  What the cells print and show, and the notebook's metadata, are those of the standard kernel
(tests/test_notebook.py runs the same cells under both); the build's results/notebook/ files were
byte-identical before and after (manifests of clean builds compared).  A python3 kernel spec other than ipykernel's
(one the user installed under that name) is started as it is.

`settle(nb)` takes from an executed notebook what depends on when and how fast it ran, so that two
executions give the same bytes: execution timestamps and the kernel's version go, execution counts are
1..n, and consecutive outputs of one stream are merged into one (nbconvert's CoalesceStreamsPreprocessor,
what Jupyter's own exporters do).  The last one is needed because ipykernel sends what a cell prints in
pieces, flushed by a timer: under load one `print` can arrive as two stream outputs (seen once in CI on
a loaded host, 'error targets met:' and ' {...}' as two outputs), which without the merge is a
different .ipynb and a different HTML for the same cells.
"""

from __future__ import annotations

from jupyter_client.manager import KernelManager

__all__ = ["LAUNCH", "NoDebuggerKernelManager", "settle"]

#: ipykernel_launcher's code, with debugpy marked absent before ipykernel is imported
LAUNCH = ("import sys\n"
          "from pathlib import Path\n"
          "if sys.path[0] == '' or Path(sys.path[0]) == Path.cwd():\n"
          "    del sys.path[0]\n"
          "sys.modules['debugpy'] = None\n"
          "from ipykernel import kernelapp\n"
          "kernelapp.launch_new_instance()\n")


class NoDebuggerKernelManager(KernelManager):
    """A KernelManager whose ipykernel is started with LAUNCH in place of `-m ipykernel_launcher`."""

    def format_kernel_cmd(self, extra_arguments=None):
        cmd = super().format_kernel_cmd(extra_arguments)
        if cmd[1:3] == ["-m", "ipykernel_launcher"]:
            cmd[1:3] = ["-c", LAUNCH]
        return cmd


def settle(nb):
    """Make an executed notebook `nb` (nbformat, changed in place and returned) independent of when
    and how fast it ran: no execution metadata, no kernel or widget versions, execution counts 1..n, one
    stream output where the kernel's flushes made several in a row."""
    from nbconvert.preprocessors import CoalesceStreamsPreprocessor

    nb, _ = CoalesceStreamsPreprocessor().preprocess(nb, {})
    for i, cell in enumerate(c for c in nb.cells if c.cell_type == "code"):
        cell.metadata.pop("execution", None)
        cell.execution_count = i + 1
        for out in cell.get("outputs", []):
            if "execution_count" in out:
                out["execution_count"] = i + 1
    nb.metadata.pop("widgets", None)
    nb.metadata.get("language_info", {}).pop("version", None)
    return nb
