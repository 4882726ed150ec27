"""Symbolic derivation (sympy) of the six-disc model from the geometry and the contact laws.

Starts from geometry.CONTACTS and contact.py ((13)-(22)); never from the paper's energy
expressions.  Produces, as named expressions over the model parameters:

* the free energy psi of the assembly (sum of contact spring energies, Sec. 2.4 (26)),
* the equilibrium of the symmetric, rotation-free kinematics (23) -> K1e, K2e (35), F(Delta) (34),
* every contact's relative displacements per unit Delta (used by the criteria and the report),
* the breakage displacement for the tension (3-2), shear (4-3/4-2) and moment criteria,
* the energy-balance rotation theta_b of (38)-(41), under each named choice,
* the force just after breakage (43), under each named choice,
* check quantities: the torques on the discs in the symmetric solution (does anything want to rotate?).

`derive()` returns a Derivation; `save()` writes it as the DAG artefact (JSON with parseable strings
and LaTeX) and `grainbreak.codegen` turns it into sympy-free numerical code.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import lru_cache

import sympy as sp

from ..core.jsonio import write_json, write_text
from ..model import contact as cl
from ..model.choices import BROKEN_CONTACT_TENSION, THETA_B_ENERGY
from ..model.geometry import CONTACTS, Contact
from ..model.stiffness import STIFFNESS
from .gcdmemo import shared_gcd_terms
from .parsing import parse
from .symbols import S

__all__ = ["Quantity", "Derivation", "canonical", "at", "derive", "save", "load", "to_record", "dof_symbols",
           "contact_kinematics", "exact_normal", "stiffness", "symmetric_kinematics", "THETA_B_ENERGY",
           "BROKEN_CONTACT_TENSION", "Lazy"]


@dataclass
class Quantity:
    name: str
    expr: sp.Expr
    meaning: str
    eq: str = ""
    args: tuple = ()


@dataclass
class Derivation:
    quantities: dict = field(default_factory=dict)

    def add(self, name, expr, meaning, eq=""):
        expr = sp.sympify(expr)
        args = tuple(sorted(str(s) for s in expr.free_symbols))
        self.quantities[name] = Quantity(name, expr, meaning, eq, args)
        return expr

    def __getitem__(self, name):
        return self.quantities[name].expr


@lru_cache(maxsize=None)
def canonical(expr):
    """The canonical form of a rational function: sympy's factor (irreducible factors of numerator and
    denominator, each normalized, common ones cancelled).  It cancels by itself, so a cancel before it
    changes nothing but the time (it was the slowest step of the derivation: 2.3 of 5.2 s).  Memoized
    on the expression (factor is a function of it alone): the derivation asks for the canonical form of
    the same expression again in 18 of its 47 calls (0.4 of its 2.2 s of CPU)."""
    return sp.factor(expr)


def at(expr, values: dict):
    """expr with each symbol of `values` replaced by its value: what ``expr.subs(values)`` gives here,
    in less time.  When every key is a Symbol and no value contains a key, this is xreplace: every
    node that holds a key is rebuilt once, from its arguments with all keys replaced, found by one
    dictionary look-up per node.  subs replaces one key after the other and, at every node, compares
    each argument with its replacement (sympy's _aresame), which was a third of the derivation's time.
    Anything else is left to subs.  With sympy's automatic evaluation the two give the same expressions
    here: the artefact is the same bytes (tests/test_fast_sympy.py).  Measured (2026-12-24, 4
    alternating in-process runs of derive() each): 3.95-5.94 s of CPU with subs, 2.62-3.01 s with at."""
    keys = tuple(values)
    if all(isinstance(k, sp.Symbol) for k in keys) and not any(
            isinstance(v, sp.Basic) and v.has(*keys) for v in values.values()):
        return sp.sympify(expr).xreplace({k: sp.sympify(v) for k, v in values.items()})
    return expr.subs(values)


def dof_symbols():
    """Displacements and rotations of the discs: ux{d}, uy{d}, w{d} (discs 1-6)."""
    return {d: (sp.Symbol(f"ux{d}", real=True), sp.Symbol(f"uy{d}", real=True),
                sp.Symbol(f"w{d}", real=True)) for d in range(1, 7)}


def exact_normal(c: Contact):
    """The unit normal of contact c with sympy entries: (p, q sqrt(3)) of geometry's normal_parts."""
    p, q = c.normal_parts()
    return (sp.Rational(p.numerator, p.denominator), sp.Rational(q.numerator, q.denominator) * sp.sqrt(3))


def contact_kinematics(c: Contact, q, R):
    """((du)^n, (du)^s, dw) of contact c for the disc DOFs q ((19)-(22))."""
    n = exact_normal(c)
    (uxa, uya, wa), (uxb, uyb, wb) = q[c.a], q[c.b]
    du_n, du_s = cl.normal_shear((uxa, uya), (uxb, uyb), wa, wb, n, R)
    return sp.expand(du_n), sp.expand(du_s), sp.expand(cl.relative_rotation(wa, wb))


def stiffness(c: Contact, stage: str):
    """(kn, ks, km) of contact c before ('pre') or after ('post') breakage (Sec. 2.2 (1)-(4)), as the
    symbols of grainbreak.model.stiffness; 0 where the law has no such spring ((18): a lateral contact
    has a horizontal force only, no shear, no moment)."""
    return tuple(S(k) if k else 0 for k in STIFFNESS[(c.kind, stage)])


def contact_energy(c, q, R, stage, *, drop_normal=False, moment=True):
    """Stored energy of contact c (linear springs of contact.py, below every cap)."""
    du_n, du_s, dw = contact_kinematics(c, q, R)
    kn, ks, km = stiffness(c, stage)
    if drop_normal:
        kn = 0
    if not moment:
        km = 0
    return cl.spring_energy(du_n, du_s, dw, kn, ks, km, R)


def symmetric_kinematics(q):
    """The paper's kinematics of the elastic stage: (23) and omega = 0 for every disc, disc 1 and
    the lateral discs fixed, disc 4 fixed in x with y-displacement Delta."""
    u, v, Delta = S("u"), S("v"), S("Delta")
    sub = {}
    for d in (1, 5, 6):
        sub.update({q[d][0]: 0, q[d][1]: 0})
    sub.update({q[2][0]: u, q[3][0]: -u, q[2][1]: v, q[3][1]: v, q[4][0]: 0, q[4][1]: Delta})
    sub.update({q[d][2]: 0 for d in range(1, 7)})
    return sub


@shared_gcd_terms()
def derive() -> Derivation:
    """The derivation (module docstring), with sympy's gcd_terms remembered meanwhile
    (grainbreak.symbolic.gcdmemo: the same expressions, in less time)."""
    out = Derivation()
    R, Delta, u, v, theta = S("R"), S("Delta"), S("u"), S("v"), S("theta")
    q = dof_symbols()
    sym = symmetric_kinematics(q)

    # --- per-contact kinematics and energies under (23) -------------------------------
    psi_pre = 0
    for c in CONTACTS:
        du_n, du_s, dw = (at(e, sym) for e in contact_kinematics(c, q, R))
        tag = c.name.replace("-", "")
        out.add(f"du_n_{tag}", du_n, f"(du)^n of contact {c.name} in the kinematics (23), separation > 0", "20")
        out.add(f"du_s_{tag}", du_s, f"(du)^s of contact {c.name} in the kinematics (23)", "21")
        e = at(contact_energy(c, q, R, "pre"), sym)
        psi_pre += e
        for x in (u, Delta, v):
            out.add(f"dpsi{tag}_d{x}", sp.expand(sp.diff(e, x)), f"coefficient of d{x} in dpsi^({c.name})", "27-32")
    out.add("psi_pre", sp.expand(psi_pre), "free energy of the assembly before breakage, psi(u, v, Delta)", "26")

    # --- equilibrium: d psi/du = d psi/dv = 0; F = d psi / d Delta (24)-(25) ------------
    for x in (u, v, Delta):
        out.add(f"eq33_d{x}", sp.expand(sp.diff(psi_pre, x)), f"coefficient of d{x} in dW = dpsi", "33")
    # d psi/du = d psi/dv = 0 is linear in (u, v): Cramer's rule (what sympy's solve finds, without its
    # general machinery; canonical(.) gives the canonical form either way)
    grad = [sp.expand(sp.diff(psi_pre, x)) for x in (u, v)]
    (a11, a12), (a21, a22) = ([e.coeff(x) for x in (u, v)] for e in grad)
    b1, b2 = (-at(e, {u: 0, v: 0}) for e in grad)
    det = a11 * a22 - a12 * a21
    sol = {u: (b1 * a22 - a12 * b2) / det, v: (a11 * b2 - b1 * a21) / det}
    K1e = out.add("K1e", canonical(sol[u] / Delta), "u / Delta in the elastic stage", "35")
    K2e = out.add("K2e", canonical(sol[v] / Delta), "v / Delta in the elastic stage", "35")
    F_uv = out.add("F_uv", sp.expand(sp.diff(psi_pre, Delta)), "F as a function of u, v, Delta", "34")
    out.add("k_pre", canonical(at(F_uv, {u: K1e * Delta, v: K2e * Delta}) / Delta),
                    "secant stiffness F / Delta of the elastic stage", "34")
    lin = {u: K1e * Delta, v: K2e * Delta}
    psi_before = sp.expand(psi_pre)
    for c in CONTACTS:
        tag = c.name.replace("-", "")
        for kind in ("n", "s"):
            out.add(f"r{kind}_{tag}", canonical(at(out[f"du_{kind}_{tag}"], lin) / Delta),
                    f"(du)^{kind} of contact {c.name} per unit Delta at equilibrium", "20-21")

    # --- does any disc want to rotate? torque = d psi / d omega at the symmetric solution --
    free = dict(sym)
    for d in (1, 2, 3, 4):
        free.pop(q[d][2])
    psi_free = sum(at(contact_energy(c, q, R, "pre"), free) for c in CONTACTS)
    for d in (1, 2, 3, 4):
        torque = at(sp.expand(at(sp.diff(psi_free, q[d][2]), {q[k][2]: 0 for k in (1, 2, 3, 4)})), lin)
        out.add(f"torque_{d}", canonical(torque / (R * Delta)),
                f"d psi / d omega_{d} / (R Delta) at the rotation-free equilibrium (0 = no rotation wanted)",
                "2.4(1)")

    # --- breakage displacement per criterion (Sec. 2.2 criteria, (36)-(37)) ------------
    C_N, C_S = S("C_N"), S("C_S")
    k1n, k1s = S("k1n"), S("k1s")
    out.add("Delta_b_tension", canonical(C_N / (k1n * out["rn_32"])),
            "signed Delta at which F^n(3-2) = C_N (reachable only if negative)", "36")
    out.add("Delta_b_shear", canonical(C_S / (k1s * out["rs_43"])),
            "signed Delta at which F^s(4-3) = C_S (|F^s(4-2)| equal by symmetry; sign by |.|)", "37")

    # --- energy balance at breakage (38)-(41), one block per choice --------------------
    out.add("psi_before", psi_before, "free energy just before breakage (u, v, Delta)", "39")
    for key in ((choice, tension) for choice in THETA_B_ENERGY for tension in BROKEN_CONTACT_TENSION):
        for args in energy_balance(key, psi_before, lin):
            out.add(*args)
    return out


def energy_balance(key, psi_before, lin):
    """The quantities of (38)-(43) under one choice (theta_b_energy, broken_contact_tension): psi
    just after breakage, the coefficients of psi_after - psi_before in theta, theta_b, F just after
    breakage.  Returns (name, expr, meaning, eq) in the order they are added."""
    choice, tension = key
    R, Delta, theta = S("R"), S("Delta"), S("theta")
    q = dof_symbols()
    sym = symmetric_kinematics(q)
    # Disc rotations of assumption 3 and (38): discs 4 and 1 clockwise by theta, disc 3
    # counter-clockwise by theta, disc 2 fixed.
    rot = {q[4][2]: -theta, q[1][2]: -theta, q[3][2]: theta, q[2][2]: 0}
    sym_rot = {**{k: val for k, val in sym.items() if k not in rot}, **rot}
    res = []
    psi_after = 0
    for c in CONTACTS:
        broken_tension = tension == "none" and c.name == "3-2"
        if choice == "paper_38":
            # (38) names the relative rotations of 4-3 and 3-1 only, and the shear
            # displacements keep their values (no R(omega_a+omega_b) term).
            e = at(contact_energy(c, q, R, "post", drop_normal=broken_tension, moment=False), sym)
            if c.name in ("4-3", "3-1"):
                km = stiffness(c, "post")[2]
                dw = cl.relative_rotation(*(rot[q[d][2]] for d in (c.a, c.b)))
                e += km * R**2 * dw**2 / 2
        else:
            e = at(contact_energy(c, q, R, "post", drop_normal=broken_tension), sym_rot)
        psi_after += e
    key = f"{choice}__{tension}"
    psi_after = sp.expand(psi_after)
    res.append((f"psi_after__{key}", psi_after,
                f"free energy just after breakage ({choice}, broken tension: {tension})", "40"))
    # psi_before = psi_after at the same u, v, Delta: a quadratic a th^2 + b th + c = 0.
    # Take the theta-coefficients in (u, v, Delta) first, then insert u = K1e Delta, v = K2e
    # Delta into those small expressions (expanding the substituted energy is far slower).
    gap = sp.Poly(sp.expand(psi_after - psi_before), theta)
    a2, a1, a0 = (gap.coeff_monomial(theta**p) for p in (2, 1, 0))
    a1 = canonical(at(a1, lin) / Delta)
    a0 = canonical(at(a0, lin) / Delta**2)
    res.append((f"theta_quad_a__{key}", canonical(a2), "theta^2 coefficient of psi_after - psi_before", "41"))
    res.append((f"theta_quad_b__{key}", a1, "theta^1 coefficient / Delta", "41"))
    res.append((f"theta_quad_c__{key}", a0, "theta^0 coefficient / Delta^2", "41"))
    theta_rad = canonical(-a0 / a2)
    res.append((f"theta_rad__{key}", theta_rad,
                f"(theta_b / Delta_b)^2 when the linear term vanishes ({choice}, {tension})", "41"))
    if a1 == 0:
        res.append((f"theta_b__{key}", sp.sqrt(theta_rad) * S("Delta_b"),
                    f"theta_b from psi_before = psi_after ({choice}, {tension})", "41"))
    # F just after breakage: d psi_after / d Delta at the same u, v (42) = f0 Delta + f1 R theta
    F_after = sp.expand(sp.diff(psi_after, Delta))
    res.append((f"F_after0__{key}", canonical(at(at(F_after, {theta: 0}), lin) / Delta),
                f"F just after breakage / Delta_b, rotation part excluded ({choice}, {tension})", "43"))
    res.append((f"F_after_theta__{key}", canonical(sp.diff(F_after, theta) / R),
                f"d F_after / d theta / R ({choice}, {tension}); 0 when rotations do not enter", "43"))
    return res


def to_record(qty: Quantity) -> dict:
    """A quantity as stored in the artefact (the parser re-applies the symbol assumptions)."""
    return {
        "expr": sp.sstr(qty.expr, full_prec=True),
        "latex": sp.latex(qty.expr),
        "args": list(qty.args),
        "meaning": qty.meaning,
        "eq": qty.eq,
    }


def save(der: Derivation, json_path, tex_path):
    """Write the artefact: JSON (parseable strings + LaTeX) and a LaTeX rendering."""
    records = {name: to_record(q) for name, q in der.quantities.items()}
    write_json(json_path, {"sympy": sp.__version__, "quantities": records})
    tex = ["% Derived by grainbreak.derivation from geometry and contact laws (13)-(22)\n"]
    for name, rec in records.items():
        label = name.replace("_", r"\_")
        tex += [f"% {name}: {rec['meaning']} (eq. {rec['eq']})\n", f"\\[ \\mathtt{{{label}}} = {rec['latex']} \\]\n\n"]
    write_text(tex_path, "".join(tex))


def load(json_path) -> dict:
    """Read the artefact back into sympy expressions with the restricted parser (no eval)."""
    data = json.load(open(json_path))
    out = {}
    for name, rec in data["quantities"].items():
        out[name] = parse(rec["expr"], rec["args"], where=f"{json_path}:{name}")
    return out


class Lazy(dict):
    """The artefact as a mapping whose expressions are parsed on first access (the same values as
    load(): a check that needs two quantities parses two)."""

    def __init__(self, json_path):
        super().__init__()
        self.path = json_path
        with open(json_path) as fh:
            self.records = json.load(fh)["quantities"]

    def __missing__(self, name):
        rec = self.records[name]
        self[name] = e = parse(rec["expr"], rec["args"], where=f"{self.path}:{name}")
        return e

    def __contains__(self, name):
        return name in self.records
