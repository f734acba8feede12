"""The ``pareto`` study (quick profile): the fronts, their ends, knees and the comfort option."""

import pytest
from study_runs import quick_run

from iwmlib.studies import PROFILE_SETTINGS, best, run_study
from iwmlib.studies.pareto import check_pareto_options
from iwmlib.studies.records import (
    PARETO_FRONTS,
    front_indices,
    knee,
    nondominated,
    pareto_front,
    pareto_fronts,
    record_fronts,
)

QUICK = PROFILE_SETTINGS["quick"]


def front_lo(records, y):
    return next(r for r in records if r["end"] == y)[y]


def front_hi(records, x, y):
    return next(r for r in records if r["end"] == x)[y]


def test_pareto_study(quick_studies):
    _, records = quick_studies
    recs = records["pareto"]
    for design_set in ("all parameters", "strut"):
        for front, (x, y, held) in PARETO_FRONTS.items():
            mine = [r for r in recs if r["front"] == front and r["design_set"] == design_set]
            assert len(mine) == QUICK.front_points + 3 and all(r["study"] == "pareto" for r in mine)
            assert {r["end"] for r in mine} == {x, y, None, "source"}
            for rec in mine:
                assert rec["objective"] == (y if rec["end"] == y else x)
                assert rec["limits"][held] == rec["default"][held] and rec[held] <= rec["default"][held]
                if not rec["feasible"] or rec["fallback"] is not None:  # no verified design: never on the front
                    assert not rec["nondominated"]
                    continue
                assert all(rec[i] <= limit for i, limit in rec["limits"].items() if limit is not None)
                if rec["end"] is None:  # an epsilon point: y held below a limit between the two ends
                    assert front_lo(mine, y) <= rec["limits"][y] <= front_hi(mine, x, y)
            top = pareto_front(recs, front, design_set)
            assert len(top) >= 3
            # nondominated, checked pairwise; and every dominated record is dominated by one of the front
            for a in top:
                assert not any(b[x] <= a[x] and b[y] <= a[y] and (b[x] < a[x] or b[y] < a[y]) for b in mine)
            for rec in mine:
                if not rec["nondominated"] and rec["feasible"] and rec["fallback"] is None:
                    assert any(b[x] <= rec[x] and b[y] <= rec[y] for b in top)
            assert sum(r["knee"] for r in mine) == 1 and next(r for r in mine if r["knee"])["nondominated"]
            ys = [r[y] for r in top]
            assert ys == sorted(ys, reverse=True)  # x rises, y falls along the front
    strut = best(records["strut"], objective="J1")
    mine = [r for r in recs if r["design_set"] == "strut" and r["front"] == "J1-Jm" and r["fallback"] is None]
    assert {r["strut"]["layout"] for r in mine} == {strut["strut"]["layout"]}
    assert nondominated([(1, 3), (2, 2), (2, 3), (3, 1), (1, 3)]) == [True, True, False, True, True]
    assert knee([(0, 10), (1, 2), (5, 1), (10, 0)]) == 1


def test_front_names_follow_the_comfort_index():
    assert front_indices("J1-Jm") == ("J1", "Jm", "J3")
    assert front_indices("J3-Jm") == ("J3", "Jm", "J1")
    assert list(pareto_fronts("J1_Wk")) == ["J1_Wk-Jm", "J3-Jm", "J1_Wk-J3"]
    assert list(record_fronts([{"front": "J1_Wk-J3"}, {"front": "J3-Jm"}])) == ["J3-Jm", "J1_Wk-J3"]
    with pytest.raises(KeyError):
        front_indices("J2-Jm")
    with pytest.raises(ValueError, match="comfort must be one of"):
        pareto_fronts("J2")


def test_pareto_with_the_weighted_comfort_index(tmp_path):
    records = quick_run("pareto", tmp_path, options={"comfort": "J1_Wk"})
    fronts = {r["front"] for r in records}
    assert fronts == {"J1_Wk-Jm", "J3-Jm", "J1_Wk-J3"}
    for rec in records:
        if rec["front"] == "J3-Jm":  # J1_Wk held where J1 was; J1 itself free
            assert rec["limits"]["J1_Wk"] == pytest.approx(rec["default"]["J1_Wk"])
            assert rec["limits"].get("J1") is None or rec["limits"]["J1"] > 1e3 * rec["default"]["J1"]
        # the J1 optima of the all and strut studies join their fronts as points (J3 and Jm held)
        assert rec["objective"] in (*front_indices(rec["front"])[:2], "J1")


@pytest.mark.parametrize(
    "options, message",
    [
        ({"comfort": "J2"}, "comfort must be one of"),
        ({"front": "J1-Jm"}, "unknown option 'front' of study 'pareto'; its options: comfort"),
    ],
)
def test_bad_pareto_options(tmp_path, options, message):
    with pytest.raises(ValueError, match=message):
        check_pareto_options(options, QUICK)
    with pytest.raises(ValueError, match=message):
        run_study("pareto", results_dir=tmp_path, progress=False, options=options)
    assert not any(tmp_path.iterdir())
