"""Secs. 1 and 3 checked as mechanics (sympy): the facts the audit states about the micropolar
relations, each computed here rather than typed.

* (1): a rigid rotation gives zero strain; (7): with psi(eps - eps^p, kappa - kappa^p) it is
  D = sigma_ij d eps^p_ij + mu_i d kappa^p_i;
* (8)-(10) for a homogeneous field between neighbours 2R apart, with omega taken the fraction s of the
  way from the centre of b to that of a (`homogeneous_contact`); the factor 1 - 2s of the kappa term of
  (9); a constant eps with a nonzero kappa is not compatible in 2-D;
* (11)-(12) for a general contact density Phi (harmonics up to order 4): the coupling terms a
  non-centrosymmetric Phi adds;
* disc 3's own fabric (its four contact normals), the areal strain of the element, the centre spacing
  behind the gauge of (45), the sign of f^L in (50).
"""

from __future__ import annotations

import sympy as sp

from ..model import contact as cl
from ..model.geometry import CONTACTS, DISC_CENTRES
from ..symbolic.derivation import exact_normal
from ..symbolic.symbols import S
from .indices import THC, X1, X2, ctx_sec3

__all__ = ["E3", "rigid_rotation", "dissipation_7", "homogeneous_contact", "kappa_factor", "compatibility",
           "ring_integral", "psi_conjugates", "phi_coupling", "disc3_fabric", "isotropic_fabric", "areal_strain", "gauge_spacing", "fl_sign"]

E3 = {(1, 2): 1, (2, 1): -1, (1, 1): 0, (2, 2): 0}
IJ = ((1, 1), (1, 2), (2, 1), (2, 2))


def _eps():
    return {ij: sp.Symbol(f"eps{ij[0]}{ij[1]}", real=True) for ij in IJ}


def rigid_rotation():
    """(1)-(2) for u = omega e3 x x with a uniform omega: {(i, j): eps_ij}, kappa, and eps_12 with the
    other sign of e_ij3 (what (1) would give if its e_ij3 had the opposite sign)."""
    w = sp.Symbol("omega0", real=True)
    u = (-w * X2, w * X1)
    x = (X1, X2)
    eps = {(i, j): sp.simplify(sp.diff(u[i - 1], x[j - 1]) + E3[i, j] * w) for i, j in IJ}
    other = sp.simplify(sp.diff(u[0], X2) - E3[1, 2] * w)
    return eps, (sp.diff(w, X1), sp.diff(w, X2)), other


def dissipation_7():
    """(7) with psi depending on eps, kappa only through eps - eps^p, kappa - kappa^p (any function):
    D - (sigma_ij d eps^p_ij + mu_i d kappa^p_i), which must be 0, and D itself."""
    eps, ep = _eps(), {ij: sp.Symbol(f"eps_p{ij[0]}{ij[1]}", real=True) for ij in IJ}
    kap = {i: sp.Symbol(f"kappa{i}", real=True) for i in (1, 2)}
    kp = {i: sp.Symbol(f"kappa_p{i}", real=True) for i in (1, 2)}
    de = {ij: sp.Symbol(f"d_eps_p{ij[0]}{ij[1]}", real=True) for ij in IJ}
    dk = {i: sp.Symbol(f"d_kappa_p{i}", real=True) for i in (1, 2)}
    psi = sp.Function("psi")(*[eps[ij] - ep[ij] for ij in IJ], *[kap[i] - kp[i] for i in (1, 2)])
    D = -(sum(sp.diff(psi, ep[ij]) * de[ij] for ij in IJ) + sum(sp.diff(psi, kp[i]) * dk[i] for i in (1, 2)))
    work = sum(sp.diff(psi, eps[ij]) * de[ij] for ij in IJ) + sum(sp.diff(psi, kap[i]) * dk[i] for i in (1, 2))
    return sp.simplify(D - work), D


