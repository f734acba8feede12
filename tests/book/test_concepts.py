"""iwmlib.book.concepts: the concepts chapter's computations."""

import numpy as np
import pytest

import iwmlib as iwm
from iwmlib.book.concepts import (
    admittance_agreement,
    gap_band_shares,
    layout_admittances,
    running_rms,
    symbolic_admittance,
)
from iwmlib.networks import Biquadratic


def test_symbolic_admittances_are_the_libraries():
    admittances = layout_admittances(["I-1", "III-4", "III-7"])
    assert set(admittances) == {"I-1", "III-4", "III-7"}
    assert admittance_agreement(admittances, points=10) < 1e-12


def test_symbolic_admittance_refuses_a_biquadratic():  # it raised AttributeError (no .children)
    with pytest.raises(TypeError, match="no symbolic admittance for Biquadratic"):
        symbolic_admittance(Biquadratic())


def test_running_rms():
    t = np.linspace(0.0, 1.0, 5)
    np.testing.assert_allclose(running_rms(t, np.full(5, 3.0)), 3.0)
    assert running_rms(t, np.array([1.0, -1.0, 1.0, -1.0, 1.0]))[-1] == pytest.approx(1.0)


def test_band_shares_add_up_and_jm_is_the_band_rms_over_root_two():
    shares = gap_band_shares(iwm.Design())
    assert shares["below"] + shares["above"] == pytest.approx(1.0, rel=1e-12)
    assert shares["band_rms"] ** 2 == pytest.approx(shares["below"] * shares["Jm_H2"] ** 2, rel=1e-9)
    assert shares["Jm"] == pytest.approx(shares["band_rms"] / np.sqrt(2.0), rel=1e-3)  # Eq. 6 is a Riemann sum
