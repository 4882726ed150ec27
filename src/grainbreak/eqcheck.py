"""The audit: every printed equation item checked against the derivation or against the
equations it claims to follow from.

For each item of paper/equations/*.yaml a reference ("expected") expression is built -- from the
derivation artefact (Sec. 2.4), from the contact laws and kinematics in code (Secs. 1-3), or from
other printed equations (steps of the paper's own argument).  The printed item is then compared
three ways: exact symbolic comparison (cancel of the difference), numeric spot checks at random
parameters, and a dimension check of both sides.  Where it differs, `search_correction` looks
for the smallest edit of the printed tree (a dropped or extra term, a sign, a factor, a power, a
swapped symbol or index) that makes it hold, and confirms the corrected form exactly.
"""

from __future__ import annotations

import itertools
from dataclasses import asdict, dataclass, field

import numpy as np
import sympy as sp

from . import contact as cl
from . import units
from .parsing import parse
from .symbols import S

STATUSES = ("consistent", "typo", "inconsistent", "missing", "duplicate", "unit", "ambiguous", "unverifiable")
N_POINTS = 7
REL_TOL = 1e-9
THC = S("theta_c")
X1, X2 = sp.symbols("x1 x2", real=True)

# dimensions of the index-notation fields (2-D: stress = force per length, couple stress = force)
FIELD_UNITS = {"n": "1", "t": "1", "u": "m", "u_a": "m", "u_b": "m", "du": "m", "eps": "1", "eps_p": "1",
               "eps_pn": "1", "eps_pt": "1", "kappa": "1/m", "kappa_p": "1/m", "sigma": "N/m", "mu": "N",
               "d_eps_p": "1", "d_kappa_p": "1/m", "delta": "1", "e3": "1", "Int": None, "D": None, "Diff": None}


@dataclass
class Expected:
    expr: object = None  # reference for the printed rhs (or lhs - rhs in mode 'zero')
    reference: str = ""
    mode: str = "equal"  # equal | square (sign-free) | zero (X = 0 up to a constant factor) | exact
    assumptions: list = field(default_factory=list)
    status: str | None = None  # preset status (definitions, conventions)
    evidence: str = ""
    zero_plastic: bool = False  # the reference has no plastic parts: compare the elastic case


@dataclass
class Entry:
    id: str
    item: str
    status: str
    printed: str
    printed_latex: str
    corrected: str | None
    corrected_latex: str | None
    evidence: str
    reference: str
    method: list
    dimension: str
    max_rel_diff: float | None
    assumptions: list
    transcription_notes: list
    note: str = ""
    correction: str | None = None
    changes_figure: list = field(default_factory=list)
    impact: dict | None = None

    def to_dict(self):
        return asdict(self)


# ----------------------------------------------------------------------------- numerics
def _rand_values(syms, rng, n=N_POINTS):
    vals = {}
    for s in sorted(syms, key=str):
        if s.is_positive:
            vals[s] = rng.uniform(0.5, 2.0, n)
        else:
            vals[s] = rng.uniform(0.2, 1.0, n) * rng.choice([-1.0, 1.0], n)
    return vals


_FUNCS = {"sin": np.sin, "cos": np.cos, "tan": np.tan, "asin": np.arcsin, "acos": np.arccos,
          "atan": np.arctan, "Abs": np.abs, "exp": np.exp, "log": np.log}


def ev(expr, env):
    """Evaluate a (possibly unevaluated) sympy tree on numpy arrays (complex, so roots of
    negative numbers stay finite)."""
    if expr.is_Symbol:
        return env[expr]
    if expr.is_Number or expr in (sp.pi, sp.E):
        return complex(expr)
    if isinstance(expr, sp.Add):
        out = 0
        for a in expr.args:
            out = out + ev(a, env)
        return out
    if isinstance(expr, sp.Mul):
        out = 1
        for a in expr.args:
            out = out * ev(a, env)
        return out
    if isinstance(expr, sp.Pow):
        b, e = ev(expr.args[0], env), ev(expr.args[1], env)
        with np.errstate(all="ignore"):
            return np.power(np.asarray(b, dtype=complex), e)
    name = type(expr).__name__
    if name in _FUNCS:
        with np.errstate(all="ignore"):
            return _FUNCS[name](np.asarray(ev(expr.args[0], env), dtype=complex))
    raise TypeError(f"cannot evaluate {name}")


def rel_diff(a, b):
    a, b = np.asarray(a, dtype=complex), np.asarray(b, dtype=complex)
    scale = np.maximum(np.maximum(np.abs(a), np.abs(b)), 1e-300)
    d = np.abs(a - b) / scale
    both_zero = (np.abs(a) < 1e-300) & (np.abs(b) < 1e-300)
    return float(np.max(np.where(both_zero, 0.0, d)))


# ------------------------------------------------------------------------ index notation
INDEX_NAMES = ("i", "j", "k", "l")


def _is_index(s):
    return s.is_Symbol and s.name in INDEX_NAMES and s.is_integer


def _substitute_components(expr, assign, ctx):
    """Replace indices by 1/2 and indexed objects by components (after assign)."""
    if _is_index(expr):
        return sp.Integer(assign[expr.name])
    if not expr.args:
        return expr
    name = type(expr).__name__
    args = [_substitute_components(a, assign, ctx) for a in expr.args]
    if name == "delta":
        return sp.Integer(1 if args[0] == args[1] else 0)
    if name == "e3":
        return sp.Integer({(1, 2): 1, (2, 1): -1}.get((int(args[0]), int(args[1])), 0))
    if name in ("n", "t"):
        return ctx["n" if name == "n" else "t"][int(args[0]) - 1]
    if name == "Int":
        return sp.integrate(sp.expand(args[0]), (THC, 0, 2 * sp.pi))
    if name == "D":
        return sp.diff(args[0], (X1, X2)[int(args[1]) - 1])
    if name == "Diff":
        return sp.Function("Diff")(*args)
    if name in FIELD_UNITS:
        comp = "".join(str(int(a)) for a in args)
        if ctx.get("fields"):
            return sp.Function(f"{name}{comp}", real=True)(X1, X2)
        return sp.Symbol(f"{name}{comp}", real=True)
    return expr.func(*args)


