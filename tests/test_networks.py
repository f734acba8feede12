import numpy as np
import pytest
import reference_model as ref

from iwmlib.networks import (
    LAYOUTS,
    PARALLEL_SPRING_LAYOUTS,
    Damper,
    Inerter,
    Parallel,
    Series,
    Spring,
    absorber,
    admittance,
    parse_absorber_spec,
    rational,
    static_stiffness,
    symbols,
)

VALUES = [dict(k=2e4, c=3e3, b=150.0), dict(k=3e6, c=40.0, b=2.5), dict(k=120.0, c=8e4, b=9e3)]
S = np.array([0.3j, 2.0 + 5j, 40j, -1.0 + 300j, 5e3j])


def _values(layout, vals):
    return {sym: vals[sym] for sym in symbols(LAYOUTS[layout])}


@pytest.mark.parametrize("layout", list(LAYOUTS))
@pytest.mark.parametrize("vals", VALUES)
def test_admittance_matches_hand_formula(layout, vals):
    mine = admittance(LAYOUTS[layout], _values(layout, vals), S)
    hand = ref.admittance(layout, S, **_values(layout, vals))
    np.testing.assert_allclose(mine, hand, rtol=1e-12)


@pytest.mark.parametrize("layout", list(LAYOUTS))
@pytest.mark.parametrize("vals", VALUES)
def test_rational_form_matches_direct_evaluation(layout, vals):
    p, q = rational(LAYOUTS[layout], _values(layout, vals))
    direct = admittance(LAYOUTS[layout], _values(layout, vals), S)
    via_poly = np.polyval(p[::-1], S) / np.polyval(q[::-1], S)
    np.testing.assert_allclose(via_poly, direct, rtol=1e-12)


def test_paper_eq_a3_layout_iii2():
    k, c, b = 2e4, 3e3, 150.0
    s = S
    eq_a3 = (c * b * s**2 + k * c) / (b * s**2 + c * s + k)
    np.testing.assert_allclose(absorber("III-2", k=k, c=c, b=b).admittance(s), eq_a3, rtol=1e-13)


@pytest.mark.parametrize("layout", list(LAYOUTS))
def test_static_stiffness_is_unchanged_with_parallel_spring_fixed_to_zero(layout):
    vals = _values(layout, VALUES[0])
    if layout in PARALLEL_SPRING_LAYOUTS:
        assert static_stiffness(LAYOUTS[layout], vals) == pytest.approx(vals["k"])
        vals["k"] = 0.0
    assert static_stiffness(LAYOUTS[layout], vals) == 0.0


def test_zero_parallel_spring_removes_the_branch():
    a = absorber("III-1", k=0.0, c=3e3, b=150.0)
    np.testing.assert_allclose(a.admittance(S), 3e3 + 150.0 * S, rtol=1e-14)
    with pytest.raises(ValueError, match="must be positive"):
        absorber("III-2", k=0.0, c=3e3, b=150.0)


def test_any_series_parallel_tree():
    tree = Series(Parallel(Spring("k1"), Inerter("b1")), Parallel(Damper("c1"), Series(Spring("k2"), Inerter("b2"))))
    vals = {"k1": 1e5, "b1": 30.0, "c1": 2e3, "k2": 4e4, "b2": 80.0}
    s = S
    y1 = vals["k1"] / s + vals["b1"] * s
    y2 = vals["c1"] + 1 / (s / vals["k2"] + 1 / (vals["b2"] * s))
    expected = 1 / (1 / y1 + 1 / y2)
    np.testing.assert_allclose(admittance(tree, vals, s), expected, rtol=1e-12)
    p, q = rational(tree, vals)
    np.testing.assert_allclose(np.polyval(p[::-1], s) / np.polyval(q[::-1], s), expected, rtol=1e-11)


def test_structural_common_factors_are_cancelled():
    # two springs in parallel: (k1 + k2)/s, not ((k1+k2) s)/s^2
    p, q = rational(Parallel(Spring("a"), Spring("b")), {"a": 1.0, "b": 2.0})
    np.testing.assert_array_equal(p, [3.0])
    np.testing.assert_array_equal(q, [0.0, 1.0])


def test_batched_values():
    c = np.array([1e3, 2e3, 5e3])
    p, q = rational(LAYOUTS["III-4"], {"k": 1e4, "c": c, "b": 50.0})
    assert p.shape[0] == q.shape[0] == 3


@pytest.mark.parametrize(
    "spec, message",
    [
        ("III-9:c=1", "unknown layout 'III-9'"),
        ("III-2:k=2e4,c=3000", "needs a value for 'b'"),
        ("I-1:c=-5", "must be positive"),
        ("I-1:c=abc", "not a number"),
        ("I-1:c=inf", "must be finite"),
        ("I-1:c=5,b=1", "has no element 'b'"),
        ("I-1:c", "NAME=VALUE"),
    ],
)
def test_bad_specs(spec, message):
    with pytest.raises(ValueError, match=message):
        parse_absorber_spec(spec)


def test_name_must_match_topology_and_keys_unique():
    from iwmlib.networks import Absorber

    with pytest.raises(ValueError, match="topology of layout III-2"):
        Absorber("III-2", LAYOUTS["III-4"], {"k": 1.0, "c": 1.0, "b": 1.0})
    with pytest.raises(ValueError, match="given twice"):
        parse_absorber_spec("III-2:k=1e4,c=3000,b=150,k=2e4")


def test_a_repeated_symbol_is_not_removable():
    tree = Parallel(Spring("k"), Series(Spring("k"), Damper("c")))
    with pytest.raises(ValueError, match="must be positive"):
        from iwmlib.networks import Absorber

        Absorber("custom", tree, {"k": 0.0, "c": 1.0})


def test_spec_round_trip():
    a = parse_absorber_spec("III-2:k=2e4,c=3000,b=150")
    assert a.values == {"k": 2e4, "c": 3000.0, "b": 150.0}
    assert parse_absorber_spec(a.spec()).values == a.values
    assert a.as_record() == {"layout": "III-2", "c": 3000.0, "k": 2e4, "b": 150.0}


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
