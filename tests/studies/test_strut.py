"""The ``strut`` study (quick profile): every strut layout, damper bushes, for J1 and J3."""

from study_runs import LAYOUTS

from iwmlib.studies import best
from iwmlib.studies.records import GROUP_STRUT, STAGE_FULL
from iwmlib.studies.strut import summarise_strut


def test_every_strut_layout_for_j1_and_j3(quick_studies):
    _, records = quick_studies
    recs = records["strut"]
    found = sorted((rec["objective"], rec["strut"]["layout"]) for rec in recs)
    assert found == sorted((objective, name) for objective in ("J1", "J3") for name in LAYOUTS)
    assert all(rec["group"] == GROUP_STRUT and rec["stage"] == STAGE_FULL for rec in recs)
    assert all(rec["stator_bush"]["layout"] == rec["rotor_bush"]["layout"] == "I-1" for rec in recs)


def test_strut_summary_rows(quick_studies):
    _, records = quick_studies
    rows = summarise_strut(records["strut"])
    labels = ["damper strut, J1", "best strut, J1", "damper strut, J3", "best strut, J3"]
    assert [row["label"] for row in rows] == labels
    assert rows[1]["value"] == best(records["strut"], objective="J1")["J1"] <= rows[0]["value"]