def homogeneous_contact(n, s=0, eps_plastic=None, kappa_plastic=None):
    """(8)-(10) from (19)-(22): disc a at x_b + 2R n, a homogeneous gradient g = eps - e3 omega with omega
    taken the fraction s of the way from the centre of b to that of a, curvature kappa (omega_a =
    omega_b + 2R kappa.n).  Returns (du_en, du_et, dw_e) in eps_ij and kappa_i (omega_b = omega), with the
    elastic parts eps - eps_plastic, kappa - kappa_plastic where plastic names are given."""
    R = S("R")
    omega = sp.Symbol("omega", real=True)
    eps = _eps()
    kap = {i: sp.Symbol(f"kappa{i}", real=True) for i in (1, 2)}
    w_at = omega + s * sum(kap[i] * 2 * R * n[i - 1] for i in (1, 2))
    g = {(i, j): eps[i, j] - E3[i, j] * w_at for i, j in IJ}
    ua = tuple(sum(g[i, j] * 2 * R * n[j - 1] for j in (1, 2)) for i in (1, 2))
    wa = omega + sum(kap[i] * 2 * R * n[i - 1] for i in (1, 2))
    du_n, du_s = cl.normal_shear(ua, (0, 0), wa, omega, n, R)
    out = [sp.expand(du_n), sp.expand(du_s), sp.expand(cl.relative_rotation(wa, omega))]
    sub = {}
    if eps_plastic:
        sub.update({eps[ij]: eps[ij] - sp.Symbol(f"{eps_plastic}{ij[0]}{ij[1]}", real=True) for ij in IJ})
    if kappa_plastic:
        sub.update({kap[i]: kap[i] - sp.Symbol(f"{kappa_plastic}{i}", real=True) for i in kap})
    return [sp.expand(e.xreplace(sub)) for e in out]


def kappa_factor():
    """(s, factor): the kappa term of (9) is factor * 2 R^2 kappa.n when omega is taken the fraction s of
    the way from b to a (exact in s)."""
    s = sp.Symbol("s", real=True)
    n = ctx_sec3()["n"]
    du_s = homogeneous_contact(n, s)[1]
    kap = sum(sp.Symbol(f"kappa{i}", real=True) * n[i - 1] for i in (1, 2))
    kterm = sum(sp.diff(du_s, sp.Symbol(f"kappa{i}", real=True)) * sp.Symbol(f"kappa{i}", real=True) for i in (1, 2))
    return s, sp.factor(sp.simplify(kterm / (2 * S("R") ** 2 * kap)))


def compatibility():
    """The kappa for which eps_ij = u_i,j + e_ij3 omega can be constant with omega = omega0 + kappa.x:
    u_i,jk = u_i,kj needs e_ij3 kappa_k = e_ik3 kappa_j; returns sympy's solution."""
    kap = {i: sp.Symbol(f"kappa{i}", real=True) for i in (1, 2)}
    conds = {-E3[i, j] * kap[k] + E3[i, k] * kap[j] for i in (1, 2) for j in (1, 2) for k in (1, 2)} - {0}
    return sp.solve(sorted(conds, key=str), [kap[1], kap[2]], dict=True)


def _ring_monomial(p, q):
    """int_0^{2 pi} sin^p cos^q d theta (0 unless p and q are both even)."""
    if p % 2 or q % 2:
        return sp.Integer(0)
    return 2 * sp.gamma(sp.Rational(p + 1, 2)) * sp.gamma(sp.Rational(q + 1, 2)) / sp.gamma(sp.Rational(p + q + 2, 2))


_SN, _CS = sp.symbols("_sin _cos")


def _ring_poly(expr):
    """expr, a polynomial in sin, cos of multiples of theta_c, as a polynomial in sin theta_c, cos theta_c."""
    e = sp.expand(sp.expand_trig(expr)).xreplace({sp.sin(THC): _SN, sp.cos(THC): _CS})
    return sp.Poly(e, _SN, _CS)


def _integrate_poly(poly):
    """int_0^{2 pi} of a polynomial in sin theta_c, cos theta_c, term by term."""
    return sp.expand(sum(coef * _ring_monomial(p, q) for (p, q), coef in poly.terms()))


