"""iwmlib.studies.profiles: the budgets of the quick and the full profile."""

import pytest

from iwmlib.networks import LAYOUTS
from iwmlib.studies.profiles import PROFILE_SETTINGS, ROBUSTNESS_SETTINGS


def test_the_full_profile_tries_every_layout_and_quick_a_subset():
    assert PROFILE_SETTINGS["full"].layouts == tuple(LAYOUTS)
    assert set(PROFILE_SETTINGS["quick"].layouts) < set(LAYOUTS)


@pytest.mark.parametrize("profile", ["quick", "full"])
def test_stages_screen_first_and_refine_last_with_growing_budgets(profile):
    for stages in (PROFILE_SETTINGS[profile].pair_stages, PROFILE_SETTINGS[profile].all_stages):
        assert stages[0].name == "screen" and stages[-1].name == "refine"
        assert stages[0].keep is None and all(stage.keep for stage in stages[1:])
        sizes = [s.budget.population * s.budget.generations for s in stages]
        assert sizes == sorted(sizes)


def test_quick_is_cheaper_than_full_everywhere():
    quick, full = ROBUSTNESS_SETTINGS["quick"], ROBUSTNESS_SETTINGS["full"]
    assert quick.vehicles < full.vehicles and quick.consistent <= full.consistent
    q, f = PROFILE_SETTINGS["quick"].budget, PROFILE_SETTINGS["full"].budget
    assert q.generations < f.generations and q.local_evaluations < f.local_evaluations


def test_check_layouts_keeps_the_order_drops_repeats_and_names_the_bad_one():
    import pytest

    from iwmlib.networks import LAYOUTS
    from iwmlib.studies.profiles import PROFILE_SETTINGS, check_layouts

    quick = PROFILE_SETTINGS["quick"]
    assert check_layouts(None, quick) == quick.layouts
    assert check_layouts(("III-3", "I-1", "III-3"), quick) == ("III-3", "I-1")
    assert check_layouts(list(LAYOUTS), quick) == tuple(LAYOUTS)
    bad_inputs = (("III-3", "sequence of layout names"), ([], "at least one"), (["IV-1"], "unknown layout 'IV-1'"))
    for bad, message in bad_inputs:
        with pytest.raises(ValueError, match=message):
            check_layouts(bad, quick)
