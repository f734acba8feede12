"""iwmlib.indices.evaluate: one design's indices, by either route, with its checks."""

import math

import pytest

import iwmlib as iwm
from iwmlib.indices.evaluate import default_indices, evaluate


def test_the_default_design_is_the_benchmark():
    assert evaluate() == default_indices()


def test_indices_scale_with_the_root_of_speed_and_roughness():
    base = evaluate(road=iwm.Road())
    other = evaluate(road=iwm.Road(speed=2 * iwm.Road().speed, kappa=3 * iwm.Road().kappa))
    for name in ("J1", "J3", "Jm"):
        assert getattr(other, name) / getattr(base, name) == pytest.approx(math.sqrt(6.0), rel=1e-12)


def test_the_routes_agree():
    design = iwm.Design(stator_bush=iwm.absorber("III-3", k=4e4, c=900.0, b=30.0))
    a = evaluate(design, method="polynomial")
    b = evaluate(design, method="state-space")
    assert b.J1 == pytest.approx(a.J1, rel=1e-8) and b.Jm == pytest.approx(a.Jm, rel=1e-8)


def test_unknown_method_is_refused():
    with pytest.raises(ValueError, match="method"):
        evaluate(method="quadrature")
