"""Positive-real biquadratic admittances: the PR test, the layouts as biquadratics, evaluation, the CLI,
the optimiser's parametrisation, the realisation as springs, dampers and inerters (the passive_bound study:
tests/studies/test_passive_bound.py)."""

import numpy as np
import pytest

from iwmlib import Design, evaluate, iwm_model
from iwmlib.cli import main
from iwmlib.indices import BatchEvaluator
from iwmlib.networks import (
    BIQUADRATIC,
    Absorber,
    Biquadratic,
    Parallel,
    Spring,
    absorber,
    biquadratic_absorber,
    is_positive_real_biquadratic,
    layout_biquadratic,
    parse_absorber_spec,
    symbols,
)
from iwmlib.networks import (
    LAYOUTS as ALL_LAYOUTS,
)
from iwmlib.optimise import (
    BIQUADRATIC_BOUNDS,
    BIQUADRATIC_VARIABLES,
    Problem,
    biquadratic_at_bounds,
    biquadratic_start_point,
    biquadratic_values,
    design_from_record,
)
from iwmlib.synthesis import REALISATION_RTOL, nearest_layout, realise

S = 1j * np.logspace(-2, 4, 200)
RNG_SEED = 20240808


def random_values(name, rng, size=None):
    return {sym: 10.0 ** rng.uniform(-1.0, 5.0, size) for sym in symbols(ALL_LAYOUTS[name])}


# --------------------------------------------------------------------------
# the positive-real test and the layouts


@pytest.mark.parametrize("name", list(ALL_LAYOUTS))
def test_every_layout_is_a_positive_real_biquadratic(name):
    rng = np.random.default_rng(RNG_SEED)
    batch = absorber(name, **random_values(name, rng, 500))
    num, den = layout_biquadratic(batch)
    assert num.shape == den.shape == (500, 3)
    assert np.all(is_positive_real_biquadratic(num, den))


@pytest.mark.parametrize(
    "num, den",
    [
        ([1, 0, 1], [1, 0, 4]),  # lossless, but poles and zeros do not interlace
        ([1, 0, 0], [0, 0, 1]),  # Y = s^2: grows faster than an inerter
        ([0, 0, 1], [1, 0, 0]),  # Y = 1/s^2: a double pole at 0
        ([1, 0, 4], [1, 1, 1]),  # zeros on the imaginary axis at 2 rad/s, Re Y < 0 near them
        ([-1, 1, 1], [1, 1, 1]),
        ([1, 1, 1], [1, -1, 1]),
        ([0, 0, 0], [1, 1, 1]),
        ([1, 1, 1], [0, 0, 0]),
        ([1, np.nan, 1], [1, 1, 1]),
        ([1, 1, np.inf], [1, 1, 1]),
    ],
)
def test_non_positive_real_biquadratics_are_refused(num, den):
    assert not is_positive_real_biquadratic(num, den)
    with pytest.raises(ValueError, match="biquadratic"):
        biquadratic_absorber(num, den)


def test_pr_test_against_the_real_part_on_the_imaginary_axis():
    rng = np.random.default_rng(RNG_SEED)
    num, den = 10.0 ** rng.uniform(-2, 2, (2000, 3)), 10.0 ** rng.uniform(-2, 2, (2000, 3))
    s = 1j * np.logspace(-4, 4, 4001)[:, None]
    values = (num[:, 0] * s**2 + num[:, 1] * s + num[:, 2]) / (den[:, 0] * s**2 + den[:, 1] * s + den[:, 2])
    scale = np.abs(values).max(axis=0)
    negative = (values.real < -1e-6 * scale).any(axis=0)
    verdict = is_positive_real_biquadratic(num, den)
    assert not np.any(verdict[negative])
    clearly = (values.real > 1e-3 * scale).all(axis=0)
    assert np.all(verdict[clearly])
    assert 0 < verdict.sum() < len(verdict)


def test_layout_conversion_is_exact():
    k, c, b = 2.0e4, 3.0e3, 150.0
    expected = {
        "I-1": ([0, c, 0], [0, 1, 0]),
        "III-1": ([b, c, k], [0, 1, 0]),
        "III-2": ([b, 0, k], [b / c, 1, k / c]),
        "III-3": ([0, k * b / c, k], [b / c, 1, k / c]),
        "III-4": ([b, b * k / c, 0], [b / c, 1, k / c]),
        "III-5": ([c, k, c * k / b], [1, 0, k / b]),  # d1 = 0: scaled by d2 = b
        "III-6": ([b, b * k / c, k], [0, 1, k / c]),
        "III-7": ([0, c, 0], [c / k, 1, c / b]),
        "III-8": ([b, k * b / c, k], [b / c, 1, 0]),
    }
    for name, (num, den) in expected.items():
        values = {"k": k, "c": c, "b": b}
        ab = absorber(name, **{sym: values[sym] for sym in symbols(ALL_LAYOUTS[name])})
        got_num, got_den = layout_biquadratic(ab)
        np.testing.assert_allclose(got_num, num, rtol=1e-14, atol=0, err_msg=name)
        np.testing.assert_allclose(got_den, den, rtol=1e-14, atol=0, err_msg=name)
        bq = biquadratic_absorber(got_num, got_den)
        np.testing.assert_allclose(bq.admittance(S), ab.admittance(S), rtol=1e-13)


