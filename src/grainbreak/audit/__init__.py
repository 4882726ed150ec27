"""The audit: every printed equation item checked against the derivation or the laws in code
(references, comparison, correction search), the conventions and text, the breakage step and Sec. 3 as
mechanics (mechanics, micropolar, mechanics_impact), the Sec. 4 parameters, the Sec. 3 choices, the
impact of each erratum, the claims of Secs. 2.4 and 4, the release choice at breakage, and the
robustness of every verdict over what the paper leaves open."""

from ..core.lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "entry": ["STATUSES", "ERRATA", "Entry"],
    "check": ["run", "check_item"],
    "incremental": ["audit"],
    "conventions": ["extra_entries"],
    "mechanics": ["mechanics_entries"],
    "parameters": ["parameter_entries"],
    "sec3": ["sec3_entries"],
    "impact": ["impacts", "validity_at_paper_sets"],
    "claims": ["evaluate_claims"],
    "claims_file": ["load_claims"],
    "release": ["release_effect", "release_entry"],
    "robustness": ["sample", "evaluate_point", "oat_points"],
    "robustness_summary": ["summarize"],
})
