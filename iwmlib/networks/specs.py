"""Spec strings, ``"LAYOUT:k=...,c=...,b=..."`` and ``"biquadratic:num=a2/a1/a0,den=d2/d1/d0"``, read into absorbers
(:meth:`Absorber.spec <iwmlib.networks.absorbers.Absorber.spec>` writes them).
"""

from __future__ import annotations

from .absorbers import Absorber, absorber, biquadratic_absorber
from .elements import BIQUADRATIC
from .layouts import LAYOUTS
from .nonideal import NONIDEAL

__all__ = [
    "parse_absorber_spec",
]


def parse_absorber_spec(spec: str) -> Absorber:
    """Parse ``"LAYOUT:k=...,c=...,b=..."`` into an :class:`Absorber`.

    Parameters
    ----------
    spec : str
        ``"LAYOUT:SYMBOL=VALUE,..."`` with a layout of :data:`LAYOUTS` or
        its non-ideal variant (``"III-4*"``, with ``kp`` [N/m] and ``cp``
        [N s/m]) and the element values k [N/m], c [N s/m], b [kg]; or
        ``"biquadratic:num=a2/a1/a0,den=d2/d1/d0"``. The form
        :meth:`Absorber.spec` writes.

    Returns
    -------
    Absorber

    Raises
    ------
    ValueError
        With a one-line message naming what is wrong.

    Examples
    --------
    >>> parse_absorber_spec("III-4:b=2,k=8,c=4").values
    {'b': 2.0, 'k': 8.0, 'c': 4.0}
    """
    name, sep, body = spec.strip().partition(":")
    name = name.strip()
    if name == BIQUADRATIC:
        return _parse_biquadratic(spec, body)
    if name not in LAYOUTS and name.removesuffix(NONIDEAL) not in LAYOUTS:
        raise ValueError(f"unknown layout {name!r} in {spec!r}; known: {', '.join(LAYOUTS)}")
    values: dict[str, float] = {}
    for item in filter(None, (part.strip() for part in body.split(","))):
        sym, eq, text = item.partition("=")
        if not eq or not sym.strip():
            raise ValueError(f"expected NAME=VALUE in {spec!r}, got {item!r}")
        if sym.strip() in values:
            raise ValueError(f"element {sym.strip()!r} is given twice in {spec!r}")
        try:
            values[sym.strip()] = float(text)
        except ValueError:
            raise ValueError(f"value of {sym.strip()!r} in {spec!r} is not a number: {text!r}") from None
    return absorber(name, **values)


def _parse_biquadratic(spec: str, body: str) -> Absorber:
    """``num=a2/a1/a0,den=d2/d1/d0`` of a ``biquadratic:`` spec."""
    parts: dict[str, list[float]] = {}
    for item in filter(None, (part.strip() for part in body.split(","))):
        key, eq, text = item.partition("=")
        key = key.strip()
        if not eq or key not in ("num", "den"):
            raise ValueError(f"expected num=a2/a1/a0,den=d2/d1/d0 in {spec!r}, got {item!r}")
        if key in parts:
            raise ValueError(f"{key!r} is given twice in {spec!r}")
        fields = text.split("/")
        if len(fields) != 3:
            raise ValueError(f"{key} needs three coefficients x2/x1/x0 in {spec!r}, got {text!r}")
        try:
            parts[key] = [float(f) for f in fields]
        except ValueError:
            raise ValueError(f"a coefficient of {key!r} in {spec!r} is not a number: {text!r}") from None
    for key in ("num", "den"):
        if key not in parts:
            raise ValueError(f"{spec!r} needs {key}=x2/x1/x0 (biquadratic:num=a2/a1/a0,den=d2/d1/d0)")
    return biquadratic_absorber(parts["num"], parts["den"])
