"""Links from the book's pages to the live explorer with a given design.

The live explorer (``book/live-explorer.md``) reads a design from its
address in the syntax of ``iwm indices``: ``live-explorer.html?strut=III-4:
k=...,c=...,b=...&stator_bush=...&rotor_bush=...``. The links written here
carry every element value of all three locations at full precision (the
shortest text that reads back as the same float, 17 significant digits at
most), so the explorer shows the indices of the table the link sits in.
A design the explorer cannot show (a biquadratic admittance, a non-ideal
inerter) gets no link.
"""

from __future__ import annotations

import html
from collections.abc import Mapping
from dataclasses import dataclass
from urllib.parse import quote

from ..model import Design
from ..networks import LAYOUTS, symbols
from ..quantities import SLOTS

__all__ = ["EXPLORER_PAGE", "explorer_query", "explorer_href", "explorer_link", "ExplorerLink"]

#: The live explorer's page, relative to a chapter page (``book/chapters/*.html``).
EXPLORER_PAGE = "../live-explorer.html"


def _design(design: Design | Mapping) -> Design:
    if isinstance(design, Design):
        return design
    from ..optimise.space import design_from_record

    return design_from_record(design)


def explorer_query(design: Design | Mapping) -> str | None:
    """The explorer's query string of a design or a study record (None if it cannot show it).

    Examples
    --------
    >>> from iwmlib import Design, absorber
    >>> explorer_query(Design(strut=absorber("III-4", b=226.0, k=2.7e4, c=2300.0)))
    'strut=III-4:b=226.0,k=27000.0,c=2300.0&stator_bush=I-1:c=1000.0&rotor_bush=I-1:c=1000.0'
    """
    design = _design(design)
    parts = []
    for slot in SLOTS:
        ab = design[slot]
        if ab.name not in LAYOUTS or ab.is_batch:
            return None
        body = ",".join(f"{sym}={float(ab.values[sym])!r}" for sym in symbols(LAYOUTS[ab.name]))
        parts.append(f"{slot}={quote(ab.name, safe='-')}:{quote(body, safe='=,.+-')}")
    return "&".join(parts)


def explorer_href(design: Design | Mapping, page: str = EXPLORER_PAGE) -> str | None:
    """``page?query`` of :func:`explorer_query` (None if the explorer cannot show the design)."""
    query = explorer_query(design)
    return None if query is None else f"{page}?{query}"


def explorer_link(design: Design | Mapping, text: str = "open in the live explorer", page: str = EXPLORER_PAGE) -> str:
    """An HTML anchor to the live explorer with the design ("" if the explorer cannot show it)."""
    href = explorer_href(design, page)
    if href is None:
        return ""
    return f'<a class="iwm-explorer-link" href="{html.escape(href)}">{html.escape(text)}</a>'


@dataclass(frozen=True)
class ExplorerLink:
    """A design's live-explorer link as a displayable object (glue it and write ``{glue:}`name``` in the text).

    Parameters
    ----------
    design : Design or dict
        The design, or a study record holding one.
    text : str
        The link's text.
    """

    design: Design | Mapping
    text: str = "open in the live explorer"

    def _repr_html_(self) -> str:
        return explorer_link(self.design, self.text) or html.escape("(not in the live explorer)")

    def __repr__(self) -> str:
        return explorer_href(self.design) or "(not in the live explorer)"
