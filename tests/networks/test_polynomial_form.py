"""iwmlib.networks.polynomial_form: the admittance as p/q and the static stiffness."""

import numpy as np
import pytest

from iwmlib.networks import (
    LAYOUTS,
    PARALLEL_SPRING_LAYOUTS,
    Parallel,
    Spring,
    admittance,
    rational,
    static_stiffness,
)

from .cases import VALUES, S, layout_values


@pytest.mark.parametrize("layout", list(LAYOUTS))
@pytest.mark.parametrize("vals", VALUES)
def test_rational_form_matches_direct_evaluation(layout, vals):
    p, q = rational(LAYOUTS[layout], layout_values(layout, vals))
    direct = admittance(LAYOUTS[layout], layout_values(layout, vals), S)
    via_poly = np.polyval(p[::-1], S) / np.polyval(q[::-1], S)
    np.testing.assert_allclose(via_poly, direct, rtol=1e-12)


def test_structural_common_factors_are_cancelled():
    # two springs in parallel: (k1 + k2)/s, not ((k1+k2) s)/s^2
    p, q = rational(Parallel(Spring("a"), Spring("b")), {"a": 1.0, "b": 2.0})
    np.testing.assert_array_equal(p, [3.0])
    np.testing.assert_array_equal(q, [0.0, 1.0])


def test_batchedlayout_values():
    c = np.array([1e3, 2e3, 5e3])
    p, q = rational(LAYOUTS["III-4"], {"k": 1e4, "c": c, "b": 50.0})
    assert p.shape[0] == q.shape[0] == 3


@pytest.mark.parametrize("layout", list(LAYOUTS))
def test_static_stiffness_is_unchanged_with_parallel_spring_fixed_to_zero(layout):
    vals = layout_values(layout, VALUES[0])
    if layout in PARALLEL_SPRING_LAYOUTS:
        assert static_stiffness(LAYOUTS[layout], vals) == pytest.approx(vals["k"])
        vals["k"] = 0.0
    assert static_stiffness(LAYOUTS[layout], vals) == 0.0
