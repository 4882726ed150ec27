"""matplotlib in a job (grainbreak.outputs.mpl): imported without the property lists of its
docstrings, and drawing the same bytes as without that -- a figure of ours, PDF and PNG."""

import json
import subprocess
import sys

from grainbreak.core.paths import REPO
from grainbreak.generated import cache as artefacts

#: draws Fig. 7 (its data computed from the generated code, as the rule does) into argv[2], as a job
#: when argv[1] is "job" (grainbreak.core.jobs.start called first, as every job script does)
DRAW = """
import inspect, json, sys, types
from grainbreak.core import jobs
if sys.argv[1] == "job":
    jobs.start(types.SimpleNamespace(log=[sys.argv[2] + "/log.txt"], params={}, output=[]))
from grainbreak.generated import loader as codegen
from grainbreak.config import validate as config
from grainbreak.outputs.figdata import sec3_data
from grainbreak.outputs.figures import plot_sec3
from grainbreak.outputs import mpl
from matplotlib.lines import Line2D
cfg = config.load_config(%(config)r)
plot_sec3(sec3_data(cfg, "fig7", codegen.load_module(%(derived)r), codegen.load_module(%(printed)r)),
          sys.argv[2] + "/f.pdf", sys.argv[2] + "/f.png")
print(json.dumps({"in_job": jobs.in_job(), "doc": Line2D.set.__doc__,
                  "signature": str(inspect.signature(Line2D.set)), "marker": mpl.NO_PROPERTY_LIST}))
"""


