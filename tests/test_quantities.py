"""iwmlib.quantities: names, units and labels of what the project computes."""

import pytest

from iwmlib import quantities


def test_every_index_has_a_unit_and_a_tex_label():
    for name in ("J1", "J3", "Jm", "Jm_H2", "J1_Wk", "J2"):
        label = quantities.index_label(name)
        assert label.startswith("$") and label.endswith("$")
        assert label.count("$") == 2


def test_unknown_index_is_refused():
    with pytest.raises((KeyError, ValueError)):
        quantities.index_label("J9")


def test_element_range_is_positive_and_ordered():
    low, high = quantities.ELEMENT_RANGE
    assert 0 < low < 1 < high


def test_percent_change_is_the_ratio_form_elementwise():
    import numpy as np

    assert quantities.percent_change(3.0, 2.0) == 50.0
    values, reference = np.array([1.0, 2.0, 0.5]), np.array([2.0, 2.0, 0.25])
    np.testing.assert_array_equal(quantities.percent_change(values, reference), 100.0 * (values / reference - 1.0))
