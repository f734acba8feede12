"""iwmlib.networks.elements: element trees and their admittance."""

import numpy as np
import pytest
import reference_model as ref

from iwmlib.networks import (
    LAYOUTS,
    Damper,
    Inerter,
    Parallel,
    Series,
    Spring,
    admittance,
    rational,
)

from .cases import VALUES, S, layout_values


@pytest.mark.parametrize("layout", list(LAYOUTS))
@pytest.mark.parametrize("vals", VALUES)
def test_admittance_matches_hand_formula(layout, vals):
    mine = admittance(LAYOUTS[layout], layout_values(layout, vals), S)
    hand = ref.admittance(layout, S, **layout_values(layout, vals))
    np.testing.assert_allclose(mine, hand, rtol=1e-12)


def test_any_series_parallel_tree():
    tree = Series(Parallel(Spring("k1"), Inerter("b1")), Parallel(Damper("c1"), Series(Spring("k2"), Inerter("b2"))))
    vals = {"k1": 1e5, "b1": 30.0, "c1": 2e3, "k2": 4e4, "b2": 80.0}
    s = S
    y1 = vals["k1"] / s + vals["b1"] * s
    y2 = vals["c1"] + 1 / (s / vals["k2"] + 1 / (vals["b2"] * s))
    expected = 1 / (1 / y1 + 1 / y2)
    np.testing.assert_allclose(admittance(tree, vals, s), expected, rtol=1e-12)
    p, q = rational(tree, vals)
    np.testing.assert_allclose(np.polyval(p[::-1], s) / np.polyval(q[::-1], s), expected, rtol=1e-11)
