"""The indices against independent truths.

* the paper's benchmark (Eq. 7) to its printed precision;
* an independent implementation (tests/reference_model.py: Eq. 3 solved
  densely, hand-written admittances, H2 norms by adaptive quadrature);
* the state-space/Lyapunov route against the polynomial route;
* the 2-mass quarter-car closed forms of reference-values.md.
"""

import math

import numpy as np
import pytest
import reference_model as ref
from scipy.optimize import minimize_scalar

from iwmlib import Design, Road, VehicleParameters, absorber, evaluate, jm_grid, quarter_car_model
from iwmlib.model import iwm_model, three_mass_model
from iwmlib.networks import Inerter, Parallel, Spring
from iwmlib.realisation import state_space

PAPER_EQ7 = {"J1": 1.473, "J3": 928.5, "Jm": 2.265e-6}  # paper, printed to 4 s.f.
RECONSTRUCTED = {"J1": 1.47332, "J3": 928.537, "Jm": 2.26487e-6}  # reference-values.md


def _sig(x, digits):
    return float(f"{x:.{digits - 1}e}")


def test_jm_grid_is_the_papers():
    grid = jm_grid()
    assert len(grid) == 1571 and grid[0] == 0.0 and grid[-1] == pytest.approx(157.0)
    assert grid[-1] <= 50 * math.pi < grid[-1] + 0.1


@pytest.mark.parametrize("name", ["J1", "J3", "Jm"])
def test_benchmark_eq7_to_printed_precision(benchmark_indices, name):
    value = getattr(benchmark_indices, name)
    assert _sig(value, 4) == PAPER_EQ7[name]
    assert _sig(value, 6) == RECONSTRUCTED[name]


def test_benchmark_agrees_with_reference_implementation(benchmark_indices):
    truth = ref.indices(ref.DEFAULT_PARAMS, *ref.default_networks())
    for name in ("J1", "J3", "Jm", "Jm_H2"):
        assert getattr(benchmark_indices, name) == pytest.approx(truth[name], rel=1e-11)


DESIGNS = [
    dict(
        strut=("III-4", dict(k=3e4, c=4e3, b=200.0)),
        stator_bush=("III-2", dict(k=1e5, c=800.0, b=30.0)),
        rotor_bush=("III-5", dict(k=2e5, c=2e3, b=10.0)),
    ),
    dict(
        strut=("III-3", dict(k=5e5, c=5e3, b=50.0)),
        stator_bush=("III-7", dict(k=1e7, c=3e3, b=80.0)),
        rotor_bush=("III-6", dict(k=4e4, c=1500.0, b=5.0)),
    ),
    dict(
        strut=("III-1", dict(k=0.0, c=4500.0, b=20.0)),
        stator_bush=("III-8", dict(k=0.0, c=2e3, b=40.0)),
        rotor_bush=("I-1", dict(c=700.0)),
    ),
    dict(
        strut=("III-6", dict(k=8e4, c=6e3, b=15.0)),
        stator_bush=("III-4", dict(k=3e5, c=5e3, b=2.0)),
        rotor_bush=("III-3", dict(k=1e6, c=900.0, b=60.0)),
    ),
    dict(
        strut=("III-5", dict(k=2e4, c=3e3, b=300.0)),
        stator_bush=("III-1", dict(k=2e3, c=500.0, b=1.0)),
        rotor_bush=("III-8", dict(k=1e3, c=3e3, b=25.0)),
    ),
    dict(
        strut=("III-7", dict(k=2e5, c=2e4, b=500.0)),
        stator_bush=("III-3", dict(k=4e4, c=1e3, b=100.0)),
        rotor_bush=("III-7", dict(k=5e5, c=6e3, b=50.0)),
    ),
]


def _design(spec):
    return Design(**{slot: absorber(lay, **vals) for slot, (lay, vals) in spec.items()})