def ring_integral(expr):
    """int_0^{2 pi} expr d theta_c for a polynomial in sin, cos of multiples of theta_c: exact, term by
    term (sin^p cos^q integrated in closed form)."""
    return _integrate_poly(_ring_poly(expr))


class _Sec3Ring:
    """Sec. 3's integrals, exact, in one polynomial ring over the rationals (sympy's `ring`), whose
    generators are sin theta_c, cos theta_c, 1/V and the given symbols.  An integrand (a polynomial in
    sin, cos of multiples of theta_c and the symbols) is a ring element; `phi_int(f)` = int_0^{2 pi} Phi f
    d theta_c, monomial by monomial (int sin^p cos^q is a rational times pi, so N/(2 pi) times it is a
    rational times N), for Phi = N/(2 pi) times `phi` (1: isotropic); `expr(p)` is the ring element as
    sympy's expanded expression, with 1/V for its generator.  In place of sympy's expand of the same sums:
    the same expressions, without the expression trees in between."""

    def __init__(self, symbols):
        self.v_inv = sp.Dummy("V_inv")
        names = [_SN, _CS, self.v_inv] + sorted(set(symbols) - {THC}, key=str)
        self.ring, *gens = sp.ring(names, sp.QQ)
        self.g = dict(zip(names, gens))
        self.phi = self.ring.one
        self._weights = {}

    def poly(self, e):
        return self.ring.from_expr(sp.expand(sp.expand_trig(e)).xreplace({sp.sin(THC): _SN, sp.cos(THC): _CS}))

    def phi_int(self, f):
        out = {}
        for mon, c in (f * self.phi).items():
            p, q = mon[0], mon[1]
            if p % 2 or q % 2:
                continue
            if (p, q) not in self._weights:  # int sin^p cos^q / (2 pi): a rational
                self._weights[p, q] = sp.QQ.convert(_ring_monomial(p, q) / (2 * sp.pi))
            key = (0, 0) + mon[2:]
            out[key] = out.get(key, 0) + c * self._weights[p, q]
        return self.ring.from_dict({k: c for k, c in out.items() if c}) * self.g[S("N")]

    def expr(self, p):
        return p.as_expr().xreplace({self.v_inv: 1 / S("V")})


def _springs():
    """(8)-(10) at omega = 0: ((kn, du_en with eps^pn), (kt, du_et with eps^pt), (kr R^2, dw_e))."""
    n, omega = ctx_sec3()["n"], sp.Symbol("omega", real=True)
    du_n = homogeneous_contact(n, 0, "eps_pn", "kappa_p")[0]
    du_s, dw = homogeneous_contact(n, 0, "eps_pt", "kappa_p")[1:]
    return tuple((k, e.subs(omega, 0)) for k, e in ((S("kn"), du_n), (S("kt"), du_s), (S("kr") * S("R")**2, dw)))


def psi_conjugates():
    """The reference of (11)-(12): sigma_ij = d psi / d eps_ij and mu_i = d psi / d kappa_i at omega = 0
    for psi = (1/2V) int Phi [kn du_en^2 + kt du_et^2 + kr R^2 dw_e^2]/2 with the isotropic Phi = N/(2 pi)
    and (8)-(10) (normal part with eps^pn, tangential part with eps^pt): {'sigma': {(i, j): expanded
    expression}, 'mu': {(i,): ...}}.  psi and its derivatives in _Sec3Ring: the expressions that sympy's
    diff of the integrated psi, expanded, gives (the same srepr), in 0.12-0.16 s against 0.84 s of CPU
    on a slow host (2026-12-24)."""
    springs = _springs()  # omega = 0 before d / d eps, d / d kappa or after: the same
    ring = _Sec3Ring(set().union(*(e.free_symbols | k.free_symbols for k, e in springs)) | {S("N")})
    g = ring.g
    psi = ring.phi_int(sum((ring.poly(k) * ring.poly(e)**2 for k, e in springs), ring.ring.zero)) * g[ring.v_inv] / 4

    def conj(x):
        return ring.expr(psi.diff(g[x]))

    eps, kap = _eps(), {i: sp.Symbol(f"kappa{i}", real=True) for i in (1, 2)}
    return {"sigma": {ij: conj(eps[ij]) for ij in IJ}, "mu": {(i,): conj(kap[i]) for i in (1, 2)}}


