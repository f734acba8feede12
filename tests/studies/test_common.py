"""Helpers several studies share: the ``comfort`` option and the registry entry type."""

import pytest

from iwmlib.studies import CATALOGUE
from iwmlib.studies.common import Study, check_comfort


def test_check_comfort():
    assert check_comfort({}, "pareto") == {} == check_comfort({"comfort": "J1"}, "pareto")
    assert check_comfort({"comfort": "J1_Wk", "vehicles": 2}, "robustness", ("vehicles",)) == {"comfort": "J1_Wk"}
    with pytest.raises(ValueError, match="unknown option 'x' of study 'pareto'; its options: comfort"):
        check_comfort({"x": 1}, "pareto")
    with pytest.raises(ValueError, match="comfort must be one of"):
        check_comfort({"comfort": "J2"}, "robustness", ("vehicles",))


def test_every_study_is_one_module_with_one_entry():
    for name, study in CATALOGUE.items():
        assert isinstance(study, Study) and study.name == name
        assert study.run.__name__ == f"run_{name}" and study.summary.__name__ == f"summarise_{name}"
        assert study.run.__module__ == study.summary.__module__ == f"iwmlib.studies.{name}"
