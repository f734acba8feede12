"""iwmlib.networks.absorbers: absorbers, their values and topology checks."""

import numpy as np
import pytest

from iwmlib.networks import (
    LAYOUTS,
    absorber,
    parse_absorber_spec,
)

S = np.array([0.3j, 2.0 + 5j, 40j, -1.0 + 300j, 5e3j])


def test_paper_eq_a3_layout_iii2():
    k, c, b = 2e4, 3e3, 150.0
    s = S
    eq_a3 = (c * b * s**2 + k * c) / (b * s**2 + c * s + k)
    np.testing.assert_allclose(absorber("III-2", k=k, c=c, b=b).admittance(s), eq_a3, rtol=1e-13)


def test_name_must_match_topology_and_keys_unique():
    from iwmlib.networks import Absorber

    with pytest.raises(ValueError, match="topology of layout III-2"):
        Absorber("III-2", LAYOUTS["III-4"], {"k": 1.0, "c": 1.0, "b": 1.0})
    with pytest.raises(ValueError, match="given twice"):
        parse_absorber_spec("III-2:k=1e4,c=3000,b=150,k=2e4")