def phi_coupling(order=4):
    """(11)-(12) for Phi = N/(2 pi) [1 + sum_k (a_k cos k th + b_k sin k th)], k <= order: the stress and
    couple stress from psi = (1/2V) int Phi [kn du_en^2 + kt du_et^2 + kr R^2 dw_e^2]/2 minus the printed
    forms (11), (12) with the same Phi.  Returns {'sigma': {(i, j): diff}, 'mu': {(i,): diff}, 'harmonics':
    (a, b), 'coupling_ok': whether diff = (2R^3 kt/V)(kappa - kappa^p)_k int t_i n_j n_k Phi (resp. for mu)}.
    psi is quadratic, so sigma_ij = (1/2V) int Phi [kn du_en d du_en / d eps_ij + kt du_et d du_et / d eps_ij].

    The algebra is done in _Sec3Ring, the differences compared there.  The result is the expression that
    sympy's expand of the same sums gives (the same srepr, orders 1, 2 and 4), in a sixth of the CPU
    time: 0.19-0.27 s against 1.17-1.34 s, three runs each with sympy's cache cleared, on a slow host
    (2026-12-24).  tests/test_mechanics.py checks it against a quadrature at random values."""
    R, N, kt, kr = (S(k) for k in ("R", "N", "kt", "kr"))
    a = sp.symbols(f"a1:{order + 1}", real=True)
    b = sp.symbols(f"b1:{order + 1}", real=True)
    springs = _springs()
    eps, kap = _eps(), {i: sp.Symbol(f"kappa{i}", real=True) for i in (1, 2)}
    ee = {ij: eps[ij] - sp.Symbol(f"eps_pn{ij[0]}{ij[1]}", real=True) for ij in IJ}
    et = {ij: eps[ij] - sp.Symbol(f"eps_pt{ij[0]}{ij[1]}", real=True) for ij in IJ}
    ke = {i: kap[i] - sp.Symbol(f"kappa_p{i}", real=True) for i in (1, 2)}

    names = set(a) | set(b) | {N, R, kt, kr}
    for e in [e for _, e in springs] + [k for k, _ in springs] + [*ee.values(), *et.values(), *ke.values()]:
        names |= e.free_symbols
    ring = _Sec3Ring(names)
    g, poly, phi_int = ring.g, ring.poly, ring.phi_int
    ring.phi = 1 + sum(g[a[k - 1]] * poly(sp.cos(k * THC)) + g[b[k - 1]] * poly(sp.sin(k * THC))
                       for k in range(1, order + 1))
    ring_springs = [(poly(k), poly(e)) for k, e in springs]

    def conjugate(x):  # d psi / d x, x = eps_ij or kappa_i
        terms = (k * phi_int(du * du.diff(g[x])) for k, du in ring_springs if du.diff(g[x]) != 0)
        return sum(terms, ring.ring.zero) * g[ring.v_inv] / 2

    E, T, K = ({k: poly(v) for k, v in d.items()} for d in (ee, et, ke))
    zero = ring.ring.zero
    Rg, kng, ktg, krg, vi = g[R], g[S("kn")], g[kt], g[kr], g[ring.v_inv]
    nr, tr = (-g[_SN], g[_CS]), (g[_CS], g[_SN])  # n and t of ctx_sec3 in the ring
    ni, ti = (lambda k: nr[k - 1]), (lambda k: tr[k - 1])

    out = {"sigma": {}, "mu": {}, "harmonics": (a, b)}
    ok = True
    for i, j in IJ:
        printed = 2 * Rg**2 * vi * sum((kng * E[k, l] * phi_int(ni(i) * ni(j) * ni(k) * ni(l))
                                        + ktg * T[k, l] * phi_int(ti(i) * ni(j) * ti(k) * ni(l)) for k, l in IJ), zero)
        diff = conjugate(eps[i, j]) - printed
        want = 2 * Rg**3 * ktg * vi * sum((K[k] * phi_int(ti(i) * ni(j) * ni(k)) for k in (1, 2)), zero)
        ok &= diff == want
        out["sigma"][i, j] = ring.expr(diff)
    for i in (1, 2):
        printed = 2 * Rg**4 * vi * (ktg + krg) * sum((K[j] * phi_int(ni(i) * ni(j)) for j in (1, 2)), zero)
        diff = conjugate(kap[i]) - printed
        want = 2 * Rg**3 * ktg * vi * sum((T[k, l] * phi_int(ti(k) * ni(l) * ni(i)) for k, l in IJ), zero)
        ok &= diff == want
        out["mu"][(i,)] = ring.expr(diff)
    out["coupling_ok"] = bool(ok)
    return out


