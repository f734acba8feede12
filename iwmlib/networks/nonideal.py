"""The non-ideal inerter: each inerter of a tree with its parasitic damping and stiffness (layout ``name + "*"``)."""

from __future__ import annotations

from .elements import Damper, Inerter, Network, Parallel, Series, Spring

__all__ = [
    "NONIDEAL",
    "PARASITIC_SYMBOLS",
    "nonideal_tree",
]


#: Suffix of a layout's non-ideal variant (``"III-4*"``): each inerter with its parasitic elements.
NONIDEAL = "*"
#: Symbols of the parasitic elements of a non-ideal inerter: series stiffness [N/m], parallel damping [N s/m].
PARASITIC_SYMBOLS: tuple[str, str] = ("kp", "cp")


def nonideal_tree(tree: Network) -> Network:
    """``tree`` with every inerter made non-ideal: (inerter ‖ parasitic damper) – parasitic spring.

    A physical inerter is not ideal: friction and viscous losses act in
    parallel with its inertance (damping ``cp`` [N s/m]) and the elasticity of
    its screw, rack or fluid path in series with it (stiffness ``kp``
    [N/m]); ball-screw and fluid inerters are modelled so in the
    literature (e.g. Papageorgiou, Houghton & Smith 2009; Swift et al.
    2013). Trees without an inerter are returned unchanged.

    Parameters
    ----------
    tree : Network
        The network whose inerters (:class:`Inerter`) are replaced.

    Returns
    -------
    Network
        The same topology with each inerter ``b`` replaced by
        ``(b ‖ cp) – kp`` (symbols :data:`PARASITIC_SYMBOLS`).

    Examples
    --------
    >>> from iwmlib.networks import LAYOUTS, symbols
    >>> symbols(nonideal_tree(LAYOUTS["III-4"]))
    ('b', 'cp', 'kp', 'k', 'c')
    """
    if isinstance(tree, Inerter):
        return Series(Parallel(tree, Damper(PARASITIC_SYMBOLS[1])), Spring(PARASITIC_SYMBOLS[0]))
    if isinstance(tree, (Series, Parallel)):
        return type(tree)(*(nonideal_tree(child) for child in tree.children))
    return tree
