"""make pdf without Chromium says what is missing in one line (the PDF itself: test_browser.py)."""

from __future__ import annotations

from iwmlib.book import pdf as book_pdf


def test_without_chromium_make_pdf_says_so_in_one_line(monkeypatch, capsys):
    monkeypatch.setattr(book_pdf, "chromium_executable", lambda: None)
    assert book_pdf.main([]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "chromium" in err.lower() and err.startswith("make pdf:")
