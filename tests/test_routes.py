"""The two evaluation routes against each other, and against exact values,
across the optimiser's bounds (issue 10: "a trustworthy second route").

Either the state-space route agrees with the polynomial route, or one of
them says it cannot vouch for its number (the state-space report is not
``reliable``, or the polynomial route flags the design ``ill_conditioned``);
a silent disagreement fails.
"""

import warnings

import numpy as np
import pytest

from iwmlib import Design, Road, VehicleParameters, absorber, evaluate, iwm_model
from iwmlib.indices import StateSpaceAccuracyWarning, state_space_report
from iwmlib.indices.batch import BatchEvaluator
from iwmlib.networks import LAYOUTS, symbols

#: Element values at the optimiser's bounds (iwmlib.optimise.Bounds defaults).
CORNERS = {"k": (1e2, 1e8), "c": (1e1, 1e6), "b": (1e-1, 1e5)}
INERTER_LAYOUTS = [name for name in LAYOUTS if name not in ("I-1", "III-1", "III-8")]
SLOTS = ("strut", "stator_bush", "rotor_bush")


def _corner_designs(count: int, seed: int):
    """``count`` designs, grouped by layouts: {layouts: (N, P) element values}."""
    rng = np.random.default_rng(seed)
    groups: dict[tuple, list] = {}
    for _ in range(count):
        layouts = tuple(rng.choice(INERTER_LAYOUTS + ["I-1"], 3))
        row = [CORNERS[sym][rng.integers(2)] for lay in layouts for sym in symbols(LAYOUTS[lay])]
        groups.setdefault(layouts, []).append(row)
    return {lay: np.array(rows) for lay, rows in groups.items()}


def _design(layouts, row) -> Design:
    values = iter(row)
    return Design(
        **{
            slot: absorber(lay, **{sym: float(next(values)) for sym in symbols(LAYOUTS[lay])})
            for slot, lay in zip(SLOTS, layouts)
        }
    )


def test_no_silent_disagreement_on_1000_bound_corner_designs():
    model, road = iwm_model(), Road()
    silent, checked, deferred = [], 0, 0
    for layouts, X in _corner_designs(1000, seed=10).items():
        ev = BatchEvaluator(model, dict(zip(SLOTS, layouts)), road)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            poly = ev(X)
        for i, row in enumerate(X):
            report = state_space_report(_design(layouts, row), model, road)
            if not report.reliable or poly.ill_conditioned[i]:
                deferred += 1
                continue
            checked += 1
            for name in ("J1", "J3", "Jm"):
                a, b = getattr(poly, name)[i], getattr(report.indices, name)
                if np.isinf(a) and np.isinf(b):
                    continue
                if not abs(b / a - 1) <= 1e-6:
                    silent.append((layouts, tuple(row), name, a, b))
    assert checked + deferred == 1000
    assert not silent, f"{len(silent)} silent disagreements, e.g. {silent[:3]}"
    assert checked > 300  # the check is not vacuous (about 40 % are checked, the rest deferred)


ISSUE_CASES = {
    # J1 231057.8 by the Lyapunov route, exact 198648.19, no warning (before)
    "wrong-J1": (("III-6", 1e2, 1e6, 1e5), ("III-2", 1e2, 1e6, 0.1), ("III-4", 1e8, 10.0, 1e5)),
    # "math domain error" (a negative squared norm, before)
    "negative-norm": (("III-3", 1e2, 10.0, 1e5), ("I-1", None, 1e6, None), ("III-4", 1e8, 1e6, 0.1)),
    # a stable design called unstable (before)
    "stiff-strut": (("I-1", None, 1e12, None), ("I-1", None, 1000.0, None), ("I-1", None, 1000.0, None)),
}


def _absorber(layout, k, c, b):
    values = {"k": k, "c": c, "b": b}
    return absorber(layout, **{sym: values[sym] for sym in symbols(LAYOUTS[layout])})


@pytest.mark.parametrize("case", ISSUE_CASES.values(), ids=ISSUE_CASES.keys())
def test_issue_cases_are_right_or_warn_and_give_the_exact_value(case):
    import exact_truth

    road = Road()
    truth = exact_truth.indices(VehicleParameters().as_dict(), *case, road.speed, road.kappa)
    design = Design(*(_absorber(*spec) for spec in case))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        other = evaluate(design, road=road, method="state-space")
    warned = any(issubclass(w.category, StateSpaceAccuracyWarning) for w in caught)
    report = state_space_report(design, iwm_model(), road)
    assert warned == (not report.reliable)
    for name in ("J1", "J3", "Jm"):
        assert getattr(other, name) == pytest.approx(truth[name], rel=1e-9), name


def test_polynomial_route_flags_the_coefficient_sensitive_corner():
    """J1 of this design depends on the last bits of its float coefficients
    (a mode at 12.5 rad/s damped at a ratio of 6e-13): 1.9e-4 off exact; it
    must be flagged, with a warning."""
    design = Design(
        _absorber("III-4", 1e8, 10.0, 0.1), _absorber("III-3", 1e2, 1e6, 1e5), _absorber("III-4", 1e8, 10.0, 1e5)
    )
    ev = BatchEvaluator(layouts={slot: design[slot].name for slot in SLOTS})
    values = {slot: design[slot].values for slot in SLOTS}
    with pytest.warns(RuntimeWarning, match="lightly damped"):
        res = ev(values)
    assert res.ill_conditioned[0]
