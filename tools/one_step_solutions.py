"""Every solution of the one-step (instantaneous) re-equilibration after breakage, by enumeration.

    python tools/one_step_solutions.py [--set NAME=VALUE ...] [--history reference|breakage]

The laws after breakage are piecewise linear, so a one-step answer is an equilibrium in one set of
contact modes (frictional contact: open, or closed with sliding -1/0/+1 and rolling -1/0/+1; lateral
contact: open, elastic, capped) whose forces are consistent with those modes: the return mapping of
one step from the history at breakage.  This tool solves the linear system of every mode set (10^5
x 9 = 900000 for the seven contacts) and lists the consistent ones.  Default point: issue #15's
(alpha = 3, beta = 0.6, k2s = 5.25e4 N/m, kL = 1 N/m, rotations free).  About a minute.
"""

from __future__ import annotations

import argparse
import itertools
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from grainbreak.config.validate import load_config  # noqa: E402
from grainbreak.core.paths import CONFIG_FILE  # noqa: E402
from grainbreak.model import parameters as P  # noqa: E402
from grainbreak.model.geometry import BONDS, CONTACT_NAMES  # noqa: E402
from grainbreak.solve.event_model import KIND, NC, EventModel  # noqa: E402
from grainbreak.solve.events import solve_events  # noqa: E402
from grainbreak.solve.incremental import solve  # noqa: E402

FRICTIONAL = [("t", 0, 0)] + [("c", s, m) for s in (-1, 0, 1) for m in (-1, 0, 1)]
LATERAL = [("open",), ("el",), ("cap",)]
TOL = 1e-9


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--history", choices=("reference", "breakage"), default="reference")
    a = ap.parse_args(argv)
    over = {"alpha": 3.0, "beta": 0.6, "k2s": 5.25e4, "kL": 1.0}
    over.update({k: float(v) for k, v in (s.split("=", 1) for s in a.set)})
    cfg = load_config(CONFIG_FILE)
    p = P.resolve(cfg, cfg["figures"]["fig5"]["parameter_set"], over)
    # the state at breakage, from the exact event path stopped there
    Db = solve_events(p, dmax=1.0).breakage["Delta_b"]
    pre = solve_events({**p, "C_N": 1e30, "C_S": 1e30, "M_C": 1e30}, dmax=Db)
    m = EventModel(p, "free", "spring")
    q = pre.q[-1] * m.asm.scale
    D = -Db
    g_b = np.einsum("cij,j->ci", m.B, q) + m.b * D
    # base contacts: plastic slip / rotation before breakage (the path's history); bonds per --history
    c = solve(p, dmax=Db * (1 + 1e-12), steps=400)
    ib = c.breakage["index_before"] if c.breakage else len(c.F) - 1
    sp0, wp0 = np.zeros(NC), np.zeros(NC)
    ks, kr = p["k2s"], p["k2m"] * p["R"] ** 2
    for i in range(NC):
        if c.sliding[ib][i]:
            sp0[i] = g_b[i, 1] - c.forces[ib][i, 1] / ks
        if c.rolling[ib][i]:
            wp0[i] = g_b[i, 2] - c.forces[ib][i, 2] / kr
    if a.history == "breakage":
        for i in BONDS:
            sp0[i], wp0[i] = g_b[i, 1], g_b[i, 2]
    per = []
    for i in range(NC):
        rows = []
        for md in (LATERAL if KIND[i] == "lateral" else FRICTIONAL):
            Dm, cc = m.law(i, md, sp0[i], wp0[i], True)
            rows.append((md, m.BT[i] @ Dm @ m.B[i], m.BT[i] @ Dm @ m.b[i], m.BT[i] @ cc, Dm, cc))
        per.append(rows)
    t0 = time.perf_counter()
    found = []
    R, kn, cap_L = p["R"], p["k2n"], p["R"] * p["muL_sigmaL"]
    for combo in itertools.product(*[range(len(r)) for r in per]):
        K = sum(per[i][combo[i]][1] for i in range(NC))
        if np.linalg.cond(K) > 1e12:
            continue
        qq = np.linalg.solve(K, -(sum(per[i][combo[i]][2] for i in range(NC)) * D
                                  + sum(per[i][combo[i]][3] for i in range(NC))))
        g = np.einsum("cij,j->ci", m.B, qq) + m.b * D
        ok = True
        for i in range(NC):
            md = per[i][combo[i]][0]
            dn = g[i, 0]
            if KIND[i] == "lateral":
                comp = -dn
                ok = {"open": comp <= 0, "el": comp >= 0 and p["kL"] * comp <= cap_L,
                      "cap": p["kL"] * comp >= cap_L}[md[0]]
            elif md[0] == "t":
                ok = dn >= 0
            else:
                s, mm = md[1], md[2]
                lim, trial = p["mu_s"] * -kn * dn, ks * (g[i, 1] - sp0[i])
                liml, trialm = p["mu_m"] * R * -kn * dn, kr * (g[i, 2] - wp0[i])
                ok = (dn <= 0
                      and (abs(trial) <= lim * (1 + TOL) if s == 0 else s * trial >= lim * (1 - TOL))
                      and (abs(trialm) <= liml * (1 + TOL) if mm == 0 else mm * trialm >= liml * (1 - TOL)))
            if not ok:
                break
        if ok:
            f = np.array([per[i][combo[i]][4] @ g[i] + per[i][combo[i]][5] for i in range(NC)])
            found.append((-float(np.sum(m.b * f)), [per[i][combo[i]][0] for i in range(NC)]))
    print(f"{np.prod([len(r) for r in per])} mode sets in {time.perf_counter() - t0:.0f} s; "
          f"{len(found)} consistent one-step solution(s):")
    for F, modes in sorted(found):
        print(f"  F after = {F:.6f} N  " + ", ".join(f"{n}:{''.join(map(str, md))}" for n, md in zip(CONTACT_NAMES, modes)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
