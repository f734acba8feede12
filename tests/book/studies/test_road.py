"""iwmlib.book.studies.road: the designs of chapter 8, checked, and its tables."""

import pytest

import iwmlib as iwm
from iwmlib.book.studies import road as page
from iwmlib.quantities import OUTPUTS
from iwmlib.road import random_road
from iwmlib.simulate import simulate


def test_the_designs_are_checked():
    chosen = page.chosen_designs({"inerter strut": {"strut": "III-4:k=2.7e4,c=2300,b=226"}})
    assert list(chosen) == ["default dampers", "inerter strut"]
    assert chosen["inerter strut"]["strut"].name == "III-4" and chosen["inerter strut"]["rotor_bush"].name == "I-1"
    with pytest.raises(ValueError, match="unknown absorber location 'wheel'"):
        page.chosen_designs({"x": {"wheel": "I-1:c=100"}})
    with pytest.raises(ValueError, match="designs must be a dict"):
        page.chosen_designs(["I-1"])
    with pytest.raises(ValueError, match="output must be one of"):
        page.chosen_designs({}, "speed")


def test_the_rms_table_against_the_indices():
    model, road = iwm.iwm_model(), iwm.Road.from_kmh(60.0, 5e-7)
    designs = {"default dampers": iwm.Design()}
    profile = random_road(road, duration=8.0, fs=2000.0, seed=3)
    responses = {label: simulate(d, model, profile) for label, d in designs.items()}
    rows = page.rms_table(designs, responses, model, road, 8.0, skip=1.0).rows
    names = [OUTPUTS[key].label for key in ("acceleration", "tyre_force", "deflection", "gap")]
    assert [row[1].split(" [")[0] for row in rows] == names
    index = iwm.evaluate(iwm.Design(), model, road)
    assert rows[0][2] == page.fmt(index.J1)  # the exact index, shown as the book shows numbers
    assert page.designs_table(designs, model, road).rows[0][1] == "H: I-1, G: I-1, Y: I-1"
