"""iwmlib.networks.layouts: the named layouts and their removable parallel springs."""

import numpy as np
import pytest

from iwmlib.networks import (
    LAYOUTS,
    Damper,
    Parallel,
    Series,
    Spring,
    absorber,
    symbols,
)

VALUES = [dict(k=2e4, c=3e3, b=150.0), dict(k=3e6, c=40.0, b=2.5), dict(k=120.0, c=8e4, b=9e3)]
S = np.array([0.3j, 2.0 + 5j, 40j, -1.0 + 300j, 5e3j])


def _values(layout, vals):
    return {sym: vals[sym] for sym in symbols(LAYOUTS[layout])}


def test_zero_parallel_spring_removes_the_branch():
    a = absorber("III-1", k=0.0, c=3e3, b=150.0)
    np.testing.assert_allclose(a.admittance(S), 3e3 + 150.0 * S, rtol=1e-14)
    with pytest.raises(ValueError, match="must be positive"):
        absorber("III-2", k=0.0, c=3e3, b=150.0)


def test_a_repeated_symbol_is_not_removable():
    tree = Parallel(Spring("k"), Series(Spring("k"), Damper("c")))
    with pytest.raises(ValueError, match="must be positive"):
        from iwmlib.networks import Absorber

        Absorber("custom", tree, {"k": 0.0, "c": 1.0})
