"""iwmlib.polynomials: batched ascending-coefficient arithmetic, against numpy.polynomial."""

import numpy as np
import numpy.polynomial.polynomial as P
import pytest

from iwmlib import polynomials as poly

RNG = np.random.default_rng(3)


def test_mul_and_add_are_numpys_row_by_row():
    a, b = RNG.normal(size=(4, 3)), RNG.normal(size=(4, 5))
    for i in range(4):
        np.testing.assert_allclose(poly.mul(a, b)[i], P.polymul(a[i], b[i]), rtol=1e-13, atol=1e-14)
        np.testing.assert_allclose(poly.add(a, b)[i], P.polyadd(a[i], b[i]), rtol=1e-14)


def test_scale_substitutes_s():
    a = np.array([1.0, 2.0, 3.0])
    s = 0.7
    assert P.polyval(s, poly.scale(a, 2.0)) == pytest.approx(P.polyval(2.0 * s, a), rel=1e-14)


def test_mirror_is_a_of_minus_s():
    a = RNG.normal(size=6)
    assert P.polyval(0.3, poly.mirror(a)) == pytest.approx(P.polyval(-0.3, a), rel=1e-13)


def test_trim_keeps_the_batchs_degree():
    a = np.array([[1.0, 2.0, 0.0, 0.0], [1.0, 0.0, 3.0, 0.0]])
    assert poly.trim(a).shape == (2, 3)
    assert poly.trim(np.zeros((2, 3))).shape == (2, 1)


def test_cancel_common_s():
    p, q = np.array([0.0, 0.0, 1.0, 2.0]), np.array([0.0, 3.0, 4.0])
    p2, q2 = poly.cancel_common_s(p, q)
    np.testing.assert_array_equal(p2, [0.0, 1.0, 2.0])
    np.testing.assert_array_equal(q2, [3.0, 4.0])
