"""The ``bushes`` study (quick profile): damper, single and paired bushes for Jm."""

import pytest
from study_runs import LAYOUTS

from iwmlib.studies import PROFILE_SETTINGS, best
from iwmlib.studies.bushes import summarise_bushes

QUICK = PROFILE_SETTINGS["quick"]


def test_bushes_study(quick_studies):
    _, records = quick_studies
    recs = records["bushes"]
    both = best(recs, objective="Jm", where={"case": "G=I-1, Y=I-1"})
    assert round(both["improvement"]["Jm"], 1) == -82.5 and both["active_constraints"] == ["J1"]
    one = best(recs, objective="Jm", where={"case": "G=I-1"})
    assert one["improvement"]["Jm"] == pytest.approx(0.0, abs=1e-6)
    pairs = [r for r in recs if r["group"] == "pair"]
    screened = {r["case"] for r in pairs if r["stage"] == "screen"}
    assert len(screened) == len(LAYOUTS) ** 2 - 1  # every pair but the damper pair, screened
    assert sum(r["stage"] == "refine" for r in pairs) == QUICK.pair_stages[-1].keep
    assert best(recs, objective="Jm")["Jm"] < both["Jm"]


def test_bushes_summary_rows(quick_studies):
    _, records = quick_studies
    rows = summarise_bushes(records["bushes"])
    labels = ["damper G", "damper Y", "damper G+Y", "best inerter G", "best inerter Y", "best bush pair"]
    assert [row["label"] for row in rows] == labels
    assert rows[-1]["value"] == best(records["bushes"], objective="Jm")["Jm"]
    assert summarise_bushes([]) == []


def test_bush_optima_against_a_direct_search(quick_studies):
    from iwmlib.studies.bushes import bush_optima

    _, records = quick_studies
    recs = records["bushes"]
    optima = bush_optima(recs)
    feasible = [r for r in recs if r["feasible"]]
    assert optima["pair"]["Jm"] == min(r["Jm"] for r in feasible if r["group"] == "pair")
    dampers = [r for r in feasible if r["group"] == "damper"]
    assert optima["damper_both"]["Jm"] == min(r["Jm"] for r in dampers if r["case"] == "G=I-1, Y=I-1")
    assert optima["damper_g"]["case"] == "G=I-1" and optima["single_y"]["case"].startswith("Y=")
