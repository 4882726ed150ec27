"""The solutions of the model (numpy only): the closed form of the elastic stage and the breakage
point (scalar and vectorized, evaluated with generated code), the incremental quasi-static solver and
the exact event-driven path, sharing one assembly and one classification of the contact laws."""

from ..core.lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "closedform": ["Breakage", "evaluate", "breakage", "breakage_point_vectorized", "elastic_vector"],
    "criteria": ["reachability", "governing", "governing_vector"],
    "incremental": ["solve", "Curve"],
    "events": ["solve_events", "EventPath"],
    "release": ["violations", "check_release"],
})
