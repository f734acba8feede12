"""iwmlib.networks.specs: spec strings read and written back."""

import pytest

from iwmlib.networks import (
    parse_absorber_spec,
)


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
