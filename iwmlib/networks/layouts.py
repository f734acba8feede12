"""The nine named layouts (I-1, III-1 ... III-8), their descriptions, the removable parallel springs, and the
tree of a layout name (named, biquadratic or non-ideal).
"""

from __future__ import annotations

from .elements import BIQUADRATIC, Biquadratic, Damper, Inerter, Network, Parallel, Series, Spring, _walk
from .nonideal import NONIDEAL, nonideal_tree

__all__ = [
    "LAYOUTS",
    "LAYOUT_DESCRIPTIONS",
    "PARALLEL_SPRING_LAYOUTS",
    "removable_symbols",
    "layout_tree",
]


k, c, b = Spring(), Damper(), Inerter()

#: The named layouts: I-1 and the eight one-spring, one-damper, one-inerter networks.
LAYOUTS: dict[str, Network] = {
    "I-1": c,
    "III-1": Parallel(k, c, b),
    "III-2": Series(c, Parallel(k, b)),
    "III-3": Series(k, Parallel(c, b)),
    "III-4": Series(b, Parallel(k, c)),
    "III-5": Parallel(c, Series(k, b)),
    "III-6": Parallel(b, Series(k, c)),
    "III-7": Series(k, c, b),
    "III-8": Parallel(k, Series(c, b)),
}
del k, c, b

#: Human-readable topology of each named layout.
LAYOUT_DESCRIPTIONS: dict[str, str] = {
    "I-1": "damper c",
    "III-1": "k ‖ c ‖ b",
    "III-2": "c – (k ‖ b)",
    "III-3": "k – (c ‖ b)",
    "III-4": "b – (k ‖ c)",
    "III-5": "c ‖ (k – b)",
    "III-6": "b ‖ (k – c)",
    "III-7": "k – c – b",
    "III-8": "k ‖ (c – b)",
}

#: Layouts whose spring is in parallel with the whole network. Its stiffness
#: would add to the static stiffness, so optimisations fix it to 0.
PARALLEL_SPRING_LAYOUTS: frozenset[str] = frozenset({"III-1", "III-8"})


def removable_symbols(tree: Network) -> frozenset[str]:
    """Symbols of springs in parallel with the rest of the whole network.

    Such a spring may be given the value 0 (the branch is then removed); any
    other element must be positive. A symbol that also names another
    element of the tree is not removable.

    Parameters
    ----------
    tree : Network
        The network.

    Returns
    -------
    frozenset of str
        The removable spring symbols; empty unless ``tree`` is a
        :class:`Parallel` connection with a spring among its children.

    Examples
    --------
    >>> sorted(removable_symbols(LAYOUTS["III-8"])), sorted(removable_symbols(LAYOUTS["III-2"]))
    (['k'], [])
    """
    if not isinstance(tree, Parallel):
        return frozenset()
    counts: dict[str, int] = {}
    for element in _walk(tree):
        counts[element.symbol] = counts.get(element.symbol, 0) + 1
    return frozenset(ch.symbol for ch in tree.children if isinstance(ch, Spring) and counts[ch.symbol] == 1)


def layout_tree(name: str) -> Network:
    """Tree of layout ``name``: one of :data:`LAYOUTS`, ``"biquadratic"`` (a :class:`Biquadratic`), or a
    layout's non-ideal variant ``name + "*"`` (:func:`nonideal_tree`: elements ``kp`` and ``cp`` besides its own)."""
    if name == BIQUADRATIC:
        return Biquadratic()
    base = name.removesuffix(NONIDEAL)
    if base != name and base in LAYOUTS and any(isinstance(e, Inerter) for e in _walk(LAYOUTS[base])):
        return nonideal_tree(LAYOUTS[base])
    try:
        return LAYOUTS[name]
    except KeyError:
        raise ValueError(f"unknown layout {name!r}; known: {', '.join(LAYOUTS)}, {BIQUADRATIC}") from None
