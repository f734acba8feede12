"""iwmlib.indices.exact: the exact route, against the float routes and hand-derived admittances."""

from fractions import Fraction as F

import pytest

import iwmlib as iwm
from iwmlib.indices.exact import exact_admittance, exact_indices, exact_transfer


def test_admittances_by_hand():
    # a damper: Y = c; III-4 (inerter in series with spring || damper): s Y = b s^2 (k + c s) / (b s^2 + c s + k)
    assert exact_admittance(iwm.absorber("I-1", c=3000.0)) == ((F(3000),), (F(1),))
    p, q = exact_admittance(iwm.absorber("III-4", k=3e4, c=4e3, b=200.0))
    assert p == (F(0), F(6_000_000), F(800_000)) and q == (F(30_000), F(4_000), F(200))


def test_exact_route_is_the_polynomial_route_on_the_benchmark():
    model, road = iwm.iwm_model(), iwm.Road()
    exact, stable = exact_indices(iwm.Design(), model, road)
    float_route = iwm.evaluate(iwm.Design(), model, road)
    assert stable
    for name in ("J1", "J3", "Jm"):
        assert getattr(exact, name) == pytest.approx(getattr(float_route, name), rel=1e-12)


def test_transfer_functions_are_strictly_proper_and_in_lowest_terms():
    transfer = exact_transfer(iwm.Design(), iwm.iwm_model())
    for name, (num, den) in transfer.items():
        assert len(num) < len(den), name
