"""The ``fullband`` study (quick profile): the bushes and all parameters for the full-band gap Jm_H2."""

from study_runs import LAYOUTS

from iwmlib.studies import PROFILE_SETTINGS, best
from iwmlib.studies.fullband import jm_h2_check
from iwmlib.studies.records import FULLBAND_H2_HELD, FULLBAND_MIN_H2

QUICK = PROFILE_SETTINGS["quick"]


def test_fullband_study(quick_studies):
    _, records = quick_studies
    recs = records["fullband"]
    default = recs[0]["default"]
    by_problem = {name: [r for r in recs if r["problem"] == name] for name in (FULLBAND_MIN_H2, FULLBAND_H2_HELD)}
    assert sum(map(len, by_problem.values())) == len(recs)
    for mine in by_problem.values():
        # the bush study (damper, single, every pair) and the all-parameter study, for each problem
        groups = {r["group"] for r in mine}
        assert {"damper", "single", "pair", "pair 1"} <= groups
        screened = {r["case"] for r in mine if r["group"] == "pair" and r["stage"] == "screen"}
        assert len(screened) == len(LAYOUTS) ** 2 - 1
        assert sum(r["group"].startswith("pair ") for r in mine) == len(LAYOUTS) * min(3, len(screened))
        for rec in mine:
            assert rec["Jm_H2_check"]["ok"] and rec["Jm_H2_check"]["method"] == "state-space", rec["case"]
            assert rec["limits"]["J1"] == default["J1"] and rec["limits"]["J3"] == default["J3"]
            assert rec["J1"] <= default["J1"] and rec["J3"] <= default["J3"]
    for rec in by_problem[FULLBAND_MIN_H2]:
        assert rec["objective"] == "Jm_H2" and rec["limits"]["Jm"] is None and "Jm_H2" not in rec["limits"]
    for rec in by_problem[FULLBAND_H2_HELD]:
        assert rec["objective"] == "Jm" and rec["limits"]["Jm_H2"] == default["Jm_H2"]
        assert rec["Jm_H2"] <= default["Jm_H2"] and "Jm_H2" in rec["slacks"]
    top = best(by_problem[FULLBAND_MIN_H2], objective="Jm_H2")
    assert top["Jm_H2"] < default["Jm_H2"] and top["group"].startswith("pair ")
    held = best(by_problem[FULLBAND_H2_HELD], objective="Jm")
    assert held["Jm"] < default["Jm"]


def test_jm_h2_check_agrees_with_the_record(quick_studies):
    from iwmlib.parameters import VehicleParameters
    from iwmlib.road import Road

    _, records = quick_studies
    rec = records["fullband"][0]
    check = jm_h2_check(rec, VehicleParameters(), Road())
    assert check == rec["Jm_H2_check"] and check["ok"]
