"""The ``iwm`` command line.

``iwm indices`` evaluates one design::

    iwm indices --strut III-2:k=2e4,c=3000,b=150 --json

Bad input (unknown layout or parameter, missing or negative element value,
non-finite number) exits with status 2 and a one-line message naming it.
Sub-commands of other modules register themselves through
:data:`SUBCOMMANDS`.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Callable, Sequence

import numpy as np

from .indices import evaluate
from .model import MODELS, Design, build_model
from .networks import parse_absorber_spec
from .parameters import Road, VehicleParameters

__all__ = ["main", "build_parser", "parse_assignments", "SUBCOMMANDS"]


class UsageError(ValueError):
    """Bad command-line input; reported as one line, exit status 2."""


def parse_assignments(items: Sequence[str], what: str = "parameter") -> dict[str, float]:
    """Parse ``NAME=VALUE`` strings into a dict of finite floats.

    Raises
    ------
    UsageError
        Naming the malformed item.
    """
    out: dict[str, float] = {}
    for item in items:
        name, eq, text = item.partition("=")
        if not eq or not name.strip():
            raise UsageError(f"expected {what} as NAME=VALUE, got {item!r}")
        try:
            value = float(text)
        except ValueError:
            raise UsageError(f"{what} {name.strip()!r}: {text!r} is not a number") from None
        if not math.isfinite(value):
            raise UsageError(f"{what} {name.strip()!r} must be finite, got {text!r}")
        out[name.strip()] = value
    return out


def _add_vehicle_options(parser: argparse.ArgumentParser, with_model: bool = True) -> None:
    """Add --model (optional), --param, --speed-kmh and --kappa to ``parser``."""
    if with_model:
        parser.add_argument("--model", choices=sorted(MODELS), default="iwm", help="vehicle model (default: iwm)")
    parser.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="override a vehicle parameter (m1, m2, m31, m32, m33 [kg]; k1, k2, k31, k32, k41, k42 [N/m]); repeatable",
    )
    parser.add_argument("--speed-kmh", type=float, default=60.0, help="vehicle speed [km/h] (default 60)")
    parser.add_argument("--kappa", type=float, default=5e-7, help="road roughness [m^3/cycle] (default 5e-7)")


def vehicle_from_args(args: argparse.Namespace):
    """(model, road) from the options of :func:`_add_vehicle_options`."""
    params = VehicleParameters().with_overrides(parse_assignments(args.param))
    return build_model(args.model, params), Road.from_kmh(args.speed_kmh, args.kappa)


def _cmd_indices(args: argparse.Namespace) -> int:
    model, road = vehicle_from_args(args)
    design = Design(
        strut=parse_absorber_spec(args.strut),
        stator_bush=parse_absorber_spec(args.stator_bush),
        rotor_bush=parse_absorber_spec(args.rotor_bush),
    )
    result = evaluate(design, model, road, method=args.method)
    finite = all(v is None or math.isfinite(v) for v in (result.J1, result.J3, result.Jm))
    if args.json:
        # JSON has no infinity: an unstable design prints null and exits 1
        shown = {key: getattr(result, key) for key in ("J1", "J3", "Jm")}
        print(json.dumps({k: (v if v is not None and math.isfinite(v) else None) for k, v in shown.items()}))
        return 0 if finite else 1
    print(f"model {model.name}, V = {road.speed_kmh:g} km/h, kappa = {road.kappa:g} m^3/cycle")
    for slot in model.slots:
        print(f"  {slot:<12} {design[slot].spec()}")
    rows = [("J1", "body acceleration", result.J1, "m/s^2", 1.0), ("J3", "tyre load", result.J3, "N", 1.0)]
    if result.Jm is not None:
        rows.append(("Jm", "gap deformation, 0-25 Hz (Eq. 6)", result.Jm, "um", 1e6))
        rows.append(("Jm_H2", "gap deformation, full band (Eq. A9)", result.Jm_H2, "um", 1e6))
    width = max(len(r[1]) for r in rows)
    for key, label, value, unit, factor in rows:
        print(f"{key:<6} {label:<{width}}  {value * factor:12.6g} {unit}")
    return 0 if finite else 1


def _setup_indices(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("indices", help="evaluate J1, J3 and Jm of one design", description="Evaluate one design.")
    _add_vehicle_options(p)
    p.add_argument("--strut", default="I-1:c=5000", metavar="SPEC", help="strut network H, LAYOUT:k=..,c=..,b=.. (default I-1:c=5000)")
    p.add_argument("--stator-bush", default="I-1:c=1000", metavar="SPEC", help="stator bush network G (default I-1:c=1000)")
    p.add_argument("--rotor-bush", default="I-1:c=1000", metavar="SPEC", help="rotor bush network Y (default I-1:c=1000)")
    p.add_argument("--method", choices=("polynomial", "state-space"), default="polynomial", help="evaluation method")
    p.add_argument("--json", action="store_true", help='print {"J1": .., "J3": .., "Jm": ..} in SI units (Jm in m)')
    p.set_defaults(func=_cmd_indices)


#: Functions that add a sub-command to the parser (name -> setup).
SUBCOMMANDS: dict[str, Callable[[argparse._SubParsersAction], None]] = {"indices": _setup_indices}


def build_parser() -> argparse.ArgumentParser:
    """The ``iwm`` argument parser with every registered sub-command."""
    _register_optional_subcommands()
    parser = argparse.ArgumentParser(prog="iwm", description="Inerter-integrated absorbers for an in-wheel motor.")
    sub = parser.add_subparsers(dest="command", required=True)
    for setup in SUBCOMMANDS.values():
        setup(sub)
    return parser


def _register_optional_subcommands() -> None:
    """Import the modules whose sub-commands live beside their code."""
    import importlib

    for module in ("iwmlib.studies", "iwmlib.reproduce"):
        try:
            importlib.import_module(module)
        except ModuleNotFoundError as exc:
            if exc.name != module:
                raise


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``iwm`` console script; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except np.linalg.LinAlgError:  # a numerical failure is not bad input
        raise
    except (ValueError, KeyError) as exc:  # bad input: one line, status 2
        message = exc.args[0] if exc.args else str(exc)
        print(f"iwm: error: {message}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    # run the imported module, where the other modules register their sub-commands
    from iwmlib.cli import main as _main

    sys.exit(_main())
