"""iwmlib.indices.definitions: the Jm grid, its step and Eq. 6 from a response."""

import math

import numpy as np
import pytest

from iwmlib.indices.definitions import Indices, jm_from_response, jm_grid, jm_step
from iwmlib.road import Road


def test_grid_and_step():
    omega = jm_grid()
    assert len(omega) == 1571 and omega[0] == 0.0 and omega[-1] == pytest.approx(157.0)
    assert jm_step(omega) == pytest.approx(0.1, rel=1e-12)
    assert jm_grid(1.0, 2.0, 0.25).tolist() == [1.0, 1.25, 1.5, 1.75, 2.0]


@pytest.mark.parametrize("args", [(2.0, 1.0, 0.1), (0.0, 1.0, 0.0), (-1.0, 1.0, 0.1), (0.0, math.inf, 0.1)])
def test_bad_grids_are_refused(args):
    with pytest.raises(ValueError):
        jm_grid(*args)


def test_eq6_of_a_flat_response_is_a_closed_form():
    # |G| = g on every grid point: Jm^2 = 2 pi V kappa * step * sum g^2  (Eq. 6 as a Riemann sum)
    road, g = Road(), 2e-3
    omega = jm_grid()
    response = np.full(len(omega), g, dtype=complex)
    expected = math.sqrt(2 * math.pi * road.speed * road.kappa * jm_step(omega) * len(omega) * g**2)
    assert jm_from_response(response, jm_step(omega), road) == pytest.approx(expected, rel=1e-12)


def test_indices_as_dict_has_the_computed_ones():
    ind = Indices(J1=1.0, J3=2.0, Jm=3e-3, Jm_H2=None)
    d = ind.as_dict()
    assert d["J1"] == 1.0 and d["J3"] == 2.0 and d["Jm"] == 3e-3
