"""What a build shows: the figures' data and drawings, the errata report (JSON, Markdown, HTML),
the page of the whole build, the parameter studies, and the manifest of reproducible bytes."""

from ..core.lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "figdata": ["fig5_data", "sec3_data", "curve_points", "fig5_dem_differences"],
    "figures": ["plot_fig5", "plot_sec3", "fig5_caption"],
    "captions": ["render", "fig5_context", "sec3_context", "study_context", "errata_context", "per_study"],
    "plots": ["plot_work_precision", "plot_study", "plot_crosscheck"],
    "report": ["build"],
    "report_md": ["to_markdown"],
    "report_html": ["to_html"],
    "report_extra": ["robustness_view", "release_view"],
    "robustness_plot": ["plot_robustness"],
    "fit_plot": ["plot_fit"],
    "site": ["site_html"],
    "studies": ["points", "chunk", "evaluate_point", "summarize", "values"],
    "manifest": ["NOT_REPRODUCIBLE", "TIMING_FILES", "compare", "write"],
})