def expand_index(expr, free: dict, ctx):
    """Component of an index-notation expression for the free-index values `free`, summing each
    monomial over the dummy indices it contains (Einstein convention).  Returns (value, problems)."""
    expanded = sp.expand(expr)
    problems = []
    total = 0
    for term in sp.Add.make_args(expanded):
        counts = {}

        def count(e):
            if _is_index(e):
                counts[e.name] = counts.get(e.name, 0) + 1
            for a in e.args:
                count(a)

        count(term)
        dummies = [k for k in counts if k not in free]
        for k in dummies:
            if counts[k] != 2:
                problems.append(f"index {k} appears {counts[k]} time(s) in a term and is not free")
        for k in free:
            if counts.get(k, 0) != 1:
                problems.append(f"free index {k} appears {counts.get(k, 0)} time(s) in a term")
        for values in itertools.product((1, 2), repeat=len(dummies)):
            assign = {**free, **dict(zip(dummies, values))}
            total += _substitute_components(term, assign, ctx)
    return total, sorted(set(problems))


# ----------------------------------------------------------------------------- context
class Context:
    def __init__(self, derived: dict, symbols: dict, equations: dict):
        self.d = derived
        self.symbols = symbols
        self.names = list(symbols)
        self.eqs = equations
        self.units = units.table_from_symbols(symbols)
        for f, u in FIELD_UNITS.items():
            if u is not None:
                self.units[f] = units.parse_unit(u)
        self.rng = np.random.default_rng(20150210)
        self.latex_names = {S(k): str(v.get("latex", k)) for k, v in symbols.items()}

    def printed(self, eid, item, side="rhs"):
        it = self.eqs[eid].items[item]
        return getattr(it, side) if getattr(it, side) is not None else it.expr


def _sub(expr, mapping):
    return expr.xreplace({S(k) if isinstance(k, str) else k: v for k, v in mapping.items()})


# ------------------------------------------------------------------- reference builders
def _derived(name, reference=None, rename=None, mode="equal", assumptions=()):
    def build(ctx):
        e = ctx.d[name]
        if rename:
            e = _sub(e, {k: S(v) for k, v in rename.items()})
        return Expected(e, reference or f"derivation: {name}", mode, list(assumptions))
    return build


def _definition(status="unverifiable", evidence="a definition of the micropolar theory quoted from ref. [14]; "
                "nothing in the model to check it against"):
    def build(ctx):
        return Expected(None, "definition", status=status, evidence=evidence)
    return build


def _law(fn_name, index, kinds):
    """(13)-(18) against grainbreak.contact, the code the derivation is built from."""
    def build(ctx):
        du_n, du_s, dw = S("du_n"), S("du_s"), S("dw")
        kn, ks, km = (S(k) for k in kinds)
        forces = cl.spring_forces(du_n, du_s, dw, kn, ks, km, S("R"))
        return Expected(forces[index], f"grainbreak.contact.{fn_name} (the law the derivation uses)")
    return build


def _cap(expr_text, reference):
    def build(ctx):
        return Expected(parse(expr_text, ctx.names), reference)
    return build


def _kinematics_19(ctx):
    """Rigid-body kinematics, independently of (19): velocity of the contact point of a minus that of b."""
    R = S("R")
    n = (S("n_x"), S("n_y"))
    wa, wb = S("omega_a"), S("omega_b")
    ra, rb = (-R * n[0], -R * n[1]), (R * n[0], R * n[1])  # centre -> contact point
    cross = lambda w, r: (-w * r[1], w * r[0])  # noqa: E731  (omega e3 x r)
    va, vb = cross(wa, ra), cross(wb, rb)
    return [S("ua_x") + va[0] - S("ub_x") - vb[0], S("ua_y") + va[1] - S("ub_y") - vb[1]]


def _ctx_2_3(ctx):
    subs = {S("t_x"): S("n_y"), S("t_y"): -S("n_x")}
    for fld, name in (("u_a", "ua"), ("u_b", "ub"), ("du", "du")):
        for k, axis in ((1, "x"), (2, "y")):
            subs[sp.Symbol(f"{fld}{k}", real=True)] = S(f"{name}_{axis}" if fld != "du" else f"du_{axis}")
    return {"n": (S("n_x"), S("n_y")), "t": (S("n_y"), -S("n_x")), "subs": subs}


def _ctx_sec3():
    return {"n": (-sp.sin(THC), sp.cos(THC)), "t": (sp.cos(THC), sp.sin(THC))}


def _homogeneous_contact(ctx, eps_plastic=None, kappa_plastic=None):
    """(8)-(10) from (19)-(22): disc a at x_b + 2R n, homogeneous gradient g and curvature kappa,
    omega at the centre of b.  Returns (du_en, du_et, dw_e) in eps_ij = g_ij + e_ij3 omega, with the
    elastic parts eps - eps_plastic, kappa - kappa_plastic where plastic names are given."""
    R = S("R")
    n = _ctx_sec3()["n"]
    omega = sp.Symbol("omega", real=True)
    eps = {(i, j): sp.Symbol(f"eps{i}{j}", real=True) for i in (1, 2) for j in (1, 2)}
    kap = {i: sp.Symbol(f"kappa{i}", real=True) for i in (1, 2)}
    e3 = {(1, 2): 1, (2, 1): -1, (1, 1): 0, (2, 2): 0}
    g = {(i, j): eps[i, j] - e3[i, j] * omega for i in (1, 2) for j in (1, 2)}
    ua = tuple(sum(g[i, j] * 2 * R * n[j - 1] for j in (1, 2)) for i in (1, 2))
    wa = omega + sum(kap[i] * 2 * R * n[i - 1] for i in (1, 2))
    du_n, du_s = cl.normal_shear(ua, (0, 0), wa, omega, n, R)
    out = [sp.expand(du_n), sp.expand(du_s), sp.expand(cl.relative_rotation(wa, omega))]
    sub = {}
    if eps_plastic:
        sub.update({eps[i, j]: eps[i, j] - sp.Symbol(f"{eps_plastic}{i}{j}", real=True) for (i, j) in eps})
    if kappa_plastic:
        sub.update({kap[i]: kap[i] - sp.Symbol(f"{kappa_plastic}{i}", real=True) for i in kap})
    return [sp.expand(e.xreplace(sub)) for e in out]


