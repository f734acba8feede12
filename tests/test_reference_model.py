"""Self-checks of the independent reference model ``reference_model.py``.

Reference numbers are from ``/work/shared/paper/reference-values.md``; the
5-mass parameters are the *reconstructed* Table 1 (not published).
"""

import math

import numpy as np
import pytest
import reference_model as ref
from scipy import optimize

V_DEFAULT = 60.0 / 3.6  # [m/s]
KAPPA = 5e-7  # [m^3/cycle]

# quarter-car check case (reference-values.md)
QC = dict(ms=250.0, mu=35.0, kt=150e3)
QC_V = 25.0


def _sig(x, ref_value, digits=6):
    """``x`` equals ``ref_value`` to ``digits`` significant figures."""
    return abs(x - ref_value) <= 0.5 * 10.0 ** (math.floor(math.log10(abs(ref_value))) - digits + 1)


@pytest.fixture(scope="module")
def default_indices():
    return ref.indices(ref.DEFAULT_PARAMS, *ref.default_networks(), V=V_DEFAULT, kappa=KAPPA, return_info=True)


# --------------------------------------------------------------- (a) benchmark
def test_default_benchmark_six_figures(default_indices):
    J, _ = default_indices
    assert _sig(J["J1"], 1.47332)
    assert _sig(J["J3"], 928.537)
    assert _sig(J["Jm"], 2.26487e-6)
    # paper's printed Eq. 7 (4 significant figures)
    assert _sig(J["J1"], 1.473, 4)
    assert _sig(J["J3"], 928.5, 4)
    assert _sig(J["Jm"], 2.265e-6, 4)


def test_default_quadrature_error_estimates(default_indices):
    _, info = default_indices
    for value in info.values():
        assert value < 1e-9


def test_jm_sum_zero_frequency_term():
    """The w = 0 term of the Jm sum is the exact limit 0 of (1/s) T."""
    P, (H, G, Y) = ref.DEFAULT_PARAMS, ref.default_networks()
    F1, F3, Fm = ref.frequency_responses(np.array([0.0]), P, H, G, Y)
    assert F1[0] == 0 and F3[0] == 0 and Fm[0] == 0
    # the responses vanish linearly: |F(jw)|/w tends to a finite limit
    w = np.array([1e-6, 1e-5])
    _, F3, Fm = ref.frequency_responses(w, P, H, G, Y)
    np.testing.assert_allclose(np.abs(Fm[0]) / w[0], np.abs(Fm[1]) / w[1], rtol=1e-8)
    np.testing.assert_allclose(np.abs(F3[0]) / w[0], np.abs(F3[1]) / w[1], rtol=1e-8)
    # for damper networks, form (B) -s Z(0)^-1 m is finite and exactly 0 at 0
    y0 = ref.relative_transfer(np.array([0.0]), P, H, G, Y)
    assert np.all(y0 == 0)


def test_transfer_forms_agree():
    P, (H, G, Y) = ref.DEFAULT_PARAMS, ref.default_networks()
    s = 1j * np.array([0.5, 7.0, 13.0, 60.0, 400.0]) + 0.1
    T = ref.transfer(s, P, H, G, Y)
    y = ref.relative_transfer(s, P, H, G, Y)
    np.testing.assert_allclose(y, T - 1.0, rtol=1e-9, atol=1e-12)
    Z = ref.dynamic_stiffness(s, P, H, G, Y)
    assert Z.shape == (5, 5, 5)
    np.testing.assert_allclose(Z, np.swapaxes(Z, -1, -2))
    # static limit: every mass follows the road
    np.testing.assert_allclose(ref.transfer(0.0, P, H, G, Y), np.ones(5), rtol=1e-12)


# --------------------------------------------------------------- (b) quarter car
def test_quarter_car_dense_quad_equals_closed_form():
    J = ref.quarter_car_indices(k=60e3, c=3000.0, V=QC_V, kappa=KAPPA, **QC)
    J1_closed = ref.quarter_car_J1(k=60e3, c=3000.0, V=QC_V, kappa=KAPPA, **QC)
    assert abs(J["J1"] / J1_closed - 1.0) < 1e-9
    assert _sig(J["J1"], 1.768245, 7)
    assert _sig(J1_closed, 1.768245, 7)
    assert _sig(J["J3"], 509.5735, 7)


