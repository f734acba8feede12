"""iwmlib.model: the lumped models (five-mass IWM, three-mass, quarter car) and the design."""

import numpy as np
import pytest

import iwmlib as iwm
from iwmlib.model import MODELS, Design, build_model, iwm_model, quarter_car_model, three_mass_model
from iwmlib.parameters import VehicleParameters

P = VehicleParameters()


def test_the_iwm_model_is_the_papers_five_masses():
    m = iwm_model(P)
    assert m.masses == (P.m1, P.m2, P.m31, P.m32, P.m33)
    assert m.slots == ("strut", "stator_bush", "rotor_bush")
    assert m.tyre_stiffness == P.k1


@pytest.mark.parametrize("build", [iwm_model, three_mass_model, quarter_car_model])
def test_every_model_carries_the_same_unsprung_and_body_mass(build):
    m = build(P)
    body = m.masses[m.body_node]
    assert body == P.m2
    assert sum(m.masses) - body == pytest.approx(P.m1 + P.m31 + P.m32 + P.m33, rel=1e-15)


@pytest.mark.parametrize("name", list(MODELS))
def test_stiffness_matrix_is_symmetric_and_only_the_tyre_holds_the_car(name):
    m = build_model(name, P)
    K = m.stiffness_matrix
    np.testing.assert_array_equal(K, K.T)
    # a rigid translation of every mass stretches the tyre spring only
    expected = np.zeros(m.n_masses)
    expected[m.tyre_node] = m.tyre_stiffness
    np.testing.assert_allclose(K @ np.ones(m.n_masses), expected, atol=1e-6 * m.tyre_stiffness)
    assert np.all(np.linalg.eigvalsh(K) > -1e-6 * np.abs(K).max())  # fixed springs store energy


def test_incidence_of_each_slot():
    m = iwm_model(P)
    for slot in m.slots:
        e = m.incidence(slot)
        assert sorted(e.tolist()).count(0.0) == m.n_masses - 2 and e.sum() == 0.0
    with pytest.raises(ValueError, match="no absorber slot"):
        m.incidence("seat")


def test_unknown_model_is_refused():
    with pytest.raises(ValueError):
        build_model("half-car", P)


def test_design_replace_keeps_the_other_locations():
    d = Design().replace(strut=iwm.absorber("III-4", k=3e4, c=4e3, b=200.0))
    assert d.strut.name == "III-4" and d.strut.values["b"] == 200.0
    assert d.stator_bush == Design().stator_bush and d.rotor_bush == Design().rotor_bush