def _build_8_10(which, eps_plastic="eps_p"):
    def build(ctx):
        vals = _homogeneous_contact(ctx, eps_plastic, "kappa_p")
        return Expected(vals[which], "(19)-(22) for a homogeneous deformation between neighbours 2R apart, "
                        "elastic parts eps - eps^p, kappa - kappa^p",
                        assumptions=["homogeneous displacement gradient and curvature over the pair",
                                     "omega taken at the centre of disc b",
                                     "t = (n_2, -n_1) as in Sec. 3"],
                        mode="index")
    return build


def _build_11_12(which):
    def build(ctx):
        du_n = _homogeneous_contact(ctx, "eps_pn", "kappa_p")[0]
        _, du_s, dw = _homogeneous_contact(ctx, "eps_pt", "kappa_p")
        R, V, N = S("R"), S("V"), S("N")
        kn, kt, kr = S("kn"), S("kt"), S("kr")
        Phi = N / (2 * sp.pi)
        dens = (kn * du_n**2 / 2 + kt * du_s**2 / 2 + kr * R**2 * dw**2 / 2)
        psi = sp.integrate(sp.expand(dens * Phi), (THC, 0, 2 * sp.pi)) / (2 * V)
        if which == "sigma":
            comps = {(i, j): sp.diff(psi, sp.Symbol(f"eps{i}{j}", real=True)) for i in (1, 2) for j in (1, 2)}
        else:
            comps = {(i,): sp.diff(psi, sp.Symbol(f"kappa{i}", real=True)) for i in (1, 2)}
        comps = {k: sp.expand(v.subs(sp.Symbol("omega", real=True), 0)) for k, v in comps.items()}
        return Expected(comps, "sigma = d psi / d eps, mu = d psi / d kappa (5)-(6) with "
                        "psi = (1/2V) Int Phi [kn du_en^2 + kt du_et^2 + kr R^2 dw_e^2]/2 and (8)-(10)",
                        mode="index", assumptions=[
                            "psi as above (the paper does not state it): each contact shared by two particles",
                            "isotropic density Phi = N/(2 pi) (for which the eps-kappa coupling terms vanish)",
                            "normal part with eps^pn, tangential part with eps^pt, as (11) writes them"])
    return build


def _build_from_printed(eid, item, reference, phi=True):
    """Steps of the paper's own argument: (56) from (11), (57) from (12)."""
    def build(ctx):
        src = ctx.eqs[eid].items[item]
        return Expected(("printed", src), reference, mode="index",
                        assumptions=["Phi = N/(2 pi) as stated before (56)"] if phi else [])
    return build


def _virtual_work(which):
    def build(ctx):
        sig = {(i, j): sp.Function(f"sigma{i}{j}", real=True)(X1, X2) for i in (1, 2) for j in (1, 2)}
        mu = {i: sp.Function(f"mu{i}", real=True)(X1, X2) for i in (1, 2)}
        du = {i: sp.Function(f"du{i}")(X1, X2) for i in (1, 2)}
        dw = sp.Function("dw")(X1, X2)
        x = (X1, X2)
        e3 = {(1, 2): 1, (2, 1): -1, (1, 1): 0, (2, 2): 0}
        W = sum(sig[i, j] * (sp.diff(du[i], x[j - 1]) + e3[i, j] * dw) for i in (1, 2) for j in (1, 2))
        W += sum(mu[i] * sp.diff(dw, x[i - 1]) for i in (1, 2))
        div = sum(sp.diff(sig[i, j] * du[i], x[j - 1]) for i in (1, 2) for j in (1, 2))
        div += sum(sp.diff(mu[i] * dw, x[i - 1]) for i in (1, 2))
        rest = sp.expand(W - div)  # = -(sigma_ij,j du_i) - (mu_i,i - e_ij3 sigma_ij) dw
        if which == "force":
            comps = {(i,): sp.expand(-rest.coeff(du[i])) for i in (1, 2)}
        else:
            comps = {(): sp.expand(-rest.coeff(dw))}
        return Expected(comps, "Euler-Lagrange equations of the virtual work of (1)-(2): "
                        "int(sigma_ij d eps_ij + mu_i d kappa_i) = boundary terms", mode="index-zero",
                        assumptions=["internal virtual work sigma_ij d eps_ij + mu_i d kappa_i (conjugacy of (5)-(6))"])
    build.zero_equation = True
    return build


def _sec3(expr_text, reference, assumptions=()):
    def build(ctx):
        return Expected(parse(expr_text, ctx.names), reference, assumptions=list(assumptions))
    return build


def _theta_b(ctx):
    """(41) from psi_before = psi_after of the derivation with u = K1e Delta_b, v = K2e Delta_b,
    K1e and K2e kept as symbols (as (41) writes them)."""
    d = ctx.d
    u, v, Delta, theta = S("u"), S("v"), S("Delta"), S("theta")
    K = {u: S("K1e") * S("Delta_b"), v: S("K2e") * S("Delta_b"), Delta: S("Delta_b")}
    diff = sp.expand((d["psi_after__paper_38__spring"] - d["psi_before"]).xreplace(K))
    a2 = diff.coeff(theta, 2)
    a0 = diff.coeff(theta, 0)
    return Expected(sp.expand(-a0 / a2), "psi_before = psi_after of the derivation (choice paper_38, broken "
                    "tension: spring, i.e. the paper's (38) and (14)), solved for theta^2", mode="square")


def _F_after(ctx):
    d = ctx.d
    u, v, Delta = S("u"), S("v"), S("Delta")
    F = sp.diff(d["psi_after__paper_38__spring"], Delta)
    F = F.xreplace({u: S("K1e") * S("Delta_b"), v: S("K2e") * S("Delta_b"), Delta: S("Delta_b")})
    return Expected(sp.expand(F), "d psi_after / d Delta of the derivation at u = K1e Delta_b, v = K2e Delta_b")


def _with_K(name, **extra):
    """A derived per-contact quantity with u = K1e Delta_b, v = K2e Delta_b (symbols K1e, K2e)."""
    def build(ctx):
        e = ctx.d[name].xreplace({S("u"): S("K1e") * S("Delta_b"), S("v"): S("K2e") * S("Delta_b"),
                                  S("Delta"): S("Delta_b")})
        return Expected(sp.expand(e * extra.get("factor", 1)), f"derivation: {name} at breakage")
    return build


