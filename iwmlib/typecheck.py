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

import functools
import types
from collections.abc import Callable, Mapping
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
    hints, required = _typeddict_keys(hint)
    keys = value.keys()
    if not required <= keys:
        for key in sorted(required - keys):
            out.append(f"{where}: missing key {key!r} ({hint.__name__})")
    if not keys <= hints.keys():
        for key in sorted(keys - hints.keys(), key=str):
            out.append(f"{where}: unknown key {key!r} ({hint.__name__} has no such key)")
    for key, item in value.items():
        item_hint = hints.get(key)
        if item_hint is not None:
            _problems(item, item_hint, f"{where}[{key!r}]", out)


@functools.cache
def _typeddict_keys(hint: Any) -> tuple[dict[str, Any], frozenset[str]]:
    """The resolved annotations of a TypedDict (``NotRequired`` unwrapped) and its required keys."""
    hints = get_type_hints(hint, include_extras=True)
    # NotRequired read from the hints too: under ``from __future__ import annotations`` Python 3.11's
    # TypedDict cannot see it in the string annotations, and counts such keys as required.
    optional = set(hint.__optional_keys__) | {k for k, h in hints.items() if get_origin(h) is NotRequired}
    unwrapped = {k: get_args(h)[0] if get_origin(h) in (NotRequired, Required) else h for k, h in hints.items()}
    return unwrapped, frozenset(set(hints) - optional)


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


@functools.cache
def _conforms(hint: Any) -> Callable[[Any], bool]:
    """A fast yes/no check of ``hint`` for plain JSON data (exact types; anything else is left to :func:`_problems`)."""
    origin, args = get_origin(hint), get_args(hint)
    if hint is Any:
        return lambda v: True
    if origin in (NotRequired, Required):
        return _conforms(args[0])
    if is_typeddict(hint):
        hints, required = _typeddict_keys(hint)
        checks = {key: _conforms(item) for key, item in hints.items()}
        return lambda v: (
            type(v) is dict
            and required <= v.keys() <= checks.keys()
            and all(checks[key](item) for key, item in v.items())
        )
    if origin in (Union, types.UnionType):
        options = tuple(_conforms(a) for a in args)
        return lambda v: any(check(v) for check in options)
    if origin is Literal:
        return lambda v: any(type(v) is type(a) and v == a for a in args)
    if origin is list or hint is list:
        item = _conforms(args[0]) if args else _conforms(Any)
        return lambda v: type(v) is list and all(map(item, v))
    if origin is dict or hint is dict:
        key_check, item_check = (_conforms(args[0]), _conforms(args[1])) if args else (_conforms(Any),) * 2
        return lambda v: type(v) is dict and all(key_check(k) and item_check(x) for k, x in v.items())
    if hint is float:
        return lambda v: type(v) is float or type(v) is int or (type(v) is str and v in _NON_FINITE)
    if hint is None or hint is type(None):
        return lambda v: v is None
    if hint in (int, str, bool):
        return lambda v: type(v) is hint
    return lambda v: False  # unsupported: _problems raises the TypeError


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
    if _conforms(hint)(value):  # the common case, fast; the messages only where something is wrong
        return []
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
