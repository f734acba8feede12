"""The ``all`` study (quick profile): strut and both bushes at once, for J1 and J3."""

from study_runs import LAYOUTS

from iwmlib.studies import PROFILE_SETTINGS, best
from iwmlib.studies.all import summarise_all

QUICK = PROFILE_SETTINGS["quick"]


def test_all_study_screens_every_combination(quick_studies):
    _, records = quick_studies
    recs = records["all"]
    for objective in ("J1", "J3"):
        screen = [r for r in recs if r["objective"] == objective and r["stage"] == "screen"]
        refine = [r for r in recs if r["objective"] == objective and r["stage"] == "refine"]
        assert len({r["case"] for r in screen}) == len(screen) == len(LAYOUTS) ** 3
        assert len(refine) == QUICK.all_stages[-1].keep
        top = min(screen, key=lambda r: r[objective])
        assert refine[0]["case"] == top["case"] and refine[0][objective] <= top[objective]


def test_all_summary_is_the_best_design_for_j1_and_j3(quick_studies):
    _, records = quick_studies
    rows = summarise_all(records["all"])
    assert [row["label"] for row in rows] == ["all parameters, J1", "all parameters, J3"]
    for row, objective in zip(rows, ("J1", "J3")):
        assert row["index"] == objective and row["value"] == best(records["all"], objective=objective)[objective]
