"""The reference of every printed equation item: what it is checked against.

From the derivation artefact (Sec. 2.4), from the contact laws and kinematics in code (Secs. 1-3:
grainbreak.model.contact), or from other printed equations (steps of the paper's own argument).
`REFERENCES[(equation id, item)]` is a builder: Context -> Expected.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ..model import contact as cl
from ..symbolic.parsing import parse
from ..symbolic.symbols import S
from . import micropolar
from .context import Expected, sub
from .dependencies import FROM_PRINTED, dependents, reads
from .indices import X1, X2, ctx_sec3

__all__ = ["REFERENCES", "homogeneous_contact", "reads", "dependents"]


def _derived(name, reference=None, rename=None, mode="equal", assumptions=()):
    def build(ctx):
        e = ctx.d[name]
        if rename:
            e = sub(e, {k: S(v) for k, v in rename.items()})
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


def homogeneous_contact(ctx, eps_plastic=None, kappa_plastic=None):
    """(8)-(10) from (19)-(22): disc a at x_b + 2R n, homogeneous gradient g and curvature kappa,
    omega at the centre of b (grainbreak.audit.micropolar.homogeneous_contact with s = 0).  Returns
    (du_en, du_et, dw_e) in eps_ij = g_ij + e_ij3 omega, with the elastic parts eps - eps_plastic,
    kappa - kappa_plastic where plastic names are given."""
    return micropolar.homogeneous_contact(ctx_sec3()["n"], 0, eps_plastic, kappa_plastic)


def _rigid_rotation(ctx):
    eps, kap, other = micropolar.rigid_rotation()
    zero = all(v == 0 for v in eps.values()) and all(k == 0 for k in kap)
    return Expected(None, "definition", status="consistent" if zero else "inconsistent", evidence=(
        "checked (sympy): a rigid rotation u = omega0 e3 x x with a uniform omega = omega0 gives eps_ij = "
        + sp.sstr({f"{i}{j}": v for (i, j), v in eps.items()}) + f" and kappa = {sp.sstr(kap)}, as a strain must; "
        f"with e_ij3 of the other sign (1) would give eps_12 = {sp.sstr(other)}, so the printed sign is the one "
        "that fits counter-clockwise omega (the sign of (19))"))


def _dissipation(ctx):
    rest, D = micropolar.dissipation_7()
    return Expected(None, "definition", status="consistent" if rest == 0 else "inconsistent", evidence=(
        "checked (sympy): with psi depending on eps, kappa only through eps - eps^p and kappa - kappa^p "
        "(any function), d psi / d eps^p = -sigma and d psi / d kappa^p = -mu, so (7) gives "
        f"D - (sigma_ij d eps^p_ij + mu_i d kappa^p_i) = {sp.sstr(rest)}: D is the plastic work, and the "
        "second law (D > 0 when plastic deformation occurs) is a condition on it. Assumed: psi(eps - eps^p, "
        "kappa - kappa^p), the form (8)-(10) give it"))


def _build_8_10(which, eps_plastic="eps_p"):
    def build(ctx):
        vals = homogeneous_contact(ctx, eps_plastic, "kappa_p")
        return Expected(vals[which], "(19)-(22) for a homogeneous deformation between neighbours 2R apart, "
                        "elastic parts eps - eps^p, kappa - kappa^p",
                        assumptions=["homogeneous displacement gradient and curvature over the pair",
                                     "omega taken at the centre of disc b",
                                     "t = (n_2, -n_1) as in Sec. 3"],
                        mode="index")
    return build


@lru_cache(maxsize=None)
def _psi_11_12():
    """d psi / d eps and d psi / d kappa at omega = 0, psi = (1/2V) Int Phi [kn du_en^2 + kt du_et^2 +
    kr R^2 dw_e^2]/2 with Phi = N/(2 pi) (grainbreak.audit.micropolar.psi_conjugates; shared by both)."""
    return micropolar.psi_conjugates()


def _build_11_12(which):
    def build(ctx):
        comps = dict(_psi_11_12()["sigma" if which == "sigma" else "mu"])
        return Expected(comps, "sigma = d psi / d eps, mu = d psi / d kappa (5)-(6) with "
                        "psi = (1/2V) Int Phi [kn du_en^2 + kt du_et^2 + kr R^2 dw_e^2]/2 and (8)-(10)",
                        mode="index", assumptions=[
                            "psi as above (the paper does not state it): each contact shared by two particles",
                            "isotropic density Phi = N/(2 pi) (for which the eps-kappa coupling terms vanish)",
                            "normal part with eps^pn, tangential part with eps^pt, as (11) writes them"])
    return build


def _build_from_printed(eid, item, reference, phi=True):
    """Steps of the paper's own argument: (56) from (11), (57) from (12) (declared in
    grainbreak.audit.dependencies.FROM_PRINTED: the check of this item depends on that file)."""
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
    ("1", "eps"): _rigid_rotation,
    ("2", "kappa"): _definition(),
    ("3", "force_balance"): _virtual_work("force"),
    ("4", "moment_balance"): _virtual_work("moment"),
    ("5", "stress"): _definition(),
    ("6", "couple_stress"): _definition(),
    ("7", "dissipation"): _dissipation,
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
    **{k: _build_from_printed(*src) for k, src in FROM_PRINTED.items()},
}