def _at_b(name, factor):
    def build(ctx):
        e = ctx.d[name].xreplace({S("u"): S("u_b"), S("v"): S("v_b"), S("Delta"): S("Delta_b")})
        return Expected(sp.expand(factor(e)), f"derivation: {name} at breakage")
    return build


U1 = {"u": "u1", "v": "u2"}

REFERENCES = {
    ("1", "eps"): _definition(),
    ("2", "kappa"): _definition(),
    ("3", "force_balance"): _virtual_work("force"),
    ("4", "moment_balance"): _virtual_work("moment"),
    ("5", "stress"): _definition(),
    ("6", "couple_stress"): _definition(),
    ("7", "dissipation"): _definition(),
    ("8", "du_en"): _build_8_10(0),
    ("9", "du_et"): _build_8_10(1),
    ("10", "dw_e"): _build_8_10(2),
    ("11", "sigma"): _build_11_12("sigma"),
    ("12", "mu"): _build_11_12("mu"),
    ("13", "Fn"): _law("spring_forces", 0, ("k1n", "k1s", "k1m")),
    ("13", "Fs"): _law("spring_forces", 1, ("k1n", "k1s", "k1m")),
    ("14", "Fn"): _law("spring_forces", 0, ("k2n", "k2s", "k2m")),
    ("15", "Fs_elastic"): _law("spring_forces", 1, ("k2n", "k2s", "k2m")),
    ("15", "Fs_cap"): _cap("mu_s*Fn", "the cap of (15)"),
    ("16", "M"): _law("spring_forces", 2, ("k1n", "k1s", "k1m")),
    ("17", "M_elastic"): _law("spring_forces", 2, ("k2n", "k2s", "k2m")),
    ("17", "M_cap"): _cap("mu_m*R*Fn", "the cap of (17)"),
    ("18", "FL_elastic"): _cap("kL*du_L", "the lateral spring of (18)"),
    ("18", "FL_cap"): _cap("R*muL*sigmaL", "the cap of (18)"),
    ("19", "du"): lambda ctx: Expected({(i,): c for i, c in zip((1, 2), _kinematics_19(ctx))},
                                       "rigid-body velocity of the contact points (omega x r)", mode="index"),
    ("20", "du_n_def"): lambda ctx: Expected(S("du_x") * S("n_x") + S("du_y") * S("n_y"), "definition", mode="index"),
    ("20", "du_n"): lambda ctx: Expected(sum(c * nn for c, nn in zip(_kinematics_19(ctx), (S("n_x"), S("n_y")))),
                                         "(19) projected on n, |n| = 1", mode="index"),
    ("21", "du_s_def"): lambda ctx: Expected(S("du_x") * S("n_y") - S("du_y") * S("n_x"), "definition", mode="index"),
    ("21", "du_s"): lambda ctx: Expected(sum(c * tt for c, tt in zip(_kinematics_19(ctx), (S("n_y"), -S("n_x")))),
                                         "(19) projected on t = (n_y, -n_x)", mode="index"),
    ("22", "dw"): lambda ctx: Expected(cl.relative_rotation(S("omega_a"), S("omega_b")), "grainbreak.contact"),
    ("23", "u2x"): lambda ctx: Expected(S("u"), "grainbreak.derivation.symmetric_kinematics"),
    ("23", "u3x"): lambda ctx: Expected(-S("u"), "grainbreak.derivation.symmetric_kinematics"),
    ("23", "u2y"): lambda ctx: Expected(S("v"), "grainbreak.derivation.symmetric_kinematics"),
    ("23", "u3y"): lambda ctx: Expected(S("v"), "grainbreak.derivation.symmetric_kinematics"),
    ("24", "energy_balance"): _definition("consistent", "first law with dissipation D; the derivation uses it "
                                          "with D = 0 in the elastic stage (F = d psi / d Delta)"),
    ("25", "work"): _definition("consistent", "work of the prescribed displacement; F is conjugate to Delta"),
    ("26", "dpsi_sum"): lambda ctx: Expected(sum(S(f"dpsi{c.replace('-', '')}") for c in
                                                 ("4-3", "4-2", "3-2", "3-1", "2-1", "5-3", "6-2")),
                                             "the seven contacts of grainbreak.geometry.CONTACTS"),
    **{("27", f"dpsi43_d{x}"): _derived(f"dpsi43_d{x}") for x in ("u", "Delta", "v")},
    **{("28", f"dpsi42_d{x}"): _derived(f"dpsi42_d{x}") for x in ("u", "Delta", "v")},
    ("29", "dpsi32_du"): _derived("dpsi32_du"),
    **{("30", f"dpsi31_d{x}"): _derived(f"dpsi31_d{x}") for x in ("u", "v")},
    **{("31", f"dpsi21_d{x}"): _derived(f"dpsi21_d{x}") for x in ("u", "v")},
    ("32", "dpsi53_du"): _derived("dpsi53_du"),
    ("32", "dpsi62_du"): _derived("dpsi62_du"),
    **{("33", f"eq33_d{x}"): _derived(f"eq33_d{x}") for x in ("u", "v", "Delta")},
    ("34", "F"): _derived("F_uv"),
    ("35", "u"): lambda ctx: Expected(S("K1e") * S("Delta"), "definition of K1e"),
    ("35", "v"): lambda ctx: Expected(S("K2e") * S("Delta"), "definition of K2e"),
    ("35", "K1e"): _derived("K1e"),
    ("35", "K2e"): _derived("K2e"),
    ("36", "C_N_ub"): _at_b("du_n_32", lambda e: S("k1n") * e),
    ("36", "C_N_Delta_b"): _with_K("du_n_32", factor=S("k1n")),
    ("37", "C_S_uv"): _at_b("du_s_43", lambda e: S("k1s") * e),
    ("37", "C_S_Delta_b"): _with_K("du_s_43", factor=S("k1s")),
    ("38", "dw43_def"): lambda ctx: Expected(cl.relative_rotation(S("omega4"), S("omega3")), "(22)"),
    ("38", "dw43"): lambda ctx: Expected(cl.relative_rotation(-S("theta"), S("theta")),
                                         "(22) with omega4 = -theta (clockwise), omega3 = theta"),
    ("38", "dw31_def"): lambda ctx: Expected(cl.relative_rotation(S("omega3"), S("omega1")), "(22)"),
    ("38", "dw31"): lambda ctx: Expected(cl.relative_rotation(S("theta"), -S("theta")),
                                         "(22) with omega3 = theta, omega1 = -theta (clockwise)"),
    ("39", "psi_before"): _derived("psi_before", rename=U1),
    ("40", "psi_after"): _derived("psi_after__paper_38__spring", rename=U1,
                                  reference="derivation: psi_after with the paper's choices (38), (14)"),
    ("41", "theta_b"): _theta_b,
    ("42", "u1"): lambda ctx: Expected(S("K1e") * S("Delta_b"), "(35) at breakage"),
    ("42", "u2"): lambda ctx: Expected(S("K2e") * S("Delta_b"), "(35) at breakage"),
    ("43", "F_after"): _F_after,
    ("44", "eps1_raw"): _sec3("u3x/(2*R)", "(44), second form"),
    ("44", "eps1"): _definition("consistent", "definition: x-displacement of disc 3 over the gauge 2R"),
    ("45", "eps2"): _definition("consistent", "definition: y-displacement of disc 3 over the gauge 2R"),
    ("46", "kappa1"): _definition("consistent", "definition: rotation difference over a distance (dimensions checked)"),
    ("46", "kappa2"): _definition("consistent", "definition: rotation difference over the distance of the "
                                  "centres of 1 and 4 (2 sqrt(3) R - Delta, i.e. Delta read as the downward push)"),
    ("47", "du_en_tensor"): _build_8_10(0, "eps_pn"),
    ("47", "du_en"): _sec3("2*R*((eps1 - eps1_pn)*sin(theta_c)**2 + (eps2 - eps2_pn)*cos(theta_c)**2)",
                           "(47) first line (= (8)) with n = (-sin theta, cos theta), eps in principal axes",
                           ["principal strain space: eps_12 = eps_21 = 0 (Sec. 3)"]),
    ("48", "du_et_tensor"): _build_8_10(1, "eps_pt"),
    ("48", "du_et"): _sec3("R*(-(eps1 - eps1_pt) + (eps2 - eps2_pt))*sin(2*theta_c) + "
                           "2*R**2*(-(kappa1 - kappa1_p)*sin(theta_c) + (kappa2 - kappa2_p)*cos(theta_c))",
                           "(48) first line (= (9)) with n = (-sin, cos), t = (cos, sin), principal axes",
                           ["principal strain space: eps_12 = eps_21 = 0 (Sec. 3)"]),
    ("49", "dw_e"): _sec3("2*R*(-(kappa1 - kappa1_p)*sin(theta_c) + (kappa2 - kappa2_p)*cos(theta_c))",
                          "(10) with n = (-sin theta, cos theta)"),
    ("50", "eps1_pn"): _sec3("eps1 - fL/(2*R*kL)", "(47) first line at theta = pi/2 with du_en = f^L / k^L"),
    ("51", "theta43"): _sec3("-asin((R - u3x)/(2*R))",
                             "geometry: n from disc 3 (left, at x = -R + u3x) to disc 4 (x = 0), centres 2R apart",
                             ["the centre distance stays 2R (finite-rotation reading of the small-strain model)"]),
    ("51", "eps2_pn"): _sec3("eps2 - ((du_en43/(2*R)) - (eps1 - eps1_pn)*sin(theta43)**2)/cos(theta43)**2",
                             "(47) first line at theta = theta43 solved for eps2_pn"),
    ("52", "dw_e4"): _sec3("2*R*(-(kappa1 - kappa1_p)*sin(theta43) + (kappa2 - kappa2_p)*cos(theta43))", "(49) at theta43"),
    ("53", "theta13"): _sec3("pi + asin((R - u3x)/(2*R))", "geometry: n from disc 3 to disc 1 (below)"),
    ("53", "dw_e1"): _sec3("2*R*(-(kappa1 - kappa1_p)*sin(theta13) + (kappa2 - kappa2_p)*cos(theta13))", "(49) at theta13"),
    ("54", "du_et43"): _sec3("R*(-(eps1 - eps1_pt) + (eps2 - eps2_pt))*sin(2*theta43) + "
                             "2*R**2*(-(kappa1 - kappa1_p)*sin(theta43) + (kappa2 - kappa2_p)*cos(theta43))",
                             "(48) at theta43"),
    ("55", "theta13_repeat"): _sec3("pi + asin((R - u3x)/(2*R))", "as (53)"),
    ("55", "du_et13"): _sec3("R*(-(eps1 - eps1_pt) + (eps2 - eps2_pt))*sin(2*theta13) + "
                             "2*R**2*(-(kappa1 - kappa1_p)*sin(theta13) + (kappa2 - kappa2_p)*cos(theta13))",
                             "(48) at theta13"),
    ("56", "Phi"): lambda ctx: Expected(S("N") / (2 * sp.pi), "isotropic density normalised to N contacts: "
                                        "int_0^2pi Phi = N"),
    ("56", "sigma"): _build_from_printed("11", "sigma", "(11) with Phi = N/(2 pi), integrals done"),
    ("57", "mu"): _build_from_printed("12", "mu", "(12) with Phi = N/(2 pi), integrals done"),
}


