"""iwmlib.indices.rational: exact polynomial arithmetic, the exact Routh test and the exact H2 norm."""

import math
from fractions import Fraction as F

import pytest
import scipy.integrate

from iwmlib.indices.rational import h2_squared_exact, is_hurwitz, p_divmod, p_gcd, p_mul


def test_product_quotient_and_gcd():
    a, b = (F(1), F(1)), (F(2), F(1))  # 1 + s and 2 + s
    product = p_mul(a, b)
    assert product == (F(2), F(3), F(1))
    quotient, remainder = p_divmod(product, a)
    assert quotient == b and all(r == 0 for r in remainder)
    assert p_gcd(product, a) == a  # monic


@pytest.mark.parametrize(
    ("coefficients", "stable"),
    [([2, 3, 1], True), ([1, 0, 1], False), ([1, -1, 1], False), ([6, 11, 6, 1], True), ([1, 1, 1, 1, 1], False)],
)
def test_exact_routh_against_the_roots(coefficients, stable):
    assert is_hurwitz(coefficients) is stable


def test_h2_of_a_first_order_lag_is_a_half():
    assert h2_squared_exact([[1.0]], [1.0, 1.0]) == [pytest.approx(0.5, rel=1e-15)]


def test_h2_of_a_second_order_system_against_quadrature():
    # N = 1 + 2 s, D = 3 + 2 s + s^2: (1/2 pi) int over the real line of |N/D|^2
    def integrand(w):
        s = 1j * w
        return abs((1 + 2 * s) / (3 + 2 * s + s**2)) ** 2

    integral = 2 * scipy.integrate.quad(integrand, 0, math.inf, epsabs=0, epsrel=1e-12)[0] / (2 * math.pi)
    assert h2_squared_exact([[1.0, 2.0]], [3.0, 2.0, 1.0])[0] == pytest.approx(integral, rel=1e-10)
