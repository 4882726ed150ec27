"""What the solvers return: the incremental solver's Curve, the event-driven EventPath, the state
at one Delta, and plain-JSON conversion of numpy values."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..model.geometry import CONTACTS

__all__ = ["jsonable", "Curve", "EventPath", "State", "zero_state"]

NC = len(CONTACTS)


def jsonable(x):
    """numpy arrays and scalars, nested in dicts, lists and tuples, as plain Python for JSON."""
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, dict):
        return {k: jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if isinstance(x, np.generic):
        return x.item()
    return x


@dataclass
class Curve:
    """Force-displacement curve and everything recorded per point.

    Points: Delta_push = k dmax / steps (k = 0..steps) plus, if the grain breaks, two points at
    Delta_b (just before and just after breakage; indices breakage['index_before'], ['index_after']).
    Arrays per point: q (unknowns, names q_names; rotations in rad), contact forces (F^n, F^s, M)
    per contact (names contacts), flags per contact: broken (bond broken), sliding (shear cap active),
    rolling (moment cap active), open (separated: (du)^n > 0; a lateral contact then carries
    nothing), capped_lateral (lateral cap reached); residual (max |equilibrium residual| / force scale);
    energies (cumulative W, E, D, E_rel; imbalance per step W - E - D - E_rel increment); Newton
    iterations and the condition number of the consistent tangent at each converged point.
    breakage: Delta_b, F_b, F_after (positive magnitudes), criterion, contact (first bond, in CONTACTS
    order, at which it is met), met (every bond:criterion met there), step, index_before/after,
    sliding/rolling/open_after, E_before, E_after, D_drop, E_released; None if no breakage by dmax.
    """

    rotations: str
    broken_tension: str
    broken_history: str
    params: dict
    q_names: tuple
    contacts: tuple
    Delta_push: np.ndarray
    F: np.ndarray
    q: np.ndarray
    forces: np.ndarray
    broken: np.ndarray
    sliding: np.ndarray
    rolling: np.ndarray
    open: np.ndarray
    capped_lateral: np.ndarray
    residual: np.ndarray
    W_ext: np.ndarray
    E_stored: np.ndarray
    D_friction: np.ndarray
    E_released: np.ndarray
    imbalance: np.ndarray
    iterations: np.ndarray
    tangent_cond: np.ndarray
    breakage: dict | None = None
    notes: list = field(default_factory=list)

    def column(self, name):
        """q column by name, e.g. curve.column('w3')."""
        return self.q[:, self.q_names.index(name)]

    def state_names(self, i, flag):
        """Names of the contacts with a flag ('sliding', 'open', ...) at point i."""
        return [n for n, f in zip(self.contacts, getattr(self, flag)[i]) if f]

    def to_dict(self):
        return {k: jsonable(getattr(self, k)) for k in self.__dataclass_fields__}


@dataclass
class EventPath:
    """Exact piecewise-linear path.  Points: 0, every event, the breakage point twice (before /
    after re-equilibration), dmax.  events: one dict per event point (Delta_push, kind, contact).
    forces: (F^n, F^s, M) of every contact (names contacts) at each point, broken: the bonds broken
    there -- exact at the points, and linear in Delta between two points of different Delta (the
    contact modes are fixed along a segment, so q and the forces are affine in Delta there)."""

    rotations: str
    broken_tension: str
    q_names: tuple
    Delta_push: np.ndarray
    F: np.ndarray
    q: np.ndarray
    events: list
    breakage: dict | None
    params: dict = field(default_factory=dict)
    contacts: tuple = ()
    forces: np.ndarray | None = None
    broken: np.ndarray | None = None

    def F_at(self, Delta_push, side="left"):
        """Force at pushes Delta_push (array), linear between event points.  At Delta_b itself
        side='left' gives the force before the drop, side='right' after it."""
        x = np.asarray(Delta_push, dtype=float)
        xp, fp = self.Delta_push, self.F
        if np.any(x < 0) or np.any(x > xp[-1] * (1 + 1e-12)):
            raise ValueError(f"Delta_push: values must lie in [0, {xp[-1]!r}]")
        j = np.searchsorted(xp, x, side=side)
        j = np.clip(j, 1, len(xp) - 1)
        x0, x1 = xp[j - 1], xp[j]
        w = np.divide(x - x0, x1 - x0, out=np.zeros_like(x), where=x1 > x0)
        return fp[j - 1] + w * (fp[j] - fp[j - 1])

    def to_dict(self):
        return {k: jsonable(getattr(self, k)) for k in self.__dataclass_fields__}


@dataclass
class State:
    """Converged (or trial) state of the incremental solver at one Delta."""

    Delta: float
    q: np.ndarray            # scaled unknowns (rotations multiplied by R)
    g: np.ndarray            # (NC, 3) relative displacements (du_n, du_s, dw)
    f: np.ndarray            # (NC, 3) forces (F^n, F^s, M)
    sp: np.ndarray           # (NC,) plastic slip
    wp: np.ndarray           # (NC,) plastic rotation
    broken: bool
    sliding: np.ndarray
    rolling: np.ndarray
    open: np.ndarray
    capped_lateral: np.ndarray
    F: float = 0.0           # compressive force on disc 4
    cond: float = 1.0        # condition number of the consistent tangent at this state
    residual: float = 0.0
    iterations: int = 0


def zero_state(nq):
    """The State at Delta = 0: nq zero unknowns, every contact unloaded, closed and sticking, the bonds intact."""
    z = np.zeros(NC, bool)
    return State(0.0, np.zeros(nq), np.zeros((NC, 3)), np.zeros((NC, 3)), np.zeros(NC), np.zeros(NC),
                 False, z.copy(), z.copy(), z.copy(), z.copy())