# ---------------------------------------------------------------------- comparison core
def _components(expr, item, ctx, idx_ctx):
    """Printed item (index notation or not) as {free-index tuple: component}."""
    free = list(item.free)
    if not free and not item.index_notation:
        return {(): expr}, []
    comps, problems = {}, []
    for values in itertools.product((1, 2), repeat=len(free)):
        c, pr = expand_index(expr, dict(zip(free, values)), idx_ctx)
        comps[tuple(values)] = c
        problems += pr
    return comps, sorted(set(problems))


def _idx_ctx(eid):
    n = int(eid)
    if 19 <= n <= 22:
        return _ctx_2_3(None)
    c = _ctx_sec3()
    if n in (1, 2, 3, 4):
        c["fields"] = True
    return c


def _prepare(expected, item, ctx, eid, printed_expr):
    """Return (printed comps, expected comps, problems) with plastic parts zeroed where the reference
    has none and Phi made explicit."""
    idx = _idx_ctx(eid)
    pc, problems = _components(printed_expr, item, ctx, idx)
    exp = expected.expr
    if isinstance(exp, tuple) and exp[0] == "printed":
        src = exp[1]
        ec, _ = _components(src.rhs, src, ctx, idx)
    elif isinstance(exp, dict):
        ec = exp
    else:
        ec = {k: exp for k in pc} if pc else {(): exp}
    zero = {}
    for nm in ("eps_p", "eps_pn", "eps_pt", "kappa_p"):
        for a in (1, 2):
            zero[sp.Symbol(f"{nm}{a}", real=True)] = 0
            for b in (1, 2):
                zero[sp.Symbol(f"{nm}{a}{b}", real=True)] = 0
    Phi = sp.Symbol("Phi", real=True)
    fix = lambda e: sp.sympify(e).xreplace({**zero, Phi: S("N") / (2 * sp.pi)})  # noqa: E731
    if not expected.zero_plastic:
        zero = {}
    pc = {k: fix(v) for k, v in pc.items()}
    ec = {k: fix(v) for k, v in ec.items()}
    subs = idx.get("subs", {})
    if subs:
        pc = {k: sp.sympify(v).xreplace(subs) for k, v in pc.items()}
    return pc, ec, problems


