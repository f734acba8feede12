"""The ``jm_all`` study (quick profile): every strut layout with the three best bush pairs, for Jm."""

import pytest
from study_runs import LAYOUTS

from iwmlib.studies import best, run_study
from iwmlib.studies.jm_all import summarise_jm_all
from iwmlib.studies.records import GROUP_PAIR, best_by_pair, pair_rank_group


def test_every_strut_layout_with_the_three_best_bush_pairs(quick_studies):
    _, records = quick_studies
    recs = records["jm_all"]
    pairs = sorted(best_by_pair(records["bushes"], GROUP_PAIR).values(), key=lambda rec: rec["Jm"])[:3]
    assert len(recs) == len(pairs) * len(LAYOUTS)
    for rank, pair in enumerate(pairs, start=1):
        mine = [rec for rec in recs if rec["group"] == pair_rank_group(rank)]
        assert sorted(rec["strut"]["layout"] for rec in mine) == sorted(LAYOUTS)
        for rec in mine:
            assert rec["stator_bush"]["layout"] == pair["stator_bush"]["layout"]
            assert rec["rotor_bush"]["layout"] == pair["rotor_bush"]["layout"]


def test_jm_all_summary_and_options(quick_studies, tmp_path):
    _, records = quick_studies
    (row,) = summarise_jm_all(records["jm_all"])
    assert row["index"] == "Jm" and row["value"] == best(records["jm_all"], objective="Jm")["Jm"]
    assert summarise_jm_all([]) == []
    with pytest.raises(ValueError, match="study 'jm_all' takes no options"):
        run_study("jm_all", results_dir=tmp_path, progress=False, options={"pairs": 4})
    assert not any(tmp_path.iterdir())