def _draw(mode, folder):
    code = DRAW % {"config": REPO + "/config/config.yaml", "derived": artefacts.derived_module().__file__,
                   "printed": artefacts.printed_module().__file__}
    folder.mkdir()
    out = subprocess.run([sys.executable, "-c", code, mode, str(folder)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-3000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_a_job_imports_matplotlib_without_property_lists_and_draws_the_same_bytes(tmp_path):
    job, plain = _draw("job", tmp_path / "job"), _draw("plain", tmp_path / "plain")
    assert job["in_job"] is True and plain["in_job"] is False
    # the property list is left out in the job only: a reader's session keeps matplotlib's docs
    assert job["marker"] in job["doc"]
    assert plain["marker"] not in plain["doc"] and "linewidth" in plain["doc"]
    # what set() accepts is the same
    assert job["signature"] == plain["signature"] and "linewidth" in job["signature"]
    for name in ("f.pdf", "f.png"):
        a, b = (tmp_path / "job" / name).read_bytes(), (tmp_path / "plain" / name).read_bytes()
        assert len(a) > 1000 and a == b, name


def test_save_skips_the_draw_for_the_layout_engine_tight_layout_leaves_and_writes_the_same_bytes(tmp_path,
                                                                                                 monkeypatch):
    """tight_layout leaves a placeholder layout engine, for which savefig drew the whole figure once more
    before drawing it into the file: save() takes it away first (one draw per file, not two), and the
    PDF and PNG are the bytes drawn with it."""
    from matplotlib.figure import Figure

    from grainbreak.config import validate as config
    from grainbreak.generated import loader
    from grainbreak.outputs import mpl
    from grainbreak.outputs.figdata import sec3_data
    from grainbreak.outputs.figures import plot_sec3

    data = sec3_data(config.load_config(REPO + "/config/config.yaml"), "fig7",
                     loader.load_module(artefacts.derived_module().__file__),
                     loader.load_module(artefacts.printed_module().__file__))
    draws = []
    real_draw = Figure.draw

    def counted(self, renderer):
        draws.append(type(renderer).__name__)
        return real_draw(self, renderer)

    monkeypatch.setattr(Figure, "draw", counted)
    out = {}
    for kind in ("now", "with_engine"):
        if kind == "with_engine":
            monkeypatch.setattr(mpl, "_without_placeholder_layout", lambda fig: None)
        draws.clear()
        (tmp_path / kind).mkdir()
        plot_sec3(data, str(tmp_path / kind / "f.pdf"), str(tmp_path / kind / "f.png"))
        out[kind] = len(draws)
    assert out == {"now": 2, "with_engine": 4}
    for name in ("f.pdf", "f.png"):
        a, b = (tmp_path / "now" / name).read_bytes(), (tmp_path / "with_engine" / name).read_bytes()
        assert len(a) > 1000 and a == b, name


def _layout_figure(kind):
    """Four Axes (log and linear, a colorbar, a suptitle) laid out with a rect, by matplotlib's own
    Figure.tight_layout ("plain") or by grainbreak.outputs.mpl.tight_layout."""
    import numpy as np

    from grainbreak.outputs import mpl

    fig, axes = mpl.plt.subplots(2, 2, figsize=(8, 6))
    x = np.logspace(-6, 2, 40)
    axes[0, 0].loglog(x, x**2)
    axes[0, 0].set_ylabel("error, relative")
    axes[0, 1].semilogx(x, np.sin(np.log(x)))
    axes[0, 1].set_title("a title\non two lines")
    m = axes[1, 0].pcolormesh(np.arange(5), np.arange(4), np.arange(12.0).reshape(3, 4), shading="flat")
    fig.colorbar(m, ax=axes[1, 0])
    axes[1, 1].plot([0, 1], [1e5, 3e5])
    axes[1, 1].set_xlabel("Δ (µm)")
    fig.suptitle("a suptitle", fontsize=9)
    if kind == "plain":
        fig.tight_layout(rect=(0, 0.05, 1, 0.95))
    else:
        mpl.tight_layout(fig, rect=(0, 0.05, 1, 0.95))
    return fig


def test_tight_layout_asks_each_axes_for_its_box_once_and_lays_out_and_draws_what_matplotlib_does(tmp_path,
                                                                                                  monkeypatch):
    """With a rect, matplotlib computes every Axes' tight box twice (the second time for nothing that
    changed); grainbreak's tight_layout computes it once, and gives the same subplot parameters and the
    same PNG and PDF bytes."""
    import matplotlib._tight_layout
    import matplotlib.artist

    from grainbreak.outputs import mpl

    real = matplotlib.artist._get_tightbbox_for_layout_only
    asked = []

    def counted(obj, *args, **kwargs):
        asked.append(obj)
        return real(obj, *args, **kwargs)

    monkeypatch.setattr(matplotlib.artist, "_get_tightbbox_for_layout_only", counted)
    out = {}
    for kind in ("plain", "memo"):
        asked.clear()
        fig = _layout_figure(kind)
        top = [obj for obj in asked if obj in fig.axes]
        out[kind] = {"per_axes": sorted({top.count(ax) for ax in fig.axes}),
                     "pars": [getattr(fig.subplotpars, k) for k in ("left", "bottom", "right", "top", "wspace", "hspace")]}
        (tmp_path / kind).mkdir()
        mpl.save(fig, str(tmp_path / kind / "f.pdf"), str(tmp_path / kind / "f.png"), dpi=80)
        assert matplotlib._tight_layout.martist is matplotlib.artist  # given back
    assert len(fig.axes) == 5 and out["plain"]["per_axes"] == [2] and out["memo"]["per_axes"] == [1]
    assert out["memo"]["pars"] == out["plain"]["pars"]
    assert out["plain"]["pars"][1] > 0.05 and out["plain"]["pars"][3] < 0.95  # the rect was used
    for name in ("f.pdf", "f.png"):
        a, b = (tmp_path / "plain" / name).read_bytes(), (tmp_path / "memo" / name).read_bytes()
        assert len(a) > 1000 and a == b, name


def test_tight_layout_is_matplotlibs_own_when_matplotlib_does_not_reach_the_box_by_the_expected_name(
        monkeypatch):
    """A matplotlib whose _tight_layout does not call matplotlib.artist under the name `martist` gets
    nothing rebound: Figure.tight_layout runs as it is; and after an error the name is given back."""
    import types

    import matplotlib._tight_layout
    import matplotlib.artist

    from grainbreak.outputs import mpl

    other = types.SimpleNamespace(_get_tightbbox_for_layout_only=matplotlib.artist._get_tightbbox_for_layout_only)
    monkeypatch.setattr(matplotlib._tight_layout, "martist", other)
    seen = []
    monkeypatch.setattr(mpl.plt.Figure, "tight_layout",
                        lambda self, **kw: seen.append(matplotlib._tight_layout.martist))
    fig = mpl.plt.figure()
    mpl.tight_layout(fig, rect=(0, 0, 1, 1))
    assert seen == [other] and matplotlib._tight_layout.martist is other
    monkeypatch.setattr(matplotlib._tight_layout, "martist", matplotlib.artist)

    def fails(self, **kw):
        assert isinstance(matplotlib._tight_layout.martist, mpl._EachBboxOnce)
        raise RuntimeError("layout failed")

    monkeypatch.setattr(mpl.plt.Figure, "tight_layout", fails)
    try:
        mpl.tight_layout(fig)
    except RuntimeError:
        pass
    assert matplotlib._tight_layout.martist is matplotlib.artist
    mpl.plt.close(fig)


def test_each_axis_computes_its_ticks_once_per_draw_and_the_layout_and_the_files_are_matplotlibs(tmp_path,
                                                                                                   monkeypatch):
    """In a layout and in each draw matplotlib computes an axis's ticks (and its tick labels' boxes) up to
    four times, for nothing that changed in between; grainbreak's tight_layout and save compute them once
    per axis for the layout and once per file, and give the same subplot parameters and the same bytes."""
    import contextlib

    import matplotlib.axis

    from grainbreak.outputs import mpl

    real = vars(matplotlib.axis.Axis)["_update_ticks"]
    asked = []

    def counted(self):
        asked.append(self)
        return real(self)

    monkeypatch.setattr(matplotlib.axis.Axis, "_update_ticks", counted)
    out = {}
    for kind in ("once", "plain"):
        if kind == "plain":
            monkeypatch.setattr(mpl, "_ticks_once", lambda axis_class=None: contextlib.nullcontext())
        asked.clear()
        fig = _layout_figure("memo")
        layout = [asked.count(a) for a in dict.fromkeys(asked)]
        pars = [getattr(fig.subplotpars, k) for k in ("left", "bottom", "right", "top", "wspace", "hspace")]
        asked.clear()
        (tmp_path / kind).mkdir()
        mpl.save(fig, str(tmp_path / kind / "f.pdf"), str(tmp_path / kind / "f.png"), dpi=80)
        saved = [asked.count(a) for a in dict.fromkeys(asked)]
        out[kind] = {"layout": sorted(set(layout)), "save": sorted(set(saved)), "axes": len(layout), "pars": pars}
        assert vars(matplotlib.axis.Axis)["_update_ticks"] is counted  # given back
        assert "draw" not in vars(fig)
    assert out["once"]["axes"] == out["plain"]["axes"] >= 10  # both axes of 4 Axes, and the colorbar's
    assert out["once"]["layout"] == [1] and out["once"]["save"] == [2]  # once in the layout, once per file
    assert max(out["plain"]["layout"]) >= 3 and max(out["plain"]["save"]) >= 6  # matplotlib's own
    assert out["once"]["pars"] == out["plain"]["pars"]
    for name in ("f.pdf", "f.png"):
        a, b = (tmp_path / "plain" / name).read_bytes(), (tmp_path / "once" / name).read_bytes()
        assert len(a) > 1000 and a == b, name


def test_what_the_ticks_memo_remembers_lasts_one_draw_and_nothing_is_rebound_on_another_matplotlib(tmp_path):
    """A figure changed between two draws inside save's block is drawn as changed (each draw has its
    memo of its own); the methods are given back after an error; a class that does not define both
    methods itself is left alone."""
    import contextlib

    import matplotlib.axis
    import pytest

    from grainbreak.outputs import mpl

    def draw_twice(folder, memo):
        fig, ax = mpl.plt.subplots(figsize=(3, 2))
        ax.plot([0, 10], [0, 1e5])
        ax.set_title("t")
        folder.mkdir()
        with mpl._each_draw_ticks_once(fig) if memo else contextlib.nullcontext():
            fig.savefig(folder / "a.png", dpi=50)
            ax.set_xlim(0, 1000)  # other ticks, other labels
            fig.savefig(folder / "b.png", dpi=50)
        mpl.plt.close(fig)
        return [(folder / n).read_bytes() for n in ("a.png", "b.png")]

    memo, plain = draw_twice(tmp_path / "memo", True), draw_twice(tmp_path / "plain", False)
    assert memo == plain and memo[0] != memo[1]
    real = {n: vars(matplotlib.axis.Axis)[n] for n in mpl.TICK_METHODS}
    with pytest.raises(RuntimeError), mpl._ticks_once():
        assert all(vars(matplotlib.axis.Axis)[n] is not real[n] for n in mpl.TICK_METHODS)
        raise RuntimeError
    assert {n: vars(matplotlib.axis.Axis)[n] for n in mpl.TICK_METHODS} == real

    class Other:
        def _update_ticks(self):
            return []

    before = dict(vars(Other))
    with mpl._ticks_once(Other):
        assert dict(vars(Other)) == before
    assert dict(vars(Other)) == before
