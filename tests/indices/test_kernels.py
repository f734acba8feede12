"""The compiled loops of the batch evaluator against independent truths."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

from iwmlib import networks
from iwmlib.indices import kernels
from iwmlib.indices.rational import h2_squared_exact, is_hurwitz


def _random_polynomials(rng, count: int, degree: int) -> np.ndarray:
    """Real polynomials from random roots, about one in ten with a root in the right half-plane."""
    out = []
    for _ in range(count):
        half = degree // 2
        re = -(10 ** rng.uniform(-4, 1, half)) * np.where(rng.random(half) < 0.1, -1, 1)
        im = 10 ** rng.uniform(-1, 2, half)
        roots = np.concatenate([re + 1j * im, re - 1j * im])
        if degree % 2:
            roots = np.append(roots, -(10 ** rng.uniform(-2, 2)))
        out.append(np.real(np.poly(roots))[::-1] * 10 ** rng.uniform(-5, 5))
    return np.array(out)


@pytest.mark.parametrize("degree", [3, 8, 16])
def test_routh_never_certifies_an_unstable_polynomial(degree):
    rng = np.random.default_rng(degree)
    den = _random_polynomials(rng, 300, degree)
    fast = kernels.routh_stable(den)
    exact = np.array([is_hurwitz([Fraction(float(c)) for c in row]) for row in den])
    assert not np.any(fast & ~exact)  # conservative: never stable when exactly unstable
    assert np.mean(fast == exact) > 0.95  # and it decides nearly all
    assert fast.any() and (~fast).any()


def test_h2_solve_matches_the_exact_solve():
    rng = np.random.default_rng(7)
    den = _random_polynomials(rng, 200, 8)
    den = den[kernels.routh_stable(den)][:40]
    num = rng.normal(size=(len(den), 2, 8)) * np.abs(den[:, :8])[:, None, :]
    empty = (np.empty((0, den.shape[1])), np.empty((0, 2, 8)))
    h2, change, _ = kernels.h2_solve(den, num, *empty)
    converged = np.all(change <= 1e-11, axis=1)
    assert converged.mean() > 0.9
    for i in np.flatnonzero(converged)[:20]:
        exact = h2_squared_exact(num[i], den[i])
        assert h2[i] == pytest.approx(exact, rel=1e-12)


def test_jm_sums_match_a_direct_complex_evaluation():
    rng = np.random.default_rng(11)
    x = np.linspace(0.0, 1.0, 1571) ** 2
    num, den = rng.normal(size=(30, 2, 6)), rng.normal(size=(30, 2, 9))
    got = kernels.jm_sums(num, den, x)
    w = np.sqrt(x)

    def value(c):  # E(x) + j sqrt(x) O(x)
        return np.polyval(c[0][::-1], x) + 1j * w * np.polyval(c[1][::-1], x)

    want = np.array([np.sum(np.abs(value(n)) ** 2 / np.abs(value(d)) ** 2) for n, d in zip(num, den)])
    np.testing.assert_allclose(got, want, rtol=1e-11)


def test_tree_with_a_repeated_symbol_has_no_map():
    k = networks.Spring("k")
    tree = networks.Parallel(networks.Series(k, networks.Inerter("b")), networks.Series(k, networks.Damper("c")))
    assert networks.monomial_maps(tree) is None
    p, q = networks.rational(tree, {"k": 2.0, "b": 3.0, "c": 5.0})  # still evaluated, by the recursion
    s = 1.7j
    assert np.polyval(p[::-1], s) / np.polyval(q[::-1], s) == pytest.approx(
        networks.admittance(tree, {"k": 2.0, "b": 3.0, "c": 5.0}, s)
    )


def test_exact_determinant_and_cofactor_against_sympy():
    """The integer-scaled Laplace expansion of iwmlib.indices.rational against SymPy's determinant."""
    import random

    import sympy

    from iwmlib.indices.rational import cofactor, determinant

    rng = random.Random(7)
    s = sympy.Symbol("s")
    n = 5
    matrix = [
        [tuple(Fraction(rng.randint(-40, 40), rng.choice((1, 2, 3, 8, 1024))) for _ in range(3)) for _ in range(n)]
        for _ in range(n)
    ]
    symbolic = sympy.Matrix(
        n, n, lambda r, c: sum(sympy.Rational(v.numerator, v.denominator) * s**i for i, v in enumerate(matrix[r][c]))
    )

    def as_poly(p):
        return sympy.expand(sum(sympy.Rational(v.numerator, v.denominator) * s**i for i, v in enumerate(p)))

    assert sympy.expand(as_poly(determinant(matrix)) - symbolic.det()) == 0
    assert sympy.expand(as_poly(cofactor(matrix, 1, 3)) - symbolic.cofactor(1, 3)) == 0
    assert determinant([]) == (Fraction(1),)


def test_outer_monomials_are_the_monomials_multiplied_out_bit_for_bit():
    rng = np.random.default_rng(3)
    values = 10 ** rng.uniform(-3, 6, (50, 7))
    values[:5] = [0.0, np.inf, np.nan, 1e300, 1e-300, 1.0, -2.0]  # rounding, overflow and NaN as numpy has them
    columns, counts = np.array([4, 0, 2, 6, 1, 3]), np.array([3, 0, 2, 1])
    expected, start = np.ones((50, 1)), 0
    with np.errstate(all="ignore"):
        for k in counts:
            names = [f"v{c}" for c in columns[start : start + k]]
            features = networks.monomials(names, {f"v{c}": values[:, c] for c in columns[start : start + k]}, (50,))
            expected = (expected[:, :, None] * features[:, None, :]).reshape(50, -1)
            start += k
    got = kernels.outer_monomials(values, columns, counts)
    assert got.shape == (50, 2**6) and np.array_equal(got, expected, equal_nan=True)


def test_scaled_halves_split_even_and_odd_coefficients_with_their_factors():
    rng = np.random.default_rng(4)
    for width in (1, 4, 7):
        c, factors = rng.normal(size=(6, width)), rng.normal(size=width)
        both = kernels.scaled_halves(c[:, ::1], factors)
        assert both.shape == (6, 2, (width + 1) // 2)
        assert np.array_equal(both[:, 0, : (width + 1) // 2], (c * factors)[:, 0::2])
        assert np.array_equal(both[:, 1, : width // 2], (c * factors)[:, 1::2])
        assert not both[:, 1, width // 2 :].any()  # padding
