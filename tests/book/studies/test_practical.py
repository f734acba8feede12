"""iwmlib.book.studies.practical: the buildable-absorbers chapter's tables and road events."""

import pytest

from iwmlib.book.studies.practical import inertances, road_events


def test_inertances_of_the_locations_with_an_inerter():
    record = {
        "strut": {"layout": "III-4", "k": 1.0, "c": 2.0, "b": 300.0},
        "stator_bush": {"layout": "I-1", "c": 1000.0},
        "rotor_bush": {"layout": "III-2", "c": 10.0, "b": 25.0},
    }
    assert inertances(record) == {"strut": 300.0, "rotor_bush": 25.0}


def test_the_bump_and_the_step_have_their_sizes():
    speed = 60 / 3.6
    events = road_events(0.05, 0.5, 0.05, speed)
    assert set(events) == {"bump", "step"}
    bump, step = events["bump"][1], events["step"][1]
    assert bump.displacement.max() == pytest.approx(0.05, rel=1e-3)
    assert bump.displacement[-1] == pytest.approx(0.0, abs=1e-9)  # over the bump and back down
    assert abs(step.displacement[-1]) == pytest.approx(0.05, rel=1e-9)
