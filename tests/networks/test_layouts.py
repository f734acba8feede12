"""iwmlib.networks.layouts: the named layouts and their removable parallel springs."""

import numpy as np
import pytest

from iwmlib.networks import (
    Damper,
    Parallel,
    Series,
    Spring,
    absorber,
)

S = np.array([0.3j, 2.0 + 5j, 40j, -1.0 + 300j, 5e3j])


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
