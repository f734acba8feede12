"""The fast batch path against the single-design paths and the reference."""

import warnings

import numpy as np
import pytest
import reference_model as ref

from iwmlib import Design, Road, absorber, evaluate, quarter_car_model
from iwmlib.indices.batch import BatchEvaluator, routh_stable
from iwmlib.networks import LAYOUTS

INERTER_LAYOUTS = [name for name in LAYOUTS if name != "I-1"]
BOUNDS = {"k": (2.0, 7.0), "c": (1.5, 5.0), "b": (-1.0, 4.0)}  # log10 ranges


def _random(ev, n, rng):
    cols = []
    for name in ev.parameter_names:
        lo, hi = BOUNDS[name[-1]]
        cols.append(10 ** rng.uniform(lo, hi, n))
    return np.column_stack(cols)


def _design_of(ev, row):
    by_slot = {}
    for value, name in zip(row, ev.parameter_names):
        slot, sym = name.split(".")
        by_slot.setdefault(slot, {})[sym] = float(value)
    return Design(**{slot: absorber(ev.layout_names[slot], **vals) for slot, vals in by_slot.items()})


def test_benchmark_through_the_batch():
    ev = BatchEvaluator(layouts={"strut": "I-1", "stator_bush": "I-1", "rotor_bush": "I-1"}, with_jm_h2=True)
    res = ev(np.array([[5000.0, 1000.0, 1000.0]]))
    truth = ref.indices(ref.DEFAULT_PARAMS, *ref.default_networks())
    assert res.J1[0] == pytest.approx(truth["J1"], rel=1e-12)
    assert res.J3[0] == pytest.approx(truth["J3"], rel=1e-12)
    assert res.Jm[0] == pytest.approx(truth["Jm"], rel=1e-12)
    assert res.Jm_H2[0] == pytest.approx(truth["Jm_H2"], rel=1e-11)


@pytest.mark.parametrize("seed", range(4))
def test_random_inerter_designs_against_reference(seed):
    rng = np.random.default_rng(seed)
    layouts = dict(zip(("strut", "stator_bush", "rotor_bush"), rng.choice(INERTER_LAYOUTS, 3)))
    ev = BatchEvaluator(layouts=layouts, with_jm_h2=True)
    X = _random(ev, 3, rng)
    res = ev(X)
    for i, row in enumerate(X):
        d = _design_of(ev, row)
        nets = [ref.network(d[s].name, **d[s].values) for s in ("strut", "stator_bush", "rotor_bush")]
        truth = ref.indices(ref.DEFAULT_PARAMS, *nets)
        for name in ("J1", "J3", "Jm", "Jm_H2"):
            assert getattr(res, name)[i] == pytest.approx(truth[name], rel=1e-8), (layouts, name)


@pytest.mark.parametrize("seed", range(6))
def test_random_designs_batch_vs_state_space(seed):
    rng = np.random.default_rng(100 + seed)
    layouts = dict(zip(("strut", "stator_bush", "rotor_bush"), rng.choice(list(LAYOUTS), 3)))
    ev = BatchEvaluator(layouts=layouts)
    X = _random(ev, 25, rng)
    res = ev(X)
    for i in range(0, 25, 5):
        ss = evaluate(_design_of(ev, X[i]), method="state-space")
        # both exact; the Lyapunov route loses digits on stiff designs
        for name in ("J1", "J3", "Jm"):
            assert getattr(res, name)[i] == pytest.approx(getattr(ss, name), rel=1e-6), (layouts, name)


OPTIMISER_BOUNDS = {"k": (2.0, 8.0), "c": (1.0, 6.0), "b": (-1.0, 5.0)}  # log10, iwmlib.optimise defaults


@pytest.mark.parametrize("seed", range(3))
def test_corner_designs_float_solve_matches_exact_solve(seed):
    """Within the optimiser's bounds, corners included, the float H2 solve
    (with refinement, and the exact fallback for the ill-conditioned) equals
    an exact rational solve of the same system, and stable designs are
    never reported unstable."""
    from iwmlib.indices.rational import h2_squared_exact, is_hurwitz

    rng = np.random.default_rng(seed)
    layouts = dict(zip(("strut", "stator_bush", "rotor_bush"), rng.choice(list(LAYOUTS), 3)))
    ev = BatchEvaluator(layouts=layouts)
    u = rng.uniform(0, 1, (60, len(ev.parameter_names)))
    u = np.where(rng.uniform(0, 1, u.shape) < 0.4, np.round(u), u)  # corners
    cols = []
    for i, name in enumerate(ev.parameter_names):
        lo, hi = OPTIMISER_BOUNDS[name[-1]]
        fixed_zero = name.endswith(".k") and layouts[name.split(".")[0]] in ("III-1", "III-8")
        cols.append(np.zeros(len(u)) if fixed_zero else 10 ** (lo + u[:, i] * (hi - lo)))
    X = np.column_stack(cols)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        res = ev(X)
    polys = ev.polynomials(X)
    den = polys["den"]
    n = den.shape[1] - 1
    for r in range(len(X)):
        if not is_hurwitz(den[r]):
            assert np.isinf(res.J1[r])
            continue
        nums = [polys[name][r, :n] for name in ("acceleration", "tyre_force")]
        exact = Road().h2_scale * np.sqrt(h2_squared_exact(nums, den[r]))
        assert res.J1[r] == pytest.approx(exact[0], rel=1e-8)
        assert res.J3[r] == pytest.approx(exact[1], rel=1e-8)


