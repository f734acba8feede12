"""iwmlib.book.plots.style: the book's matplotlib settings."""

import matplotlib

matplotlib.use("Agg")

from iwmlib.book.plots import use_book_style  # noqa: E402


def test_the_book_style_sets_the_figure_resolution_and_fonts():
    with matplotlib.rc_context():
        use_book_style()
        assert matplotlib.rcParams["savefig.dpi"] == 110
        assert matplotlib.rcParams["font.size"] == 11
