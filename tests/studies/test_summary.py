"""iwmlib.studies.summary: the one-screen summaries ``iwm optimise`` prints."""

from iwmlib.studies.summary import format_summary, summary_row

RECORD = {
    "objective": "J1",
    "J1": 1.2,
    "J3": 480.0,
    "Jm": 2.0e-6,
    "default": {"J1": 1.5, "J3": 500.0, "Jm": 2.3e-6},
    "improvement": {"J1": -20.0, "J3": -4.0, "Jm": -13.0},
    "case": "H=III-4",
    "active_constraints": ["Jm"],
}


def test_a_row_shows_the_objective_and_its_change():
    row = summary_row("best strut", RECORD)
    text = format_summary([row])
    assert "best strut" in text and "H=III-4" in text
    assert "-20" in text or "−20" in text


def test_rows_line_up():
    rows = [summary_row("a", RECORD), summary_row("a longer label", RECORD)]
    lines = [line for line in format_summary(rows).splitlines() if line.strip()]
    assert len({len(line.rstrip()) for line in lines[-2:]}) == 1