def test_values_for_a_slot_that_is_not_variable_are_refused():
    ev = BatchEvaluator(layouts={"strut": "III-4"})
    with pytest.raises(ValueError, match="'stator_bush', which is not a variable location"):
        ev({"strut": {"b": 1.0, "k": 1e4, "c": 1e3}, "stator_bush": {"c": 1.0}})
    with pytest.raises(ValueError, match="scalar or a 1-D array"):
        ev({"strut": {"b": np.ones((2, 2)), "k": 1e4, "c": 1e3}})
    with pytest.raises(ValueError, match="different lengths"):
        ev({"strut": {"b": np.ones(2), "k": np.ones(3), "c": 1e3}})


def test_mapping_input_fixed_slots_and_chunks():
    ev = BatchEvaluator(layouts={"strut": "III-4"})
    assert ev.parameter_names == ("strut.b", "strut.k", "strut.c")
    rng = np.random.default_rng(7)
    X = _random(ev, 2500, rng)  # more than one chunk
    a = ev(X)
    b = ev({"strut": {"b": X[:, 0], "k": X[:, 1], "c": X[:, 2]}})
    np.testing.assert_array_equal(a.J1, b.J1)
    one = evaluate(Design(strut=absorber("III-4", b=X[2100, 0], k=X[2100, 1], c=X[2100, 2])))
    assert a.J1[2100] == pytest.approx(one.J1, rel=1e-12)
    assert a.Jm[2100] == pytest.approx(one.Jm, rel=1e-12)


def test_scalar_broadcast_in_mapping():
    ev = BatchEvaluator(layouts={"strut": "III-2"})
    res = ev({"strut": {"k": 2e4, "c": np.array([1e3, 2e3, 3e3]), "b": 150.0}})
    assert res.J1.shape == (3,)


def test_quarter_car_batch_has_no_jm():
    ev = BatchEvaluator(quarter_car_model(), layouts={"strut": "I-1"})
    res = ev(np.array([[1000.0], [5000.0]]))
    assert res.Jm is None and np.all(np.isfinite(res.J1))
    with pytest.raises(ValueError, match="no absorber slot 'stator_bush'"):
        BatchEvaluator(quarter_car_model(), layouts={"stator_bush": "I-1"})


@pytest.mark.parametrize(
    "kwargs, values, message",
    [
        ({"layouts": {"strut": "III-9"}}, None, "unknown layout"),
        ({"layouts": {"wing": "I-1"}}, None, "unknown absorber location"),
        ({"layouts": {"strut": "I-1"}}, np.array([[-1.0]]), "must be positive"),
        ({"layouts": {"strut": "I-1"}}, np.array([[np.nan]]), "must be finite"),
        ({"layouts": {"strut": "I-1"}}, np.ones((2, 3)), "expected an array of shape"),
        ({"layouts": {"strut": "III-2"}}, {"strut": {"k": 1.0, "c": 1.0}}, "needs a value for 'b'"),
    ],
)
def test_bad_input(kwargs, values, message):
    with pytest.raises(ValueError, match=message):
        BatchEvaluator(**kwargs)(values)


def test_exact_routh_test():
    from iwmlib.indices.rational import is_hurwitz

    assert is_hurwitz(np.poly([-1e-9 + 0.03j, -1e-9 - 0.03j, -2.0, -5e4])[::-1].real)
    assert not is_hurwitz([1.0, 0.0, 1.0])  # s^2 + 1
    assert not is_hurwitz(np.poly([1e-12 + 3j, 1e-12 - 3j, -1.0])[::-1].real)


def test_routh_test():
    # (s+1)(s+2)(s^2+s+5) stable; s^2 - s + 1 unstable; s^2 + 1 marginal
    stable = np.polymul(np.polymul([1, 1], [1, 2]), [1, 1, 5])[::-1]
    assert routh_stable(stable[None, :])[0]
    assert not routh_stable(np.array([[1.0, -1.0, 1.0]]))[0]
    assert not routh_stable(np.array([[1.0, 0.0, 1.0]]))[0]
    roots = np.array([-1e-3 + 600j, -1e-3 - 600j, -5.0, -2e3])
    assert routh_stable(np.poly(roots).real[::-1][None, :])[0]


