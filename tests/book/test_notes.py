"""iwmlib.book.notes: the numerical note a page shows instead of warnings."""

from iwmlib.book.notes import note_sentence, numerical_note


def test_no_warnings_no_note():
    assert numerical_note([]) is None


def test_one_sentence_per_kind_with_its_count():
    entry = {"category": "RuntimeWarning", "message": "m", "count": 2, "bound": None}
    assert note_sentence(entry) == "2 other message(s) of kind RuntimeWarning came up: “m”."
    ill = {"category": "IllConditionedWarning", "message": "x", "count": 7, "bound": 3e-8}
    html = numerical_note([entry, ill])
    text = html._repr_html_() if hasattr(html, "_repr_html_") else str(html)
    assert "RuntimeWarning" in text and "7" in text
