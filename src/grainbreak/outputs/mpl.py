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
(tests/test_mpl.py: the bytes of a figure with and without).  The job server (grainbreak.core.jobserver),
which imports matplotlib once for the jobs it forks, imports it the same way (0.85-0.88 s of CPU
against 1.03-1.10 s for pyplot and its backends, five alternating runs, 2026-12-24).  Elsewhere (an
interactive session, the notebook's kernel) matplotlib is left as it is.
"""

from __future__ import annotations

import contextlib

import matplotlib

from ..core.jobs import NO_PROPERTY_LIST, in_job, no_property_lists

matplotlib.use("Agg")

if in_job():
    no_property_lists()  # before any of matplotlib's artist classes is defined

import matplotlib.pyplot as plt  # noqa: E402

__all__ = ["NO_PROPERTY_LIST", "plt", "save", "tight_layout"]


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


#: the two methods of matplotlib.axis.Axis that _ticks_once remembers for the length of one draw
TICK_METHODS = ("_update_ticks", "_get_ticklabel_bboxes")


@contextlib.contextmanager
def _ticks_once(axis_class=None):
    """For the length of the block, each Axis computes its ticks, and the boxes of its tick labels for
    a renderer, once: ``Axis._update_ticks`` and ``Axis._get_ticklabel_bboxes`` return what they
    returned the first time in the block.

    In one draw of a figure matplotlib asks each axis for them several times over, for nothing that
    changed in between: the Axes' title placement lays out every y axis whole (``Axis.get_tightbbox``,
    "update offsetText"), ``Axis.get_tightbbox`` and ``Axis.draw`` each compute the ticks and label
    boxes once for the axis label's place (``_get_tick_boxes_siblings``) and once more for the axis
    itself, and a spine asks for the ticks again.  Within one draw (or one tight layout) no Axes moves
    and no limit changes, so each later call gets what the first computed.  The block must not span a
    change of the figure (its size, a layout applied, an artist added): ``save`` opens one block per
    draw of the figure, ``tight_layout`` one for its layout.  Measured: Fig. 6 drawn and saved in a
    fresh interpreter took 3.06-3.43 s of CPU against 3.44-4.01 s without (three alternating runs, on a
    host where the reference workload of workflow/scripts/bench_pipeline.py took 1.8-2.6 s in that
    hour), and every figure of a clean build is the same bytes (tests/test_mpl.py; the manifest).  With a matplotlib
    whose Axis does not define both methods itself nothing is rebound.
    """
    import matplotlib.axis

    cls = matplotlib.axis.Axis if axis_class is None else axis_class
    if not all(callable(vars(cls).get(name)) for name in TICK_METHODS):
        yield
        return
    update_ticks, label_boxes = (vars(cls)[name] for name in TICK_METHODS)
    seen = {}  # the objects are kept with the results: their ids stay theirs

    def _update_ticks(self):
        key = ("ticks", id(self))
        if key not in seen:
            seen[key] = (self, update_ticks(self))
        return seen[key][1]

    def _get_ticklabel_bboxes(self, ticks, renderer):
        key = ("boxes", id(self), tuple(map(id, ticks)), id(renderer))
        if key not in seen:
            seen[key] = (self, list(ticks), renderer, label_boxes(self, ticks, renderer))
        return seen[key][3]

    cls._update_ticks, cls._get_ticklabel_bboxes = _update_ticks, _get_ticklabel_bboxes
    try:
        yield
    finally:
        cls._update_ticks, cls._get_ticklabel_bboxes = update_ticks, label_boxes


@contextlib.contextmanager
def _each_draw_ticks_once(fig):
    """Every draw of `fig` in the block (savefig's, and the one it makes first for a layout engine)
    with its own _ticks_once."""
    cls_draw = type(fig).draw

    def draw(renderer):
        with _ticks_once():
            return cls_draw(fig, renderer)

    fig.draw = draw
    try:
        yield
    finally:
        del fig.draw


class _EachBboxOnce:
    """matplotlib.artist as matplotlib._tight_layout sees it during one grainbreak.outputs.mpl.tight_layout:
    its _get_tightbbox_for_layout_only remembers what it returned for each (Axes, renderer); every other
    name is matplotlib.artist's own."""

    def __init__(self, artist_module):
        self._module, self._seen = artist_module, {}

    def __getattr__(self, name):
        return getattr(self._module, name)

    def _get_tightbbox_for_layout_only(self, obj, *args, **kwargs):
        key = (id(obj), tuple(map(id, args)), tuple(sorted(kwargs.items())))
        if key not in self._seen:  # the objects are kept with the result: their ids stay theirs
            self._seen[key] = (obj, args, self._module._get_tightbbox_for_layout_only(obj, *args, **kwargs))
        return self._seen[key][2]


def tight_layout(fig, **kwargs):
    """``fig.tight_layout(**kwargs)``, with each Axes' tight bounding box computed once instead of twice.

    With a ``rect``, matplotlib's ``get_tight_layout_figure`` calls ``_auto_adjust_subplotpars`` twice,
    the second time with the rectangle moved by the margins the first found; nothing of the figure
    changes in between, and each call asks every Axes for its tight bounding box (its ticks and labels
    laid out again): the second half of the work gives what the first did.  Here the Axes' boxes of the
    first call are handed to the second (only the calls ``_tight_layout`` makes itself: an Axes asking
    its children goes to matplotlib as before), so the subplot parameters and every byte drawn are the
    same (tests/test_mpl.py).  If matplotlib's ``_tight_layout`` does not reach the function through the
    module name this expects, ``fig.tight_layout`` runs as it is.  Either way each axis's ticks and
    tick-label boxes are computed once for the layout (_ticks_once).
    """
    import matplotlib._tight_layout as layout
    import matplotlib.artist

    if getattr(layout, "martist", None) is not matplotlib.artist:
        with _ticks_once():
            fig.tight_layout(**kwargs)
        return
    layout.martist = _EachBboxOnce(matplotlib.artist)
    try:
        with _ticks_once():
            fig.tight_layout(**kwargs)
    finally:
        layout.martist = matplotlib.artist


def save(fig, pdf_path, png_path, dpi):
    """PDF and PNG of a figure, without dates or hash salts (byte-reproducible), then closed."""
    meta = _reproducible(fig)
    _without_placeholder_layout(fig)
    with _each_draw_ticks_once(fig):  # each axis's ticks computed once per draw (_ticks_once)
        fig.savefig(pdf_path, **meta["pdf"])
        fig.savefig(png_path, dpi=dpi, **meta["png"])
    plt.close(fig)
