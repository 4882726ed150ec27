"""Rule notebook: execute paper/notebook.py (jupytext percent format) against the pipeline's
artefacts and write the executed notebook and a self-contained HTML rendering of it (math as MathML,
no network: grainbreak.outputs.offline)."""
import sys

sys.path.insert(0, snakemake.scriptdir + "/../../src")  # this checkout's grainbreak

from grainbreak.core.jobs import finish, start

start(snakemake)  # the rule's log

import os

import jupytext
import nbformat
from nbclient import NotebookClient

from grainbreak.outputs import offline
from grainbreak.outputs.kernel import NoDebuggerKernelManager, settle

root = os.path.abspath(snakemake.scriptdir + "/../..")
# the results folder is the one the artefacts live in (results/errata/errata.json -> results)
results = os.path.dirname(os.path.dirname(os.path.abspath(snakemake.input.errata)))
nb = jupytext.read(snakemake.input.notebook)
nb.metadata.pop("jupytext", None)  # the pairing belongs to paper/notebook.py, not to the output
for i, cell in enumerate(nb.cells):  # nbformat draws random cell ids; number them instead
    cell.id = f"cell-{i:02d}"

# inherited by the kernel (which runs in `root`); relative, so that the output does not depend on
# where the checkout lives (two clean builds in two folders give the same bytes)
os.environ["GRAINBREAK_RESULTS"] = os.path.relpath(results, root)
# IPython's python3 kernel without its debugger (grainbreak.outputs.kernel)
client = NotebookClient(nb, kernel_name="python3", timeout=120, resources={"metadata": {"path": root}},
                        kernel_manager_class=NoDebuggerKernelManager)
client.execute()

settle(nb)  # the same bytes however fast it ran (grainbreak.outputs.kernel)

with open(snakemake.output.ipynb, "w") as fh:
    nbformat.write(nb, fh)

# Self-contained HTML (issue #13): nbconvert's lab template without its CDN scripts (require.js, MathJax,
# mermaid), the math of the markdown as MathML rendered here; it fails if anything would still be fetched.
body = offline.notebook_html(nb, name="grainbreak notebook", embed_images=True, exclude_input_prompt=True,
                             exclude_output_prompt=True)
with open(snakemake.output.html, "w") as fh:
    fh.write(body)
finish()  # the job is done: leave without tearing the interpreter down (grainbreak.core.jobs)
