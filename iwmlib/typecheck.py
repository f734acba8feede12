"""Run-time check of JSON data against a type annotation (a TypedDict, list, dict, union, scalar).

The study records are plain JSON-ready dicts whose schema is declared once as
TypedDicts (:mod:`iwmlib.optimise.record`, :mod:`iwmlib.studies.schema`). The
type checker (mypy, in ``make lint``) checks the code that reads and writes
them; :func:`type_problems` checks the data itself where it crosses the
boundary of the program: a record read from a file or about to be written.
Only what JSON can hold is supported: TypedDicts (required and
``NotRequired`` keys, no unknown key), ``list[X]``, ``dict[str, X]``,
``X | Y`` and ``Optional``, ``Literal``, ``str``, ``int``, ``float`` (an int
is accepted, as in Python's typing, and so are the strings ``"inf"``,
``"-inf"`` and ``"nan"`` that :func:`iwmlib.cache.to_jsonable` writes for
non-finite floats; a bool is not a number here), ``bool``, ``None`` and
``Any``.
"""

from __future__ import annotations

import types
from collections.abc import Mapping
from typing import Any, Literal, NotRequired, Required, Union, get_args, get_origin, get_type_hints, is_typeddict

__all__ = ["type_problems", "check_type"]

#: At most this many problems are listed (the first ones found).
MAX_PROBLEMS = 10

#: How :func:`iwmlib.cache.to_jsonable` writes the non-finite floats JSON lacks: a float may be one of these.
_NON_FINITE = frozenset({"inf", "-inf", "nan"})


def _typeddict_problems(value: Any, hint: Any, where: str, out: list[str]) -> None:
    if not isinstance(value, Mapping):
        out.append(f"{where}: expected an object ({hint.__name__}), got {type(value).__name__}")
        return
    hints = get_type_hints(hint, include_extras=True)
    # NotRequired read from the hints too: under ``from __future__ import annotations`` Python 3.11's
    # TypedDict cannot see it in the string annotations, and counts such keys as required.
    optional = set(hint.__optional_keys__) | {k for k, h in hints.items() if get_origin(h) is NotRequired}
    required = set(hints) - optional
    for key in sorted(required - set(value)):
        out.append(f"{where}: missing key {key!r} ({hint.__name__})")
    for key in sorted(set(value) - set(hints), key=str):
        out.append(f"{where}: unknown key {key!r} ({hint.__name__} has no such key)")
    for key, item_hint in hints.items():
        if key in value:
            _problems(value[key], item_hint, f"{where}[{key!r}]", out)


def _problems(value: Any, hint: Any, where: str, out: list[str]) -> None:
    if len(out) >= MAX_PROBLEMS:
        return
    origin = get_origin(hint)
    if hint is Any:
        return
    if origin in (NotRequired, Required):
        _problems(value, get_args(hint)[0], where, out)
    elif is_typeddict(hint):
        _typeddict_problems(value, hint, where, out)
    elif origin in (Union, types.UnionType):
        trials = []
        for option in get_args(hint):
            trial: list[str] = []
            _problems(value, option, where, trial)
            if not trial:
                return
            trials.append((option, trial))
        objects = [(option, trial) for option, trial in trials if is_typeddict(option)]
        if objects and isinstance(value, Mapping):  # the closest of the object types says what is wrong
            option, trial = min(objects, key=lambda pair: len(pair[1]))
            out.extend(trial)
            return
        names = " | ".join(getattr(a, "__name__", str(a)) for a in get_args(hint))
        out.append(f"{where}: expected {names}, got {_shown(value)}")
    elif origin is Literal:
        if value not in get_args(hint):
            out.append(f"{where}: expected one of {list(get_args(hint))}, got {_shown(value)}")
    elif origin is list or hint is list:
        if not isinstance(value, list):
            out.append(f"{where}: expected a list, got {_shown(value)}")
            return
        (item_hint,) = get_args(hint) or (Any,)
        for i, item in enumerate(value):
            _problems(item, item_hint, f"{where}[{i}]", out)
    elif origin is dict or hint is dict:
        if not isinstance(value, Mapping):
            out.append(f"{where}: expected an object, got {_shown(value)}")
            return
        key_hint, item_hint = get_args(hint) or (str, Any)
        for key, item in value.items():
            _problems(key, key_hint, f"{where} key", out)
            _problems(item, item_hint, f"{where}[{key!r}]", out)
    else:
        _scalar_problems(value, hint, where, out)


def _scalar_problems(value: Any, hint: Any, where: str, out: list[str]) -> None:
    if hint is None or hint is type(None):
        ok = value is None
    elif hint is float:
        ok = (isinstance(value, (int, float)) and not isinstance(value, bool)) or value in _NON_FINITE
    elif hint is int:
        ok = isinstance(value, int) and not isinstance(value, bool)
    elif hint in (str, bool):
        ok = isinstance(value, hint)
    else:
        raise TypeError(f"type_problems cannot check the annotation {hint!r} (at {where})")
    if not ok:
        out.append(f"{where}: expected {getattr(hint, '__name__', hint)}, got {_shown(value)}")


def _shown(value: Any) -> str:
    text = repr(value)
    return f"{type(value).__name__} {text if len(text) <= 40 else text[:37] + '...'}"


def type_problems(value: Any, hint: Any, where: str = "value") -> list[str]:
    """What in ``value`` does not conform to the annotation ``hint`` (empty if it conforms).

    Parameters
    ----------
    value : object
        JSON-ready data (dicts, lists, str, int, float, bool, None).
    hint : type annotation
        A TypedDict, ``list[X]``, ``dict[str, X]``, a union, ``Literal``, a
        scalar type, ``None`` or ``Any``.
    where : str
        Name of ``value`` in the messages.

    Returns
    -------
    list of str
        One message per problem (at most :data:`MAX_PROBLEMS`), each naming
        the path to the offending item.

    Raises
    ------
    TypeError
        For an annotation this check does not support.

    Examples
    --------
    >>> from typing import NotRequired, TypedDict
    >>> class Point(TypedDict):
    ...     x: float
    ...     label: NotRequired[str | None]
    >>> type_problems({"x": 1.5, "label": None}, Point)
    []
    >>> type_problems({"x": "1.5", "y": 2.0}, Point, "point")
    ["point: unknown key 'y' (Point has no such key)", "point['x']: expected float, got str '1.5'"]
    """
    out: list[str] = []
    _problems(value, hint, where, out)
    return out[:MAX_PROBLEMS]


def check_type(value: Any, hint: Any, where: str = "value") -> None:
    """Raise a ValueError listing what in ``value`` does not conform to ``hint`` (:func:`type_problems`).

    Parameters
    ----------
    value : object
        JSON-ready data.
    hint : type annotation
        As for :func:`type_problems`.
    where : str
        Name of ``value`` in the message.

    Raises
    ------
    ValueError
        If ``value`` does not conform.

    Examples
    --------
    >>> check_type([1.0, 2], list[float])
    >>> check_type([1.0, True], list[float], "factors")
    Traceback (most recent call last):
    ...
    ValueError: factors does not conform to its type: factors[1]: expected float, got bool True
    """
    problems = type_problems(value, hint, where)
    if problems:
        raise ValueError(f"{where} does not conform to its type: " + "; ".join(problems))