@pytest.mark.parametrize("k, J1_star", [(10e3, 0.718504), (60e3, 1.759967), (120e3, 2.488969)])
def test_quarter_car_J1_optimum(k, J1_star):
    J1o = ref.quarter_car_J1_opt(k=k, V=QC_V, kappa=KAPPA, **QC)
    assert _sig(J1o, J1_star)
    c_opt = ref.quarter_car_c_opt(k=k, **QC)
    assert math.isclose(ref.quarter_car_J1(k=k, c=c_opt, V=QC_V, kappa=KAPPA, **QC), J1o, rel_tol=1e-12)
    # c* is a minimum of the closed form, and the quadrature agrees there
    for f in (0.9, 1.1):
        assert ref.quarter_car_J1(k=k, c=f * c_opt, V=QC_V, kappa=KAPPA, **QC) > J1o
    Jq = ref.quarter_car_indices(k=k, c=c_opt, V=QC_V, kappa=KAPPA, **QC)
    assert abs(Jq["J1"] / J1o - 1.0) < 1e-9


@pytest.mark.parametrize("k, J3_min", [(10e3, 427.693), (60e3, 507.985), (120e3, 686.720)])
def test_quarter_car_J3_minimum_over_c(k, J3_min):
    def J3(logc):
        return ref.quarter_car_indices(k=k, c=math.exp(logc), V=QC_V, kappa=KAPPA, **QC)["J3"]

    res = optimize.minimize_scalar(
        J3, bounds=(math.log(10.0), math.log(1e5)), method="bounded", options={"xatol": 1e-4}
    )
    assert _sig(res.fun, J3_min)


# --------------------------------------------------------------- (c) admittances
def _spring(k, s):
    return k / s


def _damper(c, s):
    return c + 0 * s


def _inerter(b, s):
    return b * s


def _par(*ys):
    return sum(ys)


def _ser(*ys):
    return 1.0 / sum(1.0 / y for y in ys)


def _composed(layout, s, k, c, b):
    K, C, B = _spring(k, s), _damper(c, s), _inerter(b, s)
    return {
        "I-1": C,
        "III-1": _par(K, C, B),
        "III-2": _ser(C, _par(K, B)),
        "III-3": _ser(K, _par(C, B)),
        "III-4": _ser(B, _par(K, C)),
        "III-5": _par(C, _ser(K, B)),
        "III-6": _par(B, _ser(K, C)),
        "III-7": _ser(K, C, B),
        "III-8": _par(K, _ser(C, B)),
    }[layout]


S_TEST = np.array([0.3 + 1.7j, 2.0 + 25.0j, -0.5 + 140.0j, 1e-3 + 1e3j, 4.0 - 9.0j])


@pytest.mark.parametrize("layout", ref.LAYOUTS)
@pytest.mark.parametrize("k, c, b", [(2e4, 1500.0, 80.0), (3e5, 40.0, 3.0), (1e3, 9e3, 500.0)])
def test_admittance_matches_composition(layout, k, c, b):
    Y = ref.admittance(layout, S_TEST, k=k, c=c, b=b)
    np.testing.assert_allclose(Y, _composed(layout, S_TEST, k, c, b), rtol=1e-12)


def test_admittance_paper_eq_A3():
    """III-2 equals the paper's Eq. A3: 1/(1/c + 1/(b s + k/s))."""
    k, c, b = 7e3, 2e3, 40.0
    s = S_TEST
    np.testing.assert_allclose(
        ref.admittance("III-2", s, k=k, c=c, b=b), (c * b * s**2 + k * c) / (b * s**2 + c * s + k), rtol=1e-13
    )


def test_admittance_requires_parameters():
    with pytest.raises(ValueError):
        ref.admittance("III-4", 1j, k=1.0, c=1.0)
    with pytest.raises(ValueError):
        ref.admittance("IV-1", 1j, k=1.0, c=1.0, b=1.0)