# --------------------------------------------------------------------------
# the biquadratic absorber everywhere an absorber goes


@pytest.mark.parametrize("name", [n for n in ALL_LAYOUTS])
@pytest.mark.parametrize("slot", ["strut", "rotor_bush"])
def test_biquadratic_evaluates_as_its_layout(name, slot):
    rng = np.random.default_rng(RNG_SEED)
    values = {sym: 10.0 ** rng.uniform(1, 4) for sym in symbols(ALL_LAYOUTS[name])}
    ab = absorber(name, **values)
    model = iwm_model()
    as_layout = evaluate(Design().replace(**{slot: ab}), model)
    design = Design().replace(**{slot: biquadratic_absorber(*layout_biquadratic(ab))})
    for method, rtol in (("polynomial", 1e-12), ("state-space", 1e-8)):
        got = evaluate(design, model, method=method)
        for index in ("J1", "J3", "Jm", "Jm_H2"):
            assert getattr(got, index) == pytest.approx(getattr(as_layout, index), rel=rtol), (method, index)


def test_batch_evaluator_takes_a_biquadratic_tree():
    rng = np.random.default_rng(RNG_SEED)
    batch = absorber("III-4", **random_values("III-4", rng, 40))
    num, den = layout_biquadratic(batch)
    by_layout = BatchEvaluator(layouts={"strut": "III-4"})(
        np.column_stack([batch.values[sym] for sym in symbols(ALL_LAYOUTS["III-4"])])
    )
    evaluator = BatchEvaluator(layouts={"strut": Biquadratic()})
    assert evaluator.parameter_names == tuple(f"strut.{s}" for s in ("a2", "a1", "a0", "d2", "d1", "d0"))
    by_biquadratic = evaluator(np.column_stack([num, den]))
    for index in ("J1", "J3", "Jm"):
        np.testing.assert_allclose(getattr(by_biquadratic, index), getattr(by_layout, index), rtol=1e-11)


def test_a_batch_shares_its_zero_coefficients():
    with pytest.raises(ValueError, match="0 for some designs of a batch"):
        BatchEvaluator(layouts={"strut": Biquadratic()})(np.array([[1, 1, 1, 1, 1, 1], [0, 1, 1, 1, 1, 1.0]]))


def test_record_and_spec_round_trip():
    ab = biquadratic_absorber([626.6, 12.83, 0.0], [0.1111, 1.0, 0.02047])
    design = Design(strut=ab)
    record = design.as_record()
    assert record["strut"] == {"layout": BIQUADRATIC, "num": [626.6, 12.83, 0.0], "den": [0.1111, 1.0, 0.02047]}
    assert design_from_record(record).as_record() == record
    assert parse_absorber_spec(ab.spec()).as_record() == ab.as_record()
    assert Design(strut=ab.spec())["strut"].as_record() == ab.as_record()
    with pytest.raises(ValueError, match="exactly 'num' and 'den'"):
        design_from_record({**record, "strut": {"layout": BIQUADRATIC, "num": [1, 1, 1]}})


def test_a_biquadratic_is_the_whole_network():
    with pytest.raises(TypeError, match="whole network"):
        Absorber("custom", Parallel(Spring("k"), Biquadratic()), {"k": 1.0})


def test_cli_accepts_and_refuses_biquadratics(capsys):
    spec = "biquadratic:" + "num=626.6/12.83/0,den=0.1111/1/0.02047"
    assert main(["indices", "--strut", spec, "--json"]) == 0
    out, _ = capsys.readouterr()
    layout = main(["indices", "--strut", "III-4:b=626.6,k=115.4,c=5640", "--json"])
    assert layout == 0
    assert '"J1"' in out
    for bad, message in (
        ("biquadratic:num=1/0/1,den=1/0/4", "not positive real"),
        ("biquadratic:num=0/0/0,den=1/1/1", "numerator"),
        ("biquadratic:num=1/1/1,den=0/0/0", "denominator"),
        ("biquadratic:num=-1/1/1,den=1/1/1", "non-negative"),
        ("biquadratic:num=1/nan/1,den=1/1/1", "finite"),
        ("biquadratic:num=1/1,den=1/1/1", "three coefficients"),
        ("biquadratic:num=1/1/1", "needs den"),
    ):
        capsys.readouterr()
        assert main(["indices", "--rotor-bush", bad]) == 2, bad
        out, err = capsys.readouterr()
        assert out == "" and err.count("\n") == 1 and message in err and err.startswith("iwm: error:"), err


