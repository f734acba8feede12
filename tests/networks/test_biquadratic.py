"""iwmlib.networks.biquadratic: the excess of a biquadratic over the positive-real edge."""

import numpy as np


def test_the_excess_over_the_positive_real_edge():
    from iwmlib.networks import LAYOUTS, absorber, biquadratic_excess, layout_biquadratic, symbols

    values = {"k": 2e4, "c": 800.0, "b": 50.0}
    excess = {}
    for name, tree in LAYOUTS.items():
        num, den = layout_biquadratic(absorber(name, **{s: values[s] for s in symbols(tree)}))
        excess[name] = float(biquadratic_excess(num, den))
    # by hand (chapter 12, exercise 1): e = c for the damper, III-1 and III-7, the others on the edge
    assert {name for name, e in excess.items() if abs(e - 800.0) < 1e-9 * 800.0} == {"I-1", "III-1", "III-7"}
    assert all(abs(e) < 1e-9 * 800.0 for name, e in excess.items() if name not in ("I-1", "III-1", "III-7"))


def test_the_excess_has_the_sign_of_the_smallest_real_part_on_the_axis():
    from iwmlib.networks import biquadratic_excess

    rng = np.random.default_rng(7)
    num, den = 10.0 ** rng.uniform(-2, 2, (400, 3)), 10.0 ** rng.uniform(-2, 2, (400, 3))
    e = biquadratic_excess(num, den)
    assert e.shape == (400,)
    s = 1j * np.geomspace(1e-4, 1e4, 20001)[:, None]
    real = (np.polyval(num.T, s) / np.polyval(den.T, s)).real.min(axis=0)  # a second, direct test on a grid
    clear = np.abs(e) > 1e-3 * (num[:, 1] * den[:, 1])  # not within rounding of the edge
    assert clear.sum() > 300 and np.array_equal(e[clear] > 0, real[clear] > 0)
