"""The book: chapter registry, notebook parameters, the per-chapter :class:`Run`, tables, figures,
the interactive explorer, and the papermill + Jupyter Book pipeline (``iwm reproduce``).

Modules, lowest first: :mod:`~iwmlib.book.tables`, :mod:`~iwmlib.book.plots`,
:mod:`~iwmlib.book.chapters`, :mod:`~iwmlib.book.parameters`, :mod:`~iwmlib.book.run`,
:mod:`~iwmlib.book.explorer`, :mod:`~iwmlib.book.pipeline`.

The names below are imported on first use (PEP 562): the chapter registry
does not load the studies, IPython or matplotlib.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

#: Public name -> where it is defined (a module of this package, or IPython's display).
_EXPORTS: dict[str, str] = {
    "CHAPTERS": ".chapters",
    "Chapter": ".chapters",
    "project_root": ".chapters",
    "resolve_chapters": ".chapters",
    "Run": ".run",
    "glue": ".run",
    "glue_all": ".run",
    "setup": ".run",
    "display": "IPython.display",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        where = _EXPORTS[name]
        module = importlib.import_module(where, __name__) if where.startswith(".") else importlib.import_module(where)
        value = getattr(module, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'iwmlib.book' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))


if TYPE_CHECKING:  # pragma: no cover
    from IPython.display import display  # noqa: F401

    from .chapters import CHAPTERS, Chapter, project_root, resolve_chapters  # noqa: F401
    from .run import Run, glue, glue_all, setup  # noqa: F401
