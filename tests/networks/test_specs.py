"""iwmlib.networks.specs: spec strings read and written back."""

import numpy as np
import pytest

from iwmlib.networks import (
    LAYOUTS,
    parse_absorber_spec,
    symbols,
)

VALUES = [dict(k=2e4, c=3e3, b=150.0), dict(k=3e6, c=40.0, b=2.5), dict(k=120.0, c=8e4, b=9e3)]
S = np.array([0.3j, 2.0 + 5j, 40j, -1.0 + 300j, 5e3j])


def _values(layout, vals):
    return {sym: vals[sym] for sym in symbols(LAYOUTS[layout])}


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


def test_spec_round_trip():
    a = parse_absorber_spec("III-2:k=2e4,c=3000,b=150")
    assert a.values == {"k": 2e4, "c": 3000.0, "b": 150.0}
    assert parse_absorber_spec(a.spec()).values == a.values
    assert a.as_record() == {"layout": "III-2", "c": 3000.0, "k": 2e4, "b": 150.0}
