"""The book's matplotlib style: :func:`use_book_style`."""

from __future__ import annotations

__all__ = ["use_book_style"]


def use_book_style() -> None:
    """Matplotlib settings for the book: readable fonts, crisp PNGs, light grids."""
    import matplotlib as mpl

    mpl.rcParams.update(
        {
            "figure.dpi": 110,
            "savefig.dpi": 110,
            "font.size": 11,
            "axes.titlesize": 11,
            "axes.labelsize": 11,
            "legend.fontsize": 9.5,
            "xtick.labelsize": 10,
            "ytick.labelsize": 10,
            "axes.grid": False,
            "figure.constrained_layout.use": False,
        }
    )
    try:
        from matplotlib_inline.backend_inline import set_matplotlib_formats

        set_matplotlib_formats("png")
    except Exception:  # pragma: no cover - outside IPython
        pass