def test_reject_fallback_matches_exact_where_certified():
    """fallback="reject" (the search loop's mode) gives the same numbers as
    the default wherever the float route certifies a design, and inf, marked
    uncertified, where the default needs the exact fallback."""
    rng = np.random.default_rng(3)
    layouts = {"strut": "III-7", "stator_bush": "III-5", "rotor_bush": "III-5"}
    ev = BatchEvaluator(layouts=layouts)
    fast = BatchEvaluator(layouts=layouts, fallback="reject")
    u = np.round(rng.uniform(0, 1, (200, len(ev.parameter_names))))  # corners
    cols = []
    for i, name in enumerate(ev.parameter_names):
        lo, hi = OPTIMISER_BOUNDS[name[-1]]
        cols.append(10 ** (lo + u[:, i] * (hi - lo)))
    X = np.column_stack(cols)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        exact = ev(X)
        res = fast(X)
    assert exact.uncertified is None and res.uncertified is not None
    ok = ~res.uncertified
    for name in ("J1", "J3", "Jm"):
        np.testing.assert_array_equal(getattr(res, name)[ok], getattr(exact, name)[ok])
        assert np.all(np.isinf(getattr(res, name)[res.uncertified]))
    with pytest.raises(ValueError, match="unknown fallback"):
        BatchEvaluator(layouts=layouts, fallback="maybe")


@pytest.mark.parametrize(
    ("layouts", "extra"),
    [
        ({"strut": "III-7", "stator_bush": "III-5", "rotor_bush": "III-5"}, {}),
        ({"strut": "III-1", "rotor_bush": "III-8"}, {"with_ride": True}),  # springs in parallel: removable
        ({"stator_bush": "I-1"}, {"with_jm_h2": True}),
        ({"strut": "III-4", "stator_bush": "III-2"}, {"with_ride": True, "with_jm_h2": True}),
        ({"strut": "III-4*", "rotor_bush": "III-6*"}, {}),  # non-ideal inerters
    ],
)
def test_search_path_of_reject_gives_the_general_paths_bits(layouts, extra):
    """An array given to a "reject" evaluator takes its own short path (BatchEvaluator._rejecting_chunk);
    a mapping of the same values takes the general one. Every index, flag and design agree to the bit
    (without the ride indices the short path is one compiled call, kernels.search_indices):
    random and corner designs, removed parallel springs (0) in some rows or in all of them, one row,
    with and without Jm_H2 and the ride indices."""
    rng = np.random.default_rng(11)
    fast = BatchEvaluator(layouts=layouts, fallback="reject", **extra)
    r = rng.random((300, len(fast.parameter_names)))
    u = np.where(rng.random(r.shape) < 0.3, np.round(r), r)  # about a third of the values at a bound
    cols = []
    for i, name in enumerate(fast.parameter_names):
        lo, hi = OPTIMISER_BOUNDS[name.split(".")[1][0]]  # kp, cp: within the ranges of k and c
        cols.append(10 ** (lo + u[:, i] * (hi - lo)))
    X = np.column_stack(cols)
    removable = [i for i, name in enumerate(fast.parameter_names) if fast._removable_columns[i]]
    batches = [X, X[:1], X[7:25]]
    if removable:
        some, every = X.copy(), X[:40].copy()
        some[::3, removable[0]] = 0.0
        every[:, removable] = 0.0
        batches += [some, every]
    for batch in batches:
        mapping = {slot: {sym: batch[:, col] for sym, col in cols} for slot, cols in fast._columns_by_slot.items()}
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            short, general = fast(batch), fast(mapping)
        for name in ("J1", "J3", "Jm", "Jm_H2", "J1_Wk", "J2", "uncertified", "ill_conditioned", "error_bound"):
            a, b = getattr(short, name), getattr(general, name)
            assert (a is None) == (b is None), name
            if a is not None:
                assert a.dtype == b.dtype and np.array_equal(a, b, equal_nan=True), name
    assert len(fast._plans) == (2 if removable else 1)  # the arrays took the short path, once per zero pattern
    # without the ride indices, the short path's compiled evaluation (kernels.search_indices) gave those bits
    assert all((plan[3] is None) == bool(extra.get("with_ride")) for plan in fast._plans.values())


@pytest.mark.parametrize("layouts", [{"strut": "III-1", "rotor_bush": "III-8"}, {"strut": "biquadratic"}])
def test_admissible_pattern_is_admissible_and_one_zero_pattern(layouts):
    """The search's check of a batch (one compiled pass for element trees) against admissible() and the
    zero entries compared by numpy: NaN, inf, zeros in removable and other columns, values out of range."""
    rng = np.random.default_rng(5)
    ev = BatchEvaluator(layouts=layouts, fallback="reject")
    width = len(ev.parameter_names)
    for rows in (1, 3, 20):
        for _ in range(60):
            values = 10 ** rng.uniform(-8, 12, (rows, width))
            for bad in (0.0, np.nan, np.inf, -1.0):
                values[rng.random(values.shape) < 0.05] = bad
            if rng.random() < 0.3:
                values[:] = values[0]  # every row alike: one zero pattern
            ok, one = ev.admissible_pattern(values)
            zeros = values == 0.0
            assert np.array_equal(ok, ev.admissible(values))
            assert one == bool((zeros == zeros[0]).all())
