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


def test_device_glues_against_the_formulas():
    from iwmlib.book.concepts import device_glues

    glued = {g.name: g for g in device_glues(0.5, 0.05, 0.005)}
    J = 0.5 * 0.5 * 0.05**2  # m r^2 / 2 [kg m^2]
    assert glued["flywheel_J"].value == pytest.approx(J * 1e4, rel=1e-14) and glued["flywheel_J"].unit == "kg cm²"
    assert glued["b_screw"].value == pytest.approx(J * (2 * np.pi / 0.005) ** 2, rel=1e-14)
    assert glued["b_rack"].value == pytest.approx(J * (4.0 / 0.02) ** 2, rel=1e-14)
    assert glued["b_ratio"].value == pytest.approx(glued["b_screw"].value / 0.5, rel=1e-14)


def test_the_road_record_and_the_gap_band_glues():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from iwmlib.book.concepts import gap_band_glues, road_record_glues
    from iwmlib.road import random_road

    model, road = iwm.iwm_model(), iwm.Road.from_kmh(60.0, 5e-7)
    glued = {
        g.name: g for g in road_record_glues(random_road(road, duration=20.0, fs=2000.0, seed=2), model, road, 20.0)
    }
    plt.close(glued["fig_running_rms"].value)
    index = iwm.evaluate(iwm.Design(), model, road)
    assert glued["index_J1"].value == index.J1
    assert glued["sim_J1_diff"].value == pytest.approx(100 * (glued["sim_J1"].value / index.J1 - 1), rel=1e-12)
    assert abs(glued["sim_J1_diff"].value) < 5 * glued["sim_J1_sigma"].value  # a 20 s record: within 5 sigma
    designs = {"default design": iwm.Design(), "example inerter design": iwm.Design()}
    shares = {g.name: g.value for g in gap_band_glues(designs, model, road)}
    below = gap_band_shares(iwm.Design(), model, road)["below"]
    assert shares["default_above"] == pytest.approx(100 * (1 - below), rel=1e-12)
    assert shares["example_above"] == shares["default_above"]
