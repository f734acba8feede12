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


def test_the_glues_of_each_optimum_and_the_figures_designs():
    from iwmlib.model import Design

    found = {
        ("min Jm_H2", "all parameters"): {**_record(2.0e-6, 4.0e-6, []), "case": "a", "default": {"Jm_H2": 8.0e-6}},
        ("paper: min Jm", "best bush pair"): {**_record(1.1e-6, 5.9e-6, []), "case": "b", "default": {"Jm_H2": 5.9e-6}},
    }
    glued = {g.name: g for g in fullband.optimum_glues(found)}
    assert len(glued) == 10
    assert glued["h2_all_h2_ratio"].value == 0.5 and glued["h2_all_h2_ratio"].kind == "optimum"
    assert glued["h2_all_jm"].kind == "design" and glued["paper_best_jm"].kind == "optimum"
    assert glued["paper_best_case"].value == "b" and glued["paper_best_h2"].unit == "%"
    designs = fullband.psd_designs(found)
    assert list(designs) == ["default", "(a) min Jm_H2, all parameters", "paper's Jm optimum, best bush pair"]
    assert designs["default"] == Design() and designs["(a) min Jm_H2, all parameters"].stator_bush.name == "III-3"


def test_the_glues_of_the_checks():
    checks = [
        {"ok": True, "rel_diff": 1e-12, "exact_rel_diff": None},
        {"ok": True, "rel_diff": 3e-11, "exact_rel_diff": 2e-14},
        {"ok": False, "rel_diff": 2e-12, "exact_rel_diff": 5e-15},
    ]
    glued = {g.name: g.value for g in fullband.check_glues([{"Jm_H2_check": c} for c in checks])}
    assert glued == {
        "check_count": 3,
        "check_all_ok": "not all",
        "check_max_lyapunov": 3e-11,
        "check_exact_count": 2,
        "check_max_exact": 2e-14,
    }
    assert fullband.check_glues([{"Jm_H2_check": checks[0]}])[-1].value == 0.0  # none checked exactly
