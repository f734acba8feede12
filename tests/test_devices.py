"""iwmlib.devices: inertances of built inerters from their geometry."""

import math

import pytest

from iwmlib.devices import ballscrew_inertance, disc_inertia, rack_pinion_inertance


def test_disc_inertia_is_half_m_r_squared():
    assert disc_inertia(2.0, 0.1) == pytest.approx(0.01, rel=1e-15)


def test_ballscrew_inertance_from_energy():
    # kinetic energy of the flywheel, J w^2 / 2, with w = 2 pi v / p, equals b v^2 / 2
    J, lead, v = 1e-3, 0.01, 0.3
    w = 2 * math.pi * v / lead
    assert ballscrew_inertance(J, lead) * v**2 / 2 == pytest.approx(J * w**2 / 2, rel=1e-12)
    # a finer lead gives a larger inertance, as 1/p^2
    assert ballscrew_inertance(J, lead / 2) == pytest.approx(4 * ballscrew_inertance(J, lead), rel=1e-12)


def test_rack_and_pinion():
    J, r = 2e-4, 0.02
    assert rack_pinion_inertance(J, r) == pytest.approx(J / r**2, rel=1e-12)
    assert rack_pinion_inertance(J, r, gear_ratio=3.0) == pytest.approx(9 * J / r**2, rel=1e-12)


@pytest.mark.parametrize("args", [(0.0, 0.01), (1e-3, -0.01), (math.nan, 0.01)])
def test_bad_geometry_is_refused(args):
    with pytest.raises(ValueError):
        ballscrew_inertance(*args)
