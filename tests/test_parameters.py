import math

import pytest

from iwmlib.parameters import PARAMETER_DESCRIPTIONS, TABLE1_PROVENANCE, VehicleParameters
from iwmlib.road import Road


def test_defaults_are_reconstructed_table1():
    p = VehicleParameters()
    assert (p.m1, p.m2, p.m31, p.m32, p.m33) == (60, 420, 20, 30, 20)
    assert (p.k1, p.k2, p.k31, p.k32, p.k41, p.k42) == (400e3, 80e3, 5e3, 5e3, 5e6, 5e6)


def test_stated_values_of_the_paper_text():
    p = VehicleParameters()
    assert p.m2 == 420 and p.unsprung_mass == 130 and p.k2 == 80e3 and p.k41 == p.k42 == 5e6


def test_every_field_has_provenance_and_description():
    names = set(VehicleParameters().as_dict())
    assert set(TABLE1_PROVENANCE) == names == set(PARAMETER_DESCRIPTIONS)
    assert {v for v in TABLE1_PROVENANCE.values()} == {"stated", "reconstructed"}
    assert [k for k, v in TABLE1_PROVENANCE.items() if v == "stated"] == ["m2", "k2", "k41", "k42"]


@pytest.mark.parametrize("field", list(VehicleParameters().as_dict()))
@pytest.mark.parametrize("bad", [-1.0, 0.0, math.nan, math.inf, "heavy", "60", True, None])
def test_invalid_parameter_names_the_field(field, bad):
    with pytest.raises(ValueError, match=field):
        VehicleParameters(**{field: bad})


def test_overrides_and_unknown_names():
    p = VehicleParameters().with_overrides({"m2": 500})
    assert p.m2 == 500.0 and p.m1 == 60.0
    with pytest.raises(ValueError, match="unknown vehicle parameter 'mass'"):
        VehicleParameters().with_overrides({"mass": 3})


def test_road():
    road = Road.from_kmh(60, 5e-7)
    assert road.speed == pytest.approx(60 / 3.6) and road.speed_kmh == pytest.approx(60)
    assert road.h2_scale == pytest.approx(2 * math.pi * math.sqrt(5e-7 * 60 / 3.6))
    for kwargs in ({"speed": -1}, {"speed": 0}, {"kappa": math.nan}, {"kappa": -5e-7}):
        with pytest.raises(ValueError):
            Road(**kwargs)
