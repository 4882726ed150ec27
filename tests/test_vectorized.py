"""The vectorized breakage point equals the scalar closed form, with explicit statuses."""

import numpy as np

from grainbreak.generated import cache as artefacts
from grainbreak.solve import closedform

CH = {"theta_b_energy": "paper_38", "broken_contact_tension": "spring"}


def test_vectorized_equals_scalar():
    mod = artefacts.derived_module()
    rng = np.random.default_rng(5)
    n = 3000
    k2s = 10 ** rng.uniform(2, 8, n)
    a, b, g = (10 ** rng.uniform(-1, 1.5, n) for _ in range(3))
    P = dict(k2s=k2s, k2n=b * k2s, k1s=a * k2s, k1n=a * b * k2s, kL=g * k2s, k2m=k2s, k1m=a * k2s,
             C_N=rng.uniform(0.5, 5, n), C_S=rng.uniform(0.1, 2, n), R=np.full(n, 1e-3), M_C=np.full(n, 1e-2),
             mu_s=np.full(n, 0.7), mu_m=np.full(n, 0.02), muL_sigmaL=np.full(n, 1e3))
    Db, Fb, crit = closedform.breakage_point_vectorized(mod, P, chunk=1000)
    assert not np.isnan(Db).any() and not np.isnan(Fb).any()
    names = {0: "tension", 1: "shear", -1: None}
    for i in range(0, n, 7):
        r = closedform.evaluate(mod, {k: float(v[i]) for k, v in P.items()}, CH)
        assert names[int(crit[i])] == r.criterion
        if r.Delta_b is None:
            assert np.isinf(Db[i])
        else:
            assert abs(Db[i] / r.Delta_b - 1) < 1e-12 and abs(Fb[i] / r.F_b - 1) < 1e-12
    assert (crit == 0).any() and (crit == 1).any()  # both criteria govern somewhere in this range
