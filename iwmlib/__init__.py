"""iwmlib: inerter-integrated absorbers for an in-wheel-motor vehicle model.

Executable companion to *Using inerter-integrated absorbers to improve the
performance of an in-wheel motor system*, Vehicle System Dynamics 62(8), 2024.

The names below are imported on first use (PEP 562), so that ``import
iwmlib`` (and the ``iwm`` command line) loads only what it needs.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

#: Public name -> the module of the package that defines it.
_EXPORTS: dict[str, str] = {
    "Absorber": "networks",
    "Design": "model",
    "Indices": "indices",
    "LAYOUTS": "networks",
    "LumpedModel": "model",
    "Road": "road",
    "SLOTS": "quantities",
    "VehicleParameters": "parameters",
    "absorber": "networks",
    "biquadratic_absorber": "networks",
    "build_model": "model",
    "default_indices": "indices",
    "evaluate": "indices",
    "iwm_model": "model",
    "jm_grid": "indices",
    "parse_absorber_spec": "networks",
    "quarter_car_model": "model",
    "state_space": "realisation",
    "three_mass_model": "model",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        value = getattr(importlib.import_module(f".{_EXPORTS[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'iwmlib' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))


if TYPE_CHECKING:  # pragma: no cover - for type checkers and editors
    from .indices import Indices, default_indices, jm_grid  # noqa: F401
    from .indices.evaluate import evaluate  # noqa: F401  (by its module: the name is also a submodule's)
    from .model import Design, LumpedModel, build_model, iwm_model, quarter_car_model, three_mass_model  # noqa: F401
    from .networks import LAYOUTS, Absorber, absorber, biquadratic_absorber, parse_absorber_spec  # noqa: F401
    from .parameters import VehicleParameters  # noqa: F401
    from .quantities import SLOTS  # noqa: F401
    from .realisation import state_space  # noqa: F401
    from .road import Road  # noqa: F401
