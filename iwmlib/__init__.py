"""iwmlib: inerter-integrated absorbers for an in-wheel-motor vehicle model.

Executable companion to *Using inerter-integrated absorbers to improve the
performance of an in-wheel motor system*, Vehicle System Dynamics 62(8), 2024.
"""

from .indices import Indices, default_indices, evaluate, jm_grid
from .model import Design, LumpedModel, build_model, iwm_model, quarter_car_model, three_mass_model
from .networks import LAYOUTS, Absorber, absorber, biquadratic_absorber, parse_absorber_spec
from .parameters import VehicleParameters
from .quantities import SLOTS
from .realisation import state_space
from .road import Road

__version__ = "0.1.0"

__all__ = [
    "Absorber",
    "Design",
    "Indices",
    "LAYOUTS",
    "LumpedModel",
    "Road",
    "SLOTS",
    "VehicleParameters",
    "absorber",
    "biquadratic_absorber",
    "build_model",
    "default_indices",
    "evaluate",
    "iwm_model",
    "jm_grid",
    "parse_absorber_spec",
    "quarter_car_model",
    "state_space",
    "three_mass_model",
]
