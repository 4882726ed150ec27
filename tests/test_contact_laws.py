"""The caps of the contact laws take a scalar path for floats (grainbreak.model.contact): it must return
what numpy's minimum, maximum and clip return for the same floats, bit for bit -- signed zeros,
infinities, NaN, subnormals -- for Python floats and numpy float64 alike, and arrays keep numpy's path."""

import itertools
import math
import struct

import numpy as np
import pytest

from grainbreak.model import contact as cl

# the edge values overflow and multiply 0 by infinity on purpose: numpy's warnings about it are not news
pytestmark = pytest.mark.filterwarnings("ignore::RuntimeWarning")

VALUES = [0.0, -0.0, 1.0, -1.0, 2.5, -2.5, 3e-7, math.inf, -math.inf, math.nan, -math.nan, 1e-300, -1e-300, 5e-324,
          -5e-324, 1.7976931348623157e308]


def bits(x):
    assert isinstance(x, float)  # a scalar came back, not a 0-d array
    return struct.pack("<d", float(x))


def kinds(*xs):
    """The values as Python floats, as numpy float64, and mixed."""
    yield xs
    yield tuple(np.float64(x) for x in xs)
    yield tuple(np.float64(x) if k % 2 else x for k, x in enumerate(xs))


@pytest.mark.parametrize("ours, theirs", [(cl._minimum, np.minimum), (cl._maximum, np.maximum)])
def test_minimum_maximum_are_numpys_bit_for_bit(ours, theirs):
    for a, b in itertools.product(VALUES, VALUES):
        for A, B in kinds(a, b):
            assert bits(ours(A, B)) == bits(theirs(np.float64(A), np.float64(B))), (a, b)


def test_clip_is_numpys_bit_for_bit():
    for x, lo, hi in itertools.product(VALUES, VALUES, VALUES):
        for X, L, H in kinds(x, lo, hi):
            assert bits(cl._clip(X, L, H)) == bits(np.clip(np.float64(X), np.float64(L), np.float64(H))), (x, lo, hi)


def test_caps_on_floats_are_the_numpy_formula_on_scalars():
    """What the solver called before the scalar path: numpy's ufuncs on float64 scalars (numpy's loops
    for arrays may treat signed zeros otherwise, which is why the reference is taken per scalar)."""
    rng = np.random.default_rng(3)
    Fs = np.concatenate([rng.normal(size=200) * 10.0 ** rng.integers(-8, 4, 200), VALUES])
    Fn = np.concatenate([rng.normal(size=200) * 10.0 ** rng.integers(-8, 4, 200), VALUES[::-1]])
    for mu, R, cap in itertools.product((0.0, 0.3, 1.0), (1e-3, 1.0), (0.0, 1e-2)):
        for s_, n_ in zip(Fs, Fn):
            s_, n_ = np.float64(s_), np.float64(n_)
            lim = mu * np.maximum(-n_, 0.0)
            assert bits(cl.capped_shear(float(s_), float(n_), mu)) == bits(float(np.clip(s_, -lim, lim)))
            lim = mu * R * np.maximum(-n_, 0.0)
            assert bits(cl.capped_moment(s_, float(n_), mu, R)) == bits(float(np.clip(s_, -lim, lim)))
            assert bits(cl.lateral_force(float(s_), 2e4, cap)) == bits(float(np.minimum(2e4 * s_, cap)))


def test_caps_on_arrays_are_numpys():
    x = np.array(VALUES)
    assert np.array_equal(cl.capped_shear(x, x[::-1], 0.3), np.clip(x, -0.3 * np.maximum(-x[::-1], 0.0),
                                                                     0.3 * np.maximum(-x[::-1], 0.0)),
                          equal_nan=True)
    assert isinstance(cl.lateral_force(x, 2.0, 1.0), np.ndarray)


def test_caps_are_the_laws():
    """|F^s| <= mu max(-F^n, 0): a tensile contact carries no shear; a trial below the cap is kept."""
    assert cl.capped_shear(5.0, 1.0, 0.5) == 0.0
    assert cl.capped_shear(-5.0, -4.0, 0.5) == -2.0
    assert cl.capped_shear(1.5, -4.0, 0.5) == 1.5
    assert cl.capped_moment(5.0, -4.0, 0.5, 0.1) == pytest.approx(0.2)
    assert cl.lateral_force(3.0, 2.0, 5.0) == 5.0 and cl.lateral_force(1.0, 2.0, 5.0) == 2.0
