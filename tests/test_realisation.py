"""iwmlib.realisation: the state-space realisation, against a hand-written two-mass receptance."""

import numpy as np
import pytest

import iwmlib as iwm
from iwmlib.model import quarter_car_model
from iwmlib.parameters import VehicleParameters
from iwmlib.realisation import decompose_admittance, state_space

P = VehicleParameters()
C = 3000.0  # strut damper [N s/m]


def _quarter_car_response(omega):
    """Body acceleration and tyre force per road velocity of the two-mass car, by its 2x2 dynamic stiffness."""
    mu, ms = P.m1 + P.m31 + P.m32 + P.m33, P.m2
    kt, k = P.k1, P.k2
    out = []
    for w in omega:
        s = 1j * w
        h = k + C * s  # strut: spring and damper
        A = np.array([[mu * s**2 + h + kt, -h], [-h, ms * s**2 + h]])
        zr = 1.0 / s  # road displacement per unit road velocity
        xu, xs = np.linalg.solve(A, np.array([kt * zr, 0.0]))
        out.append((s**2 * xs, kt * (zr - xu)))
    return np.array(out).T


def test_frequency_response_is_the_two_mass_receptance():
    ss = state_space(quarter_car_model(P), iwm.Design(strut=iwm.absorber("I-1", c=C)))
    omega = np.array([0.5, 3.0, 10.0, 60.0, 300.0])
    G = ss.frequency_response(omega)
    acc, tyre = _quarter_car_response(omega)
    np.testing.assert_allclose(np.abs(G[ss.outputs.index("acceleration")]), np.abs(acc), rtol=1e-10)
    np.testing.assert_allclose(np.abs(G[ss.outputs.index("tyre_force")]), np.abs(tyre), rtol=1e-10)


def test_the_checked_response_agrees_and_is_reliable():
    ss = state_space(iwm.iwm_model(P), iwm.Design(strut=iwm.absorber("III-4", k=3e4, c=4e3, b=200.0)))
    omega = np.linspace(0.1, 157.0, 200)
    checked, reliable, reason = ss.frequency_response_checked(omega)
    assert reliable, reason
    np.testing.assert_allclose(checked, ss.frequency_response(omega), rtol=1e-9, atol=1e-14)


def test_poles_of_the_benchmark_are_stable():
    ss = state_space(iwm.iwm_model(P), iwm.Design())
    assert ss.is_stable()
    assert np.all(ss.poles().real < 0)


def test_decompose_a_parallel_inerter_damper_and_spring():
    b, c, k = 150.0, 2000.0, 4e4
    p, q = np.array([k, c, b]), np.array([0.0, 1.0])  # Y = (k + c s + b s^2) / s
    inertance, damping, stiffness, num, den = decompose_admittance(p, q)
    assert (inertance, damping, stiffness) == pytest.approx((b, c, k), rel=1e-14)
    assert len(num) == 0
