"""iwmlib.weighting: the ISO 2631-1 Wk weighting, against the standard's table."""

from __future__ import annotations

import numpy as np
import pytest

from iwmlib.weighting import wk_gain, wk_polynomials

#: ISO 2631-1:1997, Table 3: Wk at the one-third-octave centre frequencies [Hz] (factors, three digits).
ISO_TABLE_WK = {
    0.5: 0.418,
    1.0: 0.482,
    2.0: 0.531,
    4.0: 0.967,
    5.0: 1.039,
    8.0: 1.036,
    10.0: 0.988,
    16.0: 0.768,
    31.5: 0.405,
    63.0: 0.186,
}


def test_wk_is_the_standards_table():
    for f, want in ISO_TABLE_WK.items():
        assert float(wk_gain(f)) == pytest.approx(want, abs=1.5e-3), f


def test_wk_is_band_limited_and_strictly_proper():
    num, den = wk_polynomials()
    assert num[0] == num[1] == 0.0 and len(num) < len(den)  # s^2 at low frequency: no static response
    assert wk_gain(1e-3) < 1e-4 and wk_gain(1e4) < 1e-3


def test_the_gain_is_the_modulus_of_the_polynomials():
    num, den = wk_polynomials()
    f = np.array([0.3, 1.0, 7.0, 40.0])
    s = 2j * np.pi * f
    direct = np.abs(
        np.polyval(np.asarray(num, dtype=float)[::-1], s) / np.polyval(np.asarray(den, dtype=float)[::-1], s)
    )
    np.testing.assert_allclose(wk_gain(f), direct, rtol=1e-12)
