"""iwmlib.book.studies.fullband: the chapter's table of the Jm and full-band optima."""

from iwmlib.book.studies import fullband
from iwmlib.quantities import INDICES


def _record(jm, jm_h2, active):
    return {
        "strut": {"layout": "I-1", "c": 5000.0},
        "stator_bush": {"layout": "III-3", "k": 2.5e5, "c": 900.0, "b": 40.0},
        "rotor_bush": {"layout": "I-1", "c": 1000.0},
        "J1": 1.4733,
        "J3": 926.1,
        "Jm": jm,
        "Jm_H2": jm_h2,
        "improvement": {"Jm": -50.0, "Jm_H2": -10.0},
        "active_constraints": active,
        "variables": ["stator_bush.k", "stator_bush.c", "stator_bush.b"],
    }


def test_one_row_per_optimum_with_both_gap_measures_in_micrometres():
    optima = [
        {"problem": "paper: min Jm", "design": "best pair", "record": _record(1.1e-6, 5.9e-6, ["J1"])},
        {"problem": "min Jm_H2", "design": "best pair", "record": _record(2.0e-6, 4.0e-6, [])},
    ]
    table = fullband.fullband_table(optima, caption="c")
    assert len(table.rows) == 2 and len(table.header) == 8
    first, second = table.rows
    assert first[0] == "paper: min Jm" and first[1] == "best pair"
    assert first[5].startswith("1.1") and "50" in first[5]  # 1.1e-6 m shown in µm, with its change
    assert first[6].startswith("5.9") and INDICES["Jm_H2"].display(5.9e-6) == 5.9e-6 * 1e6
    assert first[7] == f"${INDICES['J1'].tex}$" and second[7] == "none"
