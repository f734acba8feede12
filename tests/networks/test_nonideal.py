"""iwmlib.networks.nonideal: every inerter of a tree made non-ideal, (b ‖ cp) – kp."""

import numpy as np
import pytest

from iwmlib.networks import LAYOUTS, PARASITIC_SYMBOLS, Inerter, admittance, nonideal_tree, symbols


def test_an_inerter_becomes_a_parallel_damper_and_a_series_spring_written_by_hand():
    """Y = 1 / (1 / (b s + cp) + s / kp): the inerter and its damper in parallel, the spring in series."""
    s = 1j * 2 * np.pi * np.array([0.5, 3.0, 20.0])
    b, cp, kp = 40.0, 300.0, 2e5
    expected = 1.0 / (1.0 / (b * s + cp) + s / kp)
    got = admittance(nonideal_tree(Inerter("b")), {"b": b, "cp": cp, "kp": kp}, s)
    np.testing.assert_allclose(got, expected, rtol=1e-13)


@pytest.mark.parametrize("name", list(LAYOUTS))
def test_a_layout_without_an_inerter_is_unchanged_and_one_with_tends_to_the_ideal(name):
    tree = LAYOUTS[name]
    made = nonideal_tree(tree)
    if "b" not in symbols(tree):
        assert made == tree
        return
    assert set(symbols(made)) == set(symbols(tree)) | set(PARASITIC_SYMBOLS)
    values = {"k": 3e4, "c": 1500.0, "b": 80.0}
    values = {sym: values[sym] for sym in symbols(tree)}
    s = 1j * 2 * np.pi * np.array([0.3, 2.0, 15.0])
    ideal = admittance(tree, values, s)
    stiff = admittance(made, {**values, "kp": 1e14, "cp": 1e-9}, s)  # a rigid screw, no losses: the ideal inerter
    np.testing.assert_allclose(stiff, ideal, rtol=1e-7)