def _reference(spec, params=None, road=None):
    nets = [ref.network(lay, **vals) for lay, vals in (spec["strut"], spec["stator_bush"], spec["rotor_bush"])]
    road = road or Road()
    return ref.indices(params or ref.DEFAULT_PARAMS, *nets, V=road.speed, kappa=road.kappa)


@pytest.mark.parametrize("spec", DESIGNS)
def test_inerter_designs_agree_with_reference_implementation(spec):
    mine = evaluate(_design(spec))
    truth = _reference(spec)
    for name in ("J1", "J3", "Jm", "Jm_H2"):
        assert getattr(mine, name) == pytest.approx(truth[name], rel=1e-9), name


@pytest.mark.parametrize("spec", DESIGNS)
def test_lyapunov_route_agrees_with_polynomial_route(spec):
    a = evaluate(_design(spec), method="polynomial")
    b = evaluate(_design(spec), method="state-space")
    for name in ("J1", "J3", "Jm", "Jm_H2"):
        assert getattr(a, name) == pytest.approx(getattr(b, name), rel=1e-8), name


def test_other_vehicle_and_road():
    params = VehicleParameters(m2=350, m1=40, k1=300e3, k31=8e3)
    road = Road.from_kmh(90, 2e-6)
    spec = DESIGNS[0]
    mine = evaluate(_design(spec), iwm_model(params), road)
    truth = _reference(spec, params.as_dict(), road)
    for name in ("J1", "J3", "Jm", "Jm_H2"):
        assert getattr(mine, name) == pytest.approx(truth[name], rel=1e-9), name


def test_index_scaling_with_road():
    base = evaluate()
    faster = evaluate(road=Road.from_kmh(120, 2e-6))
    factor = math.sqrt(2 * 4)
    for name in ("J1", "J3", "Jm", "Jm_H2"):
        assert getattr(faster, name) == pytest.approx(factor * getattr(base, name), rel=1e-12)


def test_h2_norms_against_dense_frequency_integration():
    """Lyapunov Gramian vs a trapezoid over a dense grid of |G(jw)|^2.

    The grid is logarithmic, refined around every lightly damped pole (this
    design has one at 616 rad/s with damping ratio 8e-5).
    """
    ss = state_space(iwm_model(), _design(DESIGNS[1]))
    local = [abs(p.imag) + abs(p.real) * np.linspace(-60, 60, 4001) for p in ss.poles() if p.imag > 0]
    w = np.unique(np.concatenate([[0.0], np.logspace(-4, 8, 240001), *local]))
    w = w[w >= 0]
    g = ss.frequency_response(w)
    quad = np.trapezoid(np.abs(g) ** 2, w, axis=1) / math.pi
    gram = ss.h2_squared()
    for i, name in enumerate(ss.outputs):
        assert gram[name] == pytest.approx(quad[i], rel=1e-6), name


# ---------------------------------------------------------------- quarter car

MS, MU, KT, V, KAPPA = 250.0, 35.0, 150e3, 25.0, 5e-7


def _quarter_car(k):
    # any split of the 35 kg unsprung mass over m1, m31, m32, m33
    params = VehicleParameters(m1=20, m31=5, m32=5, m33=5, m2=MS, k1=KT, k2=k)
    return quarter_car_model(params)


def _qc_J1_closed_form(k, c):
    norm2 = (KT * c**2 + (MS + MU) * k**2) / (2 * c * MS**2)
    return 2 * math.pi * math.sqrt(KAPPA * V) * math.sqrt(norm2)


def test_quarter_car_closed_form_and_published_values():
    res = evaluate(Design(strut=absorber("I-1", c=3000.0)), _quarter_car(60e3), Road(V, KAPPA))
    assert res.J1 == pytest.approx(_qc_J1_closed_form(60e3, 3000.0), rel=1e-9)
    assert _sig(res.J1, 7) == 1.768245
    assert _sig(res.J3, 7) == 509.5735
    assert res.Jm is None and res.Jm_H2 is None