def _num_diff(pc, ec, ctx, mode):
    syms = set()
    for d in (pc, ec):
        for v in d.values():
            syms |= sp.sympify(v).free_symbols
    if any(isinstance(v, sp.Basic) and v.atoms(sp.Function) - v.atoms(sp.sin, sp.cos, sp.asin, sp.Abs, sp.tan)
           for v in list(pc.values()) + list(ec.values())):
        return None  # fields: exact comparison only
    env = _rand_values(syms, ctx.rng)
    worst = 0.0
    ratios = []
    for k in ec:
        a = ev(sp.sympify(pc.get(k, 0)), env) * np.ones(N_POINTS)
        b = ev(sp.sympify(ec[k]), env) * np.ones(N_POINTS)
        if mode == "square":
            a, b = a * a, b
        if mode in ("zero", "index-zero"):
            ratios.append((a, b))
            continue
        worst = max(worst, rel_diff(a, b))
    if ratios:  # X = 0 equations: equal up to one constant factor
        a = np.concatenate([r[0] for r in ratios])
        b = np.concatenate([r[1] for r in ratios])
        mask = np.abs(b) > 1e-300
        if not mask.any():
            return 0.0 if np.all(np.abs(a) < 1e-300) else 1.0
        c = (a[mask] / b[mask])[0]
        worst = rel_diff(a, c * b)
    return worst


def _exact_equal(pc, ec, mode):
    try:
        for k in ec:
            a = sp.sympify(pc.get(k, 0))
            b = sp.sympify(ec[k])
            if mode == "square":
                a = a * a
            d = sp.simplify(sp.expand(sp.cancel(sp.expand(a) - sp.expand(b)))) if mode not in ("zero", "index-zero") else None
            if d is None:
                r = sp.simplify(a / b) if b != 0 else (0 if sp.simplify(a) == 0 else 1)
                if not (r.is_number and r != 0):
                    return False
            elif d != 0:
                if sp.simplify(sp.expand_trig(d)) != 0:
                    return False
        return True
    except Exception:  # noqa: BLE001  (sympy gives up: the numeric check stands)
        return None


# ------------------------------------------------------------------- correction search
FACTORS = (sp.Integer(2), sp.Rational(1, 2), sp.sqrt(3), 1 / sp.sqrt(3), sp.Integer(3), sp.Rational(1, 3),
           sp.Integer(4), sp.Rational(1, 4), sp.Integer(-1))


def _paths(expr, path=()):
    yield path, expr
    for i, a in enumerate(expr.args):
        if isinstance(expr, (sp.Pow,)) and i == 1:
            continue
        yield from _paths(a, path + (i,))


def _replace(expr, path, new):
    if not path:
        return new
    args = list(expr.args)
    args[path[0]] = _replace(args[path[0]], path[1:], new)
    return expr.func(*args, evaluate=False) if isinstance(expr, (sp.Add, sp.Mul, sp.Pow)) else expr.func(*args)


def _describe(node):
    s = sp.sstr(node)
    return s if len(s) < 60 else s[:57] + "..."


def _edits(expr, names_in_expr, indices):
    """Single edits of the printed tree: (cost, description, new expression)."""
    for path, node in _paths(expr):
        if isinstance(node, sp.Add) and len(node.args) > 1:
            args = node.args
            for i, a in enumerate(args):
                rest = args[:i] + args[i + 1:]
                yield 1, f"drop the term {_describe(a)} of {_describe(node)}", _replace(expr, path, sp.Add(*rest, evaluate=False) if len(rest) > 1 else rest[0])
                yield 1, f"flip the sign of the term {_describe(a)}", _replace(expr, path, sp.Add(*(args[:i] + (sp.Mul(-1, a, evaluate=False),) + args[i + 1:]), evaluate=False))
                for c in FACTORS:
                    if c == -1:
                        continue
                    yield 1, f"multiply the term {_describe(a)} by {c}", _replace(expr, path, sp.Add(*(args[:i] + (sp.Mul(c, a, evaluate=False),) + args[i + 1:]), evaluate=False))
            if len(args) > 2:
                for i, j in itertools.combinations(range(len(args)), 2):
                    rest = [a for k, a in enumerate(args) if k not in (i, j)]
                    yield 1.4, f"drop the terms {_describe(args[i])} and {_describe(args[j])} of {_describe(node)}", _replace(expr, path, sp.Add(*rest, evaluate=False) if len(rest) > 1 else rest[0])
        if isinstance(node, sp.Mul):
            for i, a in enumerate(node.args):
                if a.is_Number:
                    continue
                rest = node.args[:i] + node.args[i + 1:]
                yield 1, f"drop the factor {_describe(a)}", _replace(expr, path, sp.Mul(*rest, evaluate=False) if len(rest) > 1 else rest[0])
        if isinstance(node, sp.Pow) and node.args[1].is_Number and node.args[1] not in (-1,):
            b, e = node.args
            for ne in (e * 2, e / 2, -e, sp.Integer(1)):
                if ne != e:
                    yield 1, f"change the power {_describe(node)} to exponent {ne}", _replace(expr, path, sp.Pow(b, ne, evaluate=False) if ne != 1 else b)
        if (node.is_Symbol and not node.is_integer) or isinstance(node, (sp.sin, sp.cos, sp.Function)) and not isinstance(node, sp.Pow):
            if node.is_Symbol or isinstance(node, (sp.sin, sp.cos)):
                yield 1, f"square {_describe(node)}", _replace(expr, path, sp.Pow(node, 2, evaluate=False))
        if node.is_Symbol and not node.is_integer:
            for other in names_in_expr:
                if other != node and other.is_positive == node.is_positive:
                    yield 1.6, f"replace {node} by {other} (once)", _replace(expr, path, other)
        if node.is_Symbol and node.is_integer and node.name in INDEX_NAMES:
            for other in indices:
                if other != node.name:
                    yield 1.2, f"replace the index {node} by {other} (once)", _replace(expr, path, sp.Symbol(other, integer=True))
    # a whole-index rename (e.g. kappa_j -> kappa_i)
    for a, b in itertools.permutations(indices, 2):
        sa, sb = sp.Symbol(a, integer=True), sp.Symbol(b, integer=True)
        if sa in expr.free_symbols:
            yield 1, f"rename the index {a} to {b} on the right-hand side", expr.xreplace({sa: sb})


