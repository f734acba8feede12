"""The ``relaxation`` study (quick profile): the best strut layouts with the Jm limit raised."""

from iwmlib.studies import PROFILE_SETTINGS
from iwmlib.studies.relaxation import summarise_relaxation

QUICK = PROFILE_SETTINGS["quick"]


def test_relaxation_summary_follows_the_rising_limit(quick_studies):
    _, records = quick_studies
    rows = summarise_relaxation(records["relaxation"])
    rising = sorted(QUICK.relaxations, key=lambda r: float("inf") if r is None else r)
    labels = [f"{o}, Jm limit {'removed' if r is None else f'{100 * r:.0f} %'}" for o in ("J1", "J3") for r in rising]
    assert [row["label"] for row in rows] == labels
    for objective in ("J1", "J3"):
        values = [row["value"] for row in rows if row["index"] == objective]
        # a higher Jm limit never costs comfort (up to the optimiser's rounding)
        assert all(b <= a * (1 + 1e-6) for a, b in zip(values, values[1:]))