@pytest.mark.parametrize(
    "k, J1_star, J3_min", [(10e3, 0.718504, 427.693), (60e3, 1.759967, 507.985), (120e3, 2.488969, 686.720)]
)
def test_quarter_car_optima(k, J1_star, J3_min):
    road = Road(V, KAPPA)
    model = _quarter_car(k)
    c_star = k * math.sqrt((MS + MU) / KT)
    res = evaluate(Design(strut=absorber("I-1", c=c_star)), model, road)
    closed = 2 * math.pi * math.sqrt(KAPPA * V) * math.sqrt(k * math.sqrt(KT * (MS + MU))) / MS
    assert res.J1 == pytest.approx(closed, rel=1e-9)
    assert round(res.J1, 6) == J1_star
    j3 = minimize_scalar(
        lambda logc: evaluate(Design(strut=absorber("I-1", c=10**logc)), model, road).J3,
        bounds=(1, 6),
        method="bounded",
        options={"xatol": 1e-9},
    )
    assert _sig(j3.fun, 6) == J3_min


def test_three_mass_model_has_rigid_bushes():
    """With very stiff bushes the five-mass model tends to the three-mass one."""
    stiff = VehicleParameters(k31=1e11, k32=1e11)
    five = evaluate(model=iwm_model(stiff))
    three = evaluate(model=three_mass_model(stiff))
    assert five.J1 == pytest.approx(three.J1, rel=1e-4)
    assert five.J3 == pytest.approx(three.J3, rel=1e-4)


def test_any_tree_in_the_model_two_methods_agree():
    from iwmlib.networks import Absorber, Damper, Series

    tree = Series(Parallel(Spring("k1"), Inerter("b1")), Parallel(Damper("c1"), Series(Spring("k2"), Inerter("b2"))))
    strut = Absorber("custom", tree, {"k1": 2e5, "b1": 80.0, "c1": 4e3, "k2": 3e4, "b2": 150.0})
    two_dampers = Absorber(
        "custom", Parallel(Damper("c1"), Series(Damper("c2"), Spring("k"))), {"c1": 600.0, "c2": 900.0, "k": 2e4}
    )
    design = Design(strut=strut, rotor_bush=two_dampers)
    a = evaluate(design)
    b = evaluate(design, method="state-space")
    for name in ("J1", "J3", "Jm", "Jm_H2"):
        assert getattr(a, name) == pytest.approx(getattr(b, name), rel=1e-8), name


# ---------------------------------------------------------------- edge cases


def test_undamped_design_is_inf_with_a_warning():
    tree_only = Parallel(Spring("k"), Inerter("b"))  # a network without damper
    from iwmlib.networks import Absorber

    design = Design(strut=Absorber("custom", tree_only, {"k": 1e3, "b": 5.0}))
    for method in ("polynomial", "state-space"):
        with pytest.warns(RuntimeWarning, match="not asymptotically stable"):
            res = evaluate(design, quarter_car_model(), method=method)
        assert math.isinf(res.J1) and math.isinf(res.J3)


def test_jm_over_the_full_band_is_jm_h2_over_sqrt2():
    """The paper's sum is one-sided: over all frequencies it is Jm,H2/sqrt(2)."""
    full = evaluate(jm_omega=np.arange(0, 2e5, 0.1))
    assert full.Jm * math.sqrt(2) == pytest.approx(full.Jm_H2, rel=1e-6)


def test_one_design_only_and_valid_grid():
    with pytest.raises(ValueError, match="takes one design"):
        evaluate(Design(strut=absorber("I-1", c=np.array([1e3, 5e3]))))
    with pytest.raises(ValueError, match="non-negative"):
        evaluate(jm_omega=np.arange(-1.0, 1.0, 0.1))
    with pytest.raises(ValueError, match="uniformly spaced"):
        evaluate(jm_omega=np.array([0.0, 0.1, 0.3]))


def test_unknown_method():
    with pytest.raises(ValueError, match="unknown method"):
        evaluate(method="guess")
