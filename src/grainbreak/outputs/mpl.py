"""matplotlib for the figures: the non-interactive backend, and the one reproducible save (PDF and
PNG without dates or hash salts: two builds give the same bytes)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

__all__ = ["plt", "save"]


def _reproducible(fig):
    matplotlib.rcParams["svg.hashsalt"] = "grainbreak"
    return {"pdf": {"metadata": {"CreationDate": None, "ModDate": None, "Producer": "grainbreak"}},
            "png": {"metadata": {"Software": "grainbreak"}}}


def save(fig, pdf_path, png_path, dpi):
    """PDF and PNG of a figure, without dates or hash salts (byte-reproducible), then closed."""
    meta = _reproducible(fig)
    fig.savefig(pdf_path, **meta["pdf"])
    fig.savefig(png_path, dpi=dpi, **meta["png"])
    plt.close(fig)