def _monomial_factor(cand_comps, ec, ctx):
    """If reference / candidate is c * prod(s^e) over the positive symbols (c from a small set,
    e half-integers), return that factor, else None."""
    syms = set()
    for v in list(cand_comps.values()) + list(ec.values()):
        syms |= sp.sympify(v).free_symbols
    pos = sorted((s for s in syms if s.is_positive), key=str)
    n = max(3 * (len(pos) + 1), 12)
    env = _rand_values(syms, ctx.rng, n)
    ratios = []
    for k in ec:
        a = ev(sp.sympify(cand_comps.get(k, 0)), env) * np.ones(n)
        b = ev(sp.sympify(ec[k]), env) * np.ones(n)
        with np.errstate(all="ignore"):
            r = b / a
        if np.all(np.abs(b) < 1e-300) and np.all(np.abs(a) < 1e-300):
            continue
        if not np.all(np.isfinite(r)) or np.any(np.abs(r) < 1e-300) or np.max(np.abs(r.imag)) > 1e-9 * np.max(np.abs(r)):
            return None
        ratios.append(r.real)
    if not ratios:
        return None
    r = ratios[0]
    if any(np.max(np.abs(q - r)) > 1e-9 * np.max(np.abs(r)) for q in ratios[1:]):
        return None
    if np.any(np.sign(r) != np.sign(r[0])):
        return None
    A = np.column_stack([np.ones(n)] + [np.log(env[s_]) for s_ in pos])
    coef, *_ = np.linalg.lstsq(A, np.log(np.abs(r)), rcond=None)
    exps = [sp.Rational(round(2 * c), 2) for c in coef[1:]]
    factor = sp.nsimplify(float(np.sign(r[0]) * np.exp(coef[0])), [sp.sqrt(3)], tolerance=1e-8)
    guess = sp.Mul(factor, *[s_**e for s_, e in zip(pos, exps)])
    check = ev(guess, env) * np.ones(n)
    if rel_diff(check, r) > 1e-8 or guess == 1:
        return None
    return guess


def _sqrt_completion(printed_expr, gap):
    """(41)-style: printed = P sqrt(num/den); the missing term of num that closes a gap in printed^2."""
    roots = [node for _, node in _paths(printed_expr)
             if isinstance(node, sp.Pow) and node.args[1] == sp.Rational(1, 2) and node.free_symbols]
    if len(roots) != 1:
        return None, None
    root = roots[0]
    arg = root.args[0]
    P2 = sp.cancel(sp.expand(printed_expr**2) / arg)
    extra = sp.factor(gap / P2)
    # the numerator and denominator as printed (X / d), not as sympy would normalise them
    dens = [a.args[0] for a in (arg.args if isinstance(arg, sp.Mul) else ()) if isinstance(a, sp.Pow) and a.args[1] == -1]
    den = sp.Mul(*dens) if dens else sp.Integer(1)
    num = sp.Mul(*[a for a in arg.args if not (isinstance(a, sp.Pow) and a.args[1] == -1)], evaluate=False) \
        if dens else arg
    add_num = sp.factor(extra * den)
    new_arg = sp.Mul(sp.Add(num, add_num, evaluate=False), sp.Pow(den, -1, evaluate=False), evaluate=False)
    for path, node in _paths(printed_expr):
        if node is root or node == root:
            return add_num, _replace(printed_expr, path, sp.Pow(new_arg, sp.Rational(1, 2), evaluate=False))
    return add_num, None


def search_correction(expected_comps, item, ctx, eid, printed_expr, mode, budget=6000, zero_plastic=False):
    """Smallest edit of the printed expression -- one edit, or one edit plus one overall factor
    c * R^a * k^b..., or one missing additive term -- that makes it agree with the reference.
    Returns (description, corrected expression or None)."""
    names_in_expr = sorted({s for s in printed_expr.free_symbols if not s.is_integer}, key=str)
    indices = sorted({s.name for s in printed_expr.free_symbols if s.is_integer} | set(item.free))
    ref = Expected(expected_comps, mode=mode, zero_plastic=zero_plastic)
    edits = sorted(_edits(printed_expr, names_in_expr, indices), key=lambda t: t[0])[:budget]
    prepared = []
    for cost, desc, cand in edits:  # pass 1: one edit alone
        try:
            pc, ec, _ = _prepare(ref, item, ctx, eid, cand)
            d = _num_diff(pc, ec, ctx, mode)
        except Exception:  # noqa: BLE001  (an edit that breaks the expression)
            continue
        if d is not None and d < 1e-9:
            return desc, cand
        prepared.append((desc, cand, pc, ec))
    if mode == "equal":  # pass 2: one edit and one overall factor c * R^a * k^b ...
        for desc, cand, pc, ec in prepared:
            f = _monomial_factor(pc, ec, ctx)
            if f is not None:
                return f"{desc}, and multiply by {sp.sstr(f)}", sp.Mul(f, cand)
    try:
        pc, ec, _ = _prepare(ref, item, ctx, eid, printed_expr)
        f = _monomial_factor(pc, ec, ctx) if mode == "equal" else None
        if f is not None:
            return f"multiply the right-hand side by {sp.sstr(f)}", sp.Mul(f, printed_expr)
        if len(ec) == 1:
            (k, want), = ec.items()
            have = sp.sympify(pc[k])
            if mode == "square":
                have = have * have
            gap = sp.factor(sp.expand(want) - sp.expand(have))
            if gap != 0 and len(sp.Add.make_args(sp.expand(gap))) <= 2:
                if mode == "square":
                    term, corrected = _sqrt_completion(printed_expr, gap)
                    if term is not None:
                        return f"add the missing term {sp.sstr(term)} to the numerator under the square root", corrected
                return f"add the missing term {sp.sstr(gap)}", sp.Add(printed_expr, gap, evaluate=False)
    except Exception:  # noqa: BLE001
        pass
    return None, None