def disc3_fabric():
    """Disc 3's own contact normals (from its centre towards 4, 2, 1, 5; exact): the fabric tensor
    F_ij = (1/N) sum n_i n_j and the third moment T_ijk = (1/N) sum n_i n_j n_k (zero for a
    centrosymmetric Phi), as sympy matrices / dict."""
    normals = []
    for c in CONTACTS:
        if 3 in (c.a, c.b):
            nx, ny = exact_normal(c)
            normals.append((nx, ny) if c.b == 3 else (-nx, -ny))
    N = len(normals)
    F = sp.Matrix(2, 2, lambda i, j: sp.nsimplify(sum(n[i] * n[j] for n in normals) / N))
    T = {(i, j, k): sp.nsimplify(sum(n[i] * n[j] * n[k] for n in normals) / N)
         for i in range(2) for j in range(2) for k in range(2)}
    return normals, F, T


def isotropic_fabric():
    """(1/N) int n_i n_j Phi dn for Phi = N/(2 pi)."""
    n = ctx_sec3()["n"]
    return sp.Matrix(2, 2, lambda i, j: ring_integral(n[i] * n[j]) / (2 * sp.pi))


def areal_strain():
    """dA/A - 1 of the element for principal strains e1, e2 (det(I + eps) - 1) and its first order."""
    e1, e2 = sp.symbols("eps1 eps2", real=True)
    full = sp.expand(sp.Matrix([[1 + e1, 0], [0, 1 + e2]]).det() - 1)
    return full, sum(full.coeff(e, 1).subs({e1: 0, e2: 0}) * e for e in (e1, e2))


def gauge_spacing():
    """(vertical centre spacing of discs 3 and 4, horizontal spacing of 3 and 2, 2R / the former):
    exact, from the reference centres of grainbreak.model.geometry (x = a R, y = b sqrt(3) R)."""
    R = S("R")
    (x3, y3), (x4, y4), (x2, _) = DISC_CENTRES[3], DISC_CENTRES[4], DISC_CENTRES[2]
    dy = sp.sqrt(3) * R * (y4 - y3)
    return dy, R * (x2 - x3), sp.nsimplify(2 * R / dy)


def fl_sign():
    """(50) from (47) at theta = pi/2 (du_en = 2R (eps1 - eps1^pn)), solved for eps1^pn with the
    separation-positive elastic displacement of 5-3 (du_en = f/k) and with (18)'s F^L = k^L (du)^L,
    (du)^L = -du_en (grainbreak.model.contact.lateral_compression): (with f, with F^L)."""
    e1, e1p, R, kL = S("eps1"), S("eps1_pn"), S("R"), S("kL")
    f, FL = sp.symbols("f F_L", real=True)
    du = sp.Symbol("du_en", real=True)
    sol = sp.solve(sp.Eq(du, 2 * R * (e1 - e1p)), e1p)[0]
    with_f = sp.expand(sol.subs(du, f / kL))
    with_FL = sp.expand(sol.subs(du, sp.solve(sp.Eq(FL, kL * cl.lateral_compression(du)), du)[0]))
    return with_f, with_FL
