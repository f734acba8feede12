"""Vehicle and road parameters of the in-wheel-motor (IWM) model.

The paper's Table 1 (taken by the paper from Luo & Tan, IEEE Trans. Veh.
Technol. 61, 2012) did not survive extraction and could not be recovered.
:data:`TABLE1_PROVENANCE` records, field by field, whether a default value is
*stated* in the paper's text or *reconstructed* (see
``shared/paper/reference-values.md`` and the book's reproducibility page).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields, replace

from ._validation import check_in_range
from .quantities import MASS_RANGE, STIFFNESS_RANGE

__all__ = [
    "VehicleParameters",
    "TABLE1_PROVENANCE",
    "PARAMETER_DESCRIPTIONS",
]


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
            low, high = MASS_RANGE if f.name.startswith("m") else STIFFNESS_RANGE
            unit = "kg" if f.name.startswith("m") else "N/m"
            value = check_in_range(
                f.name, getattr(self, f.name), low, high, unit, "the range in which the model is tested"
            )
            object.__setattr__(self, f.name, value)

    @property
    def unsprung_mass(self) -> float:
        """Total unsprung mass m1 + m31 + m32 + m33 [kg]."""
        return self.m1 + self.m31 + self.m32 + self.m33

    def with_overrides(self, overrides: Mapping[str, float]) -> VehicleParameters:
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
            raise ValueError(f"unknown vehicle parameter {unknown[0]!r}; known: {', '.join(sorted(known))}")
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