# --------------------------------------------------------------------------
# the optimiser's parametrisation


def test_search_space_is_positive_real_by_construction():
    rng = np.random.default_rng(RNG_SEED)
    lows = np.log10([BIQUADRATIC_BOUNDS[v][0] for v in BIQUADRATIC_VARIABLES])
    highs = np.log10([BIQUADRATIC_BOUNDS[v][1] for v in BIQUADRATIC_VARIABLES])
    points = 10.0 ** rng.uniform(lows, highs, (20000, 5))
    c = biquadratic_values(dict(zip(BIQUADRATIC_VARIABLES, points.T)))
    num = np.column_stack([c["a2"], c["a1"], c["a0"]])
    den = np.column_stack([c["d2"], c["d1"], c["d0"]])
    assert np.all(den[:, 1] == 1.0) and np.all(is_positive_real_biquadratic(num, den))


def test_problem_with_a_biquadratic_location():
    problem = Problem("J1", {"strut": BIQUADRATIC})
    assert problem.variables == tuple(f"strut.{v}" for v in BIQUADRATIC_VARIABLES)
    assert problem.log_bounds().shape == (5, 2)
    assert problem.as_dict()["biquadratic"]["bounds"]["e"] == list(BIQUADRATIC_BOUNDS["e"])
    assert "biquadratic" not in Problem("J1", {"strut": "III-4"}).as_dict()  # the layouts' cache keys are unchanged
    with pytest.raises(ValueError, match="unknown layout"):
        Problem("J1", {"strut": "III-9"})


def test_start_point_reproduces_an_interior_biquadratic():
    ab = biquadratic_absorber([300.0, 3000.0, 50.0], [0.1, 1.0, 10.0])
    point = biquadratic_start_point(ab, "strut")
    got = biquadratic_values({v: point[f"strut.{v}"] for v in BIQUADRATIC_VARIABLES})
    np.testing.assert_allclose([got[s] for s in ("a2", "a1", "a0", "d2", "d1", "d0")], [300, 3000, 50, 0.1, 1, 10])
    assert biquadratic_start_point(absorber("III-5", k=1e4, c=1e3, b=10.0), "strut") == {}  # d1 = 0


def test_quantities_at_bounds_go_to_zero():
    low = {v: BIQUADRATIC_BOUNDS[v][0] for v in BIQUADRATIC_VARIABLES}
    c = biquadratic_values({**low, "a0": 1e5, "d2": 1e-3, "d0": 50.0})
    num, den, zeroed = biquadratic_at_bounds([c["a2"], c["a1"], c["a0"]], [c["d2"], c["d1"], c["d0"]])
    assert zeroed == ["a2", "e"] and num == [0.0, pytest.approx(1e5 * 1e-3), 1e5] and den == [1e-3, 1.0, 50.0]


# --------------------------------------------------------------------------
# realisation


@pytest.mark.parametrize("name", list(ALL_LAYOUTS))
def test_layouts_are_realised_as_themselves(name):
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(10):
        ab = absorber(name, **random_values(name, rng))
        r = realise(*layout_biquadratic(ab))
        assert r.element_count == len(symbols(ALL_LAYOUTS[name])) and r.method == "series-parallel"
        np.testing.assert_allclose(r.admittance(S), ab.admittance(S), rtol=1e-10)


@pytest.mark.parametrize("name", [n for n in ALL_LAYOUTS if n != "III-5"])
def test_nearest_layout_finds_the_layout(name):
    rng = np.random.default_rng(RNG_SEED)
    values = {sym: 10.0 ** rng.uniform(0, 4) for sym in symbols(ALL_LAYOUTS[name])}
    near = nearest_layout(*layout_biquadratic(absorber(name, **values)))
    assert near["layout"] == name and near["max_rel_diff"] < 1e-12
    assert near["values"] == pytest.approx(values, rel=1e-12)


def test_general_biquadratics_are_realised():
    rng = np.random.default_rng(RNG_SEED)
    counts = []
    for _ in range(60):
        a2, a0, d2, d0 = 10.0 ** rng.uniform(-2, 3, 4)
        for e in (0.0, 10.0 ** rng.uniform(-2, 2)):
            num = [a2, (np.sqrt(a2 * d0) - np.sqrt(a0 * d2)) ** 2 + e, a0]
            den = [d2, 1.0, d0]
            r = realise(num, den)
            assert r.max_rel_error <= REALISATION_RTOL
            assert len(set(symbols(r.tree))) == r.element_count == sum(r.counts.values()) <= 9
            s = 1j * np.logspace(-3, 5, 300)
            np.testing.assert_allclose(r.admittance(s), np.polyval(num, s) / np.polyval(den, s), rtol=1e-9)
            counts.append(r.element_count)
    assert 8 in counts and 9 in counts  # Bott-Duffin: eight for a minimum function, nine with a damper
