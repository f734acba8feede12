"""The book: chapter registry, notebook parameters, the per-chapter :class:`Run`, tables, figures,
the interactive explorer, and the papermill + Jupyter Book pipeline (``iwm reproduce``).

Modules, lowest first: :mod:`~iwmlib.book.tables`, :mod:`~iwmlib.book.plots`,
:mod:`~iwmlib.book.chapters`, :mod:`~iwmlib.book.parameters`, :mod:`~iwmlib.book.run`,
:mod:`~iwmlib.book.explorer`, :mod:`~iwmlib.book.pipeline`.
"""

from IPython.display import display

from .chapters import CHAPTERS, Chapter, project_root, resolve_chapters
from .run import Run, glue, setup

__all__ = ["CHAPTERS", "Chapter", "Run", "display", "glue", "project_root", "resolve_chapters", "setup"]
