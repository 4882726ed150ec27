"""The model without symbols (numpy only, never sympy): the geometry of the six discs, the contact
laws (13)-(22), which stiffness each contact uses, the parameters and the rules of Sec. 4, the named
choices, the paper's route through breakage as disc states (route) and the Sec. 3 element
(homogenization)."""

from ..core.lazy import exports

__all__, __getattr__, __dir__ = exports(__name__, {
    "geometry": ["CONTACTS", "CONTACT_NAMES", "DISC_CENTRES", "Contact"],
    "parameters": ["MODEL_PARAMETERS", "STIFFNESSES", "check_value", "resolve", "resolve_choices", "sec4_rules"],
    "choices": ["CHOICES"],
    "stiffness": ["STIFFNESS", "contact_stiffness_names"],
    "homogenization": ["element", "along_curve", "along_events", "closed_form_path"],
    "route": ["states", "disc_balance", "stored_energy"],
})
