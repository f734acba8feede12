"""Small text helpers of the figures and tables: :func:`design_label`."""

from __future__ import annotations

from ...model import Design
from ...quantities import SLOT_SYMBOLS

__all__ = ["design_label"]


def design_label(record_or_design) -> str:
    """Short text ``H: III-4, G: I-1, Y: III-2`` of a design or a study record."""
    parts = []
    for slot in ("strut", "stator_bush", "rotor_bush"):
        if isinstance(record_or_design, Design):
            name = record_or_design[slot].name
        else:
            name = (record_or_design.get(slot) or {}).get("layout", "I-1")
        parts.append(f"{SLOT_SYMBOLS[slot]}: {name}")
    return ", ".join(parts)
