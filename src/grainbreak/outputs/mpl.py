"""matplotlib for the figures: the non-interactive backend, and the one reproducible save (PDF and
PNG without dates or hash salts: two builds give the same bytes).

In a job of the workflow (grainbreak.core.jobs.in_job) matplotlib is imported without the property
lists of its docstrings: matplotlib writes the list of every artist class's settable properties into
the docstring of the class's set() as the class is defined (Artist.__init_subclass__ calls
matplotlib.artist.kwdoc, which reads the docstring of every setter), and into the docstrings that say
`%(Line2D:kwdoc)s`.  That was about 0.23 s of the 0.77 s of CPU that importing pyplot took in a job's
interpreter (medians of 10 alternating runs, on a host where the reference workload of
workflow/scripts/bench_pipeline.py took 1.4-1.7 s), spent on help() texts that a job never shows.
In a job kwdoc returns one line instead; the signatures of set() and everything drawn are unchanged
(tests/test_mpl.py: the bytes of a figure with and without).  Elsewhere (an interactive session, the
notebook's kernel) matplotlib is left as it is, and so it is in a job forked from the job server
(grainbreak.core.jobserver), which imported matplotlib once, before any job, as it is.
"""

from __future__ import annotations

import matplotlib

from ..core.jobs import in_job

matplotlib.use("Agg")

#: what matplotlib.artist.kwdoc returns in a job
NO_PROPERTY_LIST = "Properties: see matplotlib's documentation (not listed in a grainbreak job)."


def _no_property_list(artist):
    return NO_PROPERTY_LIST


if in_job():
    import matplotlib.artist  # noqa: E402  (before any of its subclasses is defined)

    matplotlib.artist.kwdoc = _no_property_list

import matplotlib.pyplot as plt  # noqa: E402

__all__ = ["plt", "save"]


def _reproducible(fig):
    matplotlib.rcParams["svg.hashsalt"] = "grainbreak"
    return {"pdf": {"metadata": {"CreationDate": None, "ModDate": None, "Producer": "grainbreak"}},
            "png": {"metadata": {"Software": "grainbreak"}}}


def _without_placeholder_layout(fig):
    """Leave the figure without a layout engine when the one it has does nothing.

    ``Figure.tight_layout`` lays the figure out once and then leaves a ``PlaceHolderLayoutEngine``
    behind, whose ``execute`` does nothing; but ``savefig`` sees *a* layout engine and so draws the
    whole figure once more, with drawing disabled, before it draws it for the file (matplotlib's
    ``print_figure``: "we need to trigger a draw before printing to make sure CL works"). With no
    engine at all that extra draw, a third of what ``savefig`` cost, is skipped; what is drawn
    is the same (tests/test_mpl.py compares the bytes both ways). Only when matplotlib's rcParams
    would not put another engine in its place (``figure.autolayout``, constrained layout).
    """
    from matplotlib.layout_engine import PlaceHolderLayoutEngine

    rc = matplotlib.rcParams
    if (isinstance(fig.get_layout_engine(), PlaceHolderLayoutEngine)
            and not rc["figure.autolayout"] and not rc["figure.constrained_layout.use"]):
        fig.set_layout_engine(None)


def save(fig, pdf_path, png_path, dpi):
    """PDF and PNG of a figure, without dates or hash salts (byte-reproducible), then closed."""
    meta = _reproducible(fig)
    _without_placeholder_layout(fig)
    fig.savefig(pdf_path, **meta["pdf"])
    fig.savefig(png_path, dpi=dpi, **meta["png"])
    plt.close(fig)