# ------------------------------------------------------------------------------ driver
def _dimension(item, ctx):
    try:
        parts = []
        for side in ("lhs", "rhs", "expr", "condition"):
            e = getattr(item, side)
            if e is None or item.index_notation:
                continue
            parts.append(units.dims(e, ctx.units))
        if item.index_notation:
            return "not checked (index notation)", None
        if len(parts) >= 2 and any(p != parts[0] for p in parts[:2]):
            return f"left [{units.fmt(parts[0])}] != right [{units.fmt(parts[1])}]", "lhs-rhs"
        return f"[{units.fmt(parts[0])}]" if parts else "", None
    except units.DimensionError as exc:
        return f"inconsistent: {exc}", str(exc)


def check_item(eq, item, ctx) -> Entry:
    printed_expr = item.rhs if item.rhs is not None else item.expr
    builder = REFERENCES.get((eq.id, item.item))
    if builder is not None and getattr(builder, "zero_equation", False):
        printed_expr = sp.Add(item.lhs, sp.Mul(-1, item.rhs, evaluate=False), evaluate=False)
    raw = item.raw
    printed_txt = (f"{raw['lhs']} = " if raw.get("lhs") is not None else "") + str(raw.get("rhs", raw.get("expr")))
    names = ctx.latex_names
    shown = item.rhs if item.rhs is not None else item.expr
    printed_tex = (f"{sp.latex(item.lhs, symbol_names=names)} = " if item.lhs is not None else "") + \
        sp.latex(shown, symbol_names=names)
    dim_text, dim_problem = _dimension(item, ctx)
    base = dict(id=eq.id, item=item.item, printed=printed_txt, printed_latex=printed_tex, corrected=None,
                corrected_latex=None, dimension=dim_text, max_rel_diff=None, assumptions=[],
                transcription_notes=list(eq.transcription_notes), note=item.note, method=[])
    if builder is None:
        return Entry(status="unverifiable", evidence="no reference is known for this item", reference="",
                     **base)
    exp = builder(ctx)
    base["assumptions"] = exp.assumptions
    if exp.status:
        status = exp.status
        if dim_problem and status == "consistent":
            status = "unit"
        return Entry(status=status, evidence=exp.evidence + (f"; dimension: {dim_text}" if dim_text else ""),
                     reference=exp.reference, **{**base, "method": ["dimension"]})
    mode = exp.mode
    cmp_mode = "zero" if mode == "index-zero" else ("equal" if mode in ("index", "equal") else mode)
    pc, ec, problems = _prepare(exp, item, ctx, eq.id, printed_expr)
    d = _num_diff(pc, ec, ctx, "index-zero" if mode == "index-zero" else cmp_mode)
    exact = _exact_equal(pc, ec, "index-zero" if mode == "index-zero" else cmp_mode)
    method = ["numeric spot check" if d is not None else "", "exact (sympy)", "dimension"]
    method = [m for m in method if m]
    base.update(max_rel_diff=d, method=method)
    agree = (exact is True) or (exact is None and d is not None and d < REL_TOL)
    if agree and not problems:
        status = "unit" if dim_problem else "consistent"
        ev_txt = f"agrees with {exp.reference}"
        if d is not None:
            ev_txt += f" (max rel. difference {d:.1e} at {N_POINTS} random points"
            ev_txt += "; exact: equal)" if exact else ")"
        if dim_problem:
            ev_txt += f"; dimension: {dim_text}"
        return Entry(status=status, evidence=ev_txt, reference=exp.reference, **base)
    desc, corrected = search_correction(ec if not isinstance(exp.expr, tuple) else ec, item, ctx, eq.id,
                                        printed_expr, "index-zero" if mode == "index-zero" else cmp_mode,
                                        zero_plastic=exp.zero_plastic)
    ev_txt = f"differs from {exp.reference}"
    if d is not None:
        ev_txt += f" (max rel. difference {d:.3g} at {N_POINTS} random points)"
    if problems:
        ev_txt += "; index notation: " + "; ".join(problems)
    entry = Entry(status="inconsistent", evidence=ev_txt, reference=exp.reference, **base)
    if desc:
        entry.status = "typo"
        entry.correction = desc
        if corrected is not None:
            pc2, ec2, pr2 = _prepare(exp, item, ctx, eq.id, corrected)
            d2 = _num_diff(pc2, ec2, ctx, cmp_mode if mode != "index-zero" else "index-zero")
            ex2 = _exact_equal(pc2, ec2, cmp_mode if mode != "index-zero" else "index-zero")
            entry.corrected = (f"{sp.sstr(item.lhs)} = " if item.lhs is not None else "") + sp.sstr(corrected)
            entry.corrected_latex = (f"{sp.latex(item.lhs, symbol_names=ctx.latex_names)} = " if item.lhs is not None
                                     else "") + sp.latex(corrected, symbol_names=ctx.latex_names)
            entry.evidence += (f"; smallest correction: {desc}; the corrected form agrees "
                               f"({'exactly' if ex2 else f'max rel. difference {d2:.1e}'})"
                               + ("" if not pr2 else "; index notation: " + "; ".join(pr2)))
        else:
            entry.evidence += f"; smallest correction: {desc}"
    return entry


def run(equations: dict, derived: dict, symbols: dict, only=None) -> list:
    ctx = Context(derived, symbols, equations)
    out = []
    for eid in sorted(equations, key=lambda s: int(s)):
        eq = equations[eid]
        for item in eq.items.values():
            if only and (eid, item.item) not in only:
                continue
            out.append(check_item(eq, item, ctx))
    return out
