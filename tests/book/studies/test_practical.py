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


def test_static_tyre_load_and_the_transient_glues():
    from iwmlib.book.studies.practical import static_tyre_load, transient_glues
    from iwmlib.parameters import VehicleParameters

    v = VehicleParameters()
    assert static_tyre_load(v) == pytest.approx((v.m2 + v.m1 + v.m31 + v.m32 + v.m33) * 9.81, rel=1e-15)
    peaks = {"bump": {"default": {"gap": 1e-5}, "J1_all": {"gap": 2e-5}}}
    glued = {g.name: g for g in transient_glues(peaks, v, -0.05)}
    assert glued["peak_bump_default_gap"].kind == "fixed" and glued["peak_bump_J1_all_gap"].kind == "design"
    assert glued["step_tyre"].value == pytest.approx(v.k1 * 0.05 / 1e3) and glued["static_load"].unit == "kN"


def test_the_glues_of_the_caps_and_of_the_nonideal_records():
    from iwmlib.book.studies.practical import cap_glues, inertance_glues, nonideal_glues
    from iwmlib.studies.practical import HEADLINES, PARASITICS

    def capped(headline, cap, jm, feasible=True):
        return {
            "kind": "capped",
            "headline": headline,
            "b_max": cap,
            "feasible": feasible,
            "objective": "Jm",
            "Jm": jm,
            "improvement": {"Jm": jm - 100.0},
            "case": f"G=III-{int(jm)}",
        }

    records = [capped("Jm_bushes", 10.0, 60.0), capped("Jm_bushes", 10.0, 50.0), capped("Jm_bushes", 10.0, 40.0, False)]
    optima = {h: {"improvement": {HEADLINES[h][0]: -float(i)}} for i, h in enumerate(HEADLINES)}
    glued = {g.name: g.value for g in cap_glues(records, optima)}
    assert glued["Jm_bushes_cap_10"] == -50.0 and glued["Jm_bushes_cap_10_layouts"] == "G=III-50"  # best feasible
    assert glued["J1_all_uncapped"] == -float(list(HEADLINES).index("J1_all"))
    nonideal = {
        "kind": "nonideal evaluated",
        "headline": "Jm_bushes",
        "b_max": None,
        "objective": "Jm",
        "improvement": {"Jm": -12.5},
        "parasitics": {"name": "stiff"},
        "feasible": False,
    }
    glued = {g.name: g.value for g in nonideal_glues([nonideal])}
    assert glued["Jm_bushes_stiff_evaluated_uncapped"] == -12.5
    assert all(glued[f"{h}_{c}_survives"] == 0.0 for h in HEADLINES for c in PARASITICS)  # nothing feasible
    rec = {"strut": {"layout": "III-4", "b": 250.0}, "stator_bush": {"layout": "I-1"}}
    glued = {g.name: g.value for g in inertance_glues({"J1_all": rec}, 1e5)}
    assert glued["b_upper"] == 1e5 and glued["J1_all_b_max"] == 250.0


def test_the_headline_optima_and_the_inertance_bound(quick_studies):
    from iwmlib.book.studies.practical import headline_optima, inertance_upper
    from iwmlib.optimise import Bounds
    from iwmlib.studies.practical import HEADLINES

    _, records = quick_studies
    optima = headline_optima({name: records[name] for name in ("bushes", "jm_all", "all")})
    assert list(optima) == list(HEADLINES)
    j1 = min(r["J1"] for r in records["all"] if r["objective"] == "J1" and r["feasible"])
    assert optima["J1_all"]["J1"] == j1  # a second, direct search of the all study
    assert inertance_upper() == Bounds().b[1] and isinstance(inertance_upper(), float)


def test_the_tables_with_the_chapters_captions_and_notes():
    from iwmlib.book.studies.practical import (
        NONIDEAL_CAPTION,
        cap_gain_table,
        nonideal_table,
        transient_peak_table,
    )
    from iwmlib.model import Design
    from iwmlib.parameters import VehicleParameters
    from iwmlib.studies.practical import CAPS

    assert (
        nonideal_table([]).caption == NONIDEAL_CAPTION and "measured values of one device." in nonideal_table([]).note
    )
    optimum = {"improvement": {"Jm": -90.0, "J1": -20.0, "J3": -9.0}}
    table = cap_gain_table([], dict.fromkeys(("Jm_bushes", "Jm_all", "J1_all", "J3_all"), optimum), "Quick.")
    assert table.note.startswith("Quick. The first column") and len(table.header) == 2 + len(CAPS)
    peaks = {"bump": {"default": {"acceleration": 1.0, "tyre_force": 2.0, "gap": 3e-6, "deflection": 4e-3}}}
    events = {"bump": ("half-sine bump", None)}
    v = VehicleParameters()
    table = transient_peak_table(peaks, {"default": ("default", Design())}, events, 60.0, v)
    assert table.caption == "Peaks on a bump and a step at 60 km/h" and table.rows[0][4] == "3.000"  # gap [µm]
    assert f"({(v.m2 + v.m1 + v.m31 + v.m32 + v.m33) * 9.81 / 1e3:.2f} kN" in table.note
