"""Vehicle and road parameters of the in-wheel-motor (IWM) model.

The paper's Table 1 (taken by the paper from Luo & Tan, IEEE Trans. Veh.
Technol. 61, 2012) did not survive extraction and could not be recovered.
:data:`TABLE1_PROVENANCE` records, field by field, whether a default value is
*stated* in the paper's text or *reconstructed* (see
``shared/paper/reference-values.md`` and the book's reproducibility page).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from typing import Any, Mapping

__all__ = [
    "VehicleParameters",
    "Road",
    "TABLE1_PROVENANCE",
    "PARAMETER_DESCRIPTIONS",
    "check_positive_finite",
]


def check_positive_finite(name: str, value: Any) -> float:
    """Return ``value`` as a float, or raise ``ValueError`` naming ``name``.

    Parameters
    ----------
    name : str
        Name of the quantity, used in the error message.
    value : float
        Value to check; must be a finite real number > 0.
    """
    if isinstance(value, (bool, str, bytes)):
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(number):
        raise ValueError(f"{name} must be finite, got {number!r}")
    if number <= 0.0:
        raise ValueError(f"{name} must be positive, got {number!r}")
    return number


@dataclass(frozen=True)
class VehicleParameters:
    """Masses and stiffnesses of the five-mass IWM model (paper Eq. 1).

    Names follow the paper. All values must be finite and positive.

    Parameters
    ----------
    m1 : float
        Tyre and rim mass [kg].
    m2 : float
        Sprung (body) mass of a quarter vehicle [kg].
    m31 : float
        Wheel hub mass [kg].
    m32 : float
        Motor stator mass [kg].
    m33 : float
        Motor rotor mass [kg].
    k1 : float
        Tyre vertical stiffness, road to m1 [N/m].
    k2 : float
        Strut (suspension) spring stiffness, m2 to m31 [N/m].
    k31 : float
        Stator bush spring stiffness, m31 to m32 [N/m].
    k32 : float
        Rotor bush spring stiffness, m33 to m1 [N/m].
    k41 : float
        Wheel bearing stiffness, m1 to m31 [N/m].
    k42 : float
        Motor bearing stiffness, m32 to m33 [N/m].

    Notes
    -----
    Defaults are the reconstructed Table 1; m2, k2, k41, k42 and the total
    unsprung mass m1 + m31 + m32 + m33 = 130 kg are stated in the paper's text.
    See :data:`TABLE1_PROVENANCE`.
    """

    m1: float = 60.0
    m2: float = 420.0
    m31: float = 20.0
    m32: float = 30.0
    m33: float = 20.0
    k1: float = 400e3
    k2: float = 80e3
    k31: float = 5e3
    k32: float = 5e3
    k41: float = 5e6
    k42: float = 5e6

    def __post_init__(self) -> None:
        for f in fields(self):
            object.__setattr__(self, f.name, check_positive_finite(f.name, getattr(self, f.name)))

    @property
    def unsprung_mass(self) -> float:
        """Total unsprung mass m1 + m31 + m32 + m33 [kg]."""
        return self.m1 + self.m31 + self.m32 + self.m33

    def with_overrides(self, overrides: Mapping[str, float]) -> "VehicleParameters":
        """Return a copy with some fields replaced.

        Parameters
        ----------
        overrides : mapping of str to float
            Field name to new value (units as in the class docstring).

        Raises
        ------
        ValueError
            If a name is not a parameter of the model, or a value is invalid.
        """
        known = {f.name for f in fields(self)}
        unknown = sorted(set(overrides) - known)
        if unknown:
            raise ValueError(
                f"unknown vehicle parameter {unknown[0]!r}; known: {', '.join(sorted(known))}"
            )
        return replace(self, **dict(overrides))

    def as_dict(self) -> dict[str, float]:
        """Field name to value [kg or N/m]."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


#: Where each default of :class:`VehicleParameters` comes from.
TABLE1_PROVENANCE: dict[str, str] = {
    "m1": "reconstructed",
    "m2": "stated",
    "m31": "reconstructed",
    "m32": "reconstructed",
    "m33": "reconstructed",
    "k1": "reconstructed",
    "k2": "stated",
    "k31": "reconstructed",
    "k32": "reconstructed",
    "k41": "stated",
    "k42": "stated",
}

#: Short description and unit of each field, for tables.
PARAMETER_DESCRIPTIONS: dict[str, tuple[str, str]] = {
    "m1": ("tyre and rim mass", "kg"),
    "m2": ("sprung mass (quarter body)", "kg"),
    "m31": ("wheel hub mass", "kg"),
    "m32": ("motor stator mass", "kg"),
    "m33": ("motor rotor mass", "kg"),
    "k1": ("tyre stiffness", "N/m"),
    "k2": ("strut spring stiffness", "N/m"),
    "k31": ("stator bush stiffness (m31-m32)", "N/m"),
    "k32": ("rotor bush stiffness (m33-m1)", "N/m"),
    "k41": ("wheel bearing stiffness (m1-m31)", "N/m"),
    "k42": ("motor bearing stiffness (m32-m33)", "N/m"),
}


@dataclass(frozen=True)
class Road:
    """A random road traversed at constant speed (paper Appendix B).

    The road displacement spectrum is S(n) = kappa |n|^-2 over wavenumber n
    [cycle/m]; traversed at speed V it makes the road *velocity* white noise.

    Parameters
    ----------
    speed : float
        Vehicle speed V [m/s]. The paper uses 60 km/h (see :meth:`from_kmh`).
    kappa : float
        Road roughness kappa [m^3/cycle]. The paper uses 5e-7.
    """

    speed: float = 60.0 / 3.6
    kappa: float = 5e-7

    def __post_init__(self) -> None:
        object.__setattr__(self, "speed", check_positive_finite("speed", self.speed))
        object.__setattr__(self, "kappa", check_positive_finite("kappa", self.kappa))

    @classmethod
    def from_kmh(cls, speed_kmh: float = 60.0, kappa: float = 5e-7) -> "Road":
        """Road at ``speed_kmh`` [km/h] with roughness ``kappa`` [m^3/cycle]."""
        return cls(speed=check_positive_finite("speed_kmh", speed_kmh) / 3.6, kappa=kappa)

    @property
    def speed_kmh(self) -> float:
        """Vehicle speed [km/h]."""
        return self.speed * 3.6

    @property
    def h2_scale(self) -> float:
        """Factor 2 pi sqrt(kappa V) of the paper's Eqs. 4, 5 and A9 [m s^-1/2].

        An index is ``J = h2_scale * ||F||_2`` where ``F`` is the transfer
        function from road *velocity* to the output (body acceleration, tyre
        force or gap deformation), so the unit of J is that of the output.
        (kappa is quoted in m^3/cycle after Smith & Wang 2004; with
        S(n) = kappa n^-2 and n in cycle/m it is dimensionally m cycle,
        hence the unit here.)
        """
        return 2.0 * math.pi * math.sqrt(self.kappa * self.speed)
