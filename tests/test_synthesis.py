"""iwmlib.synthesis: networks of springs, dampers and inerters realising a given admittance."""

import numpy as np
import pytest

from iwmlib.networks import LAYOUTS, absorber, admittance, layout_biquadratic
from iwmlib.synthesis import nearest_layout, realise

VALUES = {"k": 3e4, "c": 4e3, "b": 200.0}


def _values(layout):
    from iwmlib.networks import layout_tree, symbols

    return {sym: VALUES[sym[0]] for sym in symbols(layout_tree(layout))}


@pytest.mark.parametrize("layout", [name for name in LAYOUTS if name != "III-5"])
def test_a_layouts_biquadratic_is_found_again(layout):
    num, den = layout_biquadratic(absorber(layout, **_values(layout)))
    found = nearest_layout(num, den)
    assert found["max_rel_diff"] < 1e-12
    # the same admittance (a layout may coincide with another for these values: compare Y, not names)
    omega = np.array([1.0, 10.0, 100.0])
    y_found = admittance(
        absorber(found["layout"], **found["values"]).tree,
        absorber(found["layout"], **found["values"]).values,
        1j * omega,
    )
    y_given = np.polyval(num, 1j * omega) / np.polyval(den, 1j * omega)
    np.testing.assert_allclose(y_found, y_given, rtol=1e-12)


def test_realise_gives_a_network_of_the_same_admittance():
    num, den = layout_biquadratic(absorber("III-4", **VALUES))
    net = realise(num, den)
    omega = np.logspace(-1, 3, 9)
    y_net = admittance(net.tree, net.values, 1j * omega)
    np.testing.assert_allclose(y_net, np.polyval(num, 1j * omega) / np.polyval(den, 1j * omega), rtol=1e-12)
    assert net.max_rel_error < 1e-12
    assert len(net.values) == 3


def test_a_damper_is_one_element():
    net = realise([0.0, 3000.0, 0.0], [0.0, 1.0, 0.0])
    assert list(net.values.values()) == [3000.0]


def test_a_non_positive_real_admittance_is_refused():
    with pytest.raises((ArithmeticError, ValueError)):
        realise([1.0, 0.0, 1.0], [1.0, 0.0, 4.0])
