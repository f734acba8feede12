"""Names, labels, units and defaults that every layer shares.

One place for what used to be written out by hand in many modules: the
absorber locations and their symbols, the outputs of a model, the
performance indices with their SI and display units, the element
symbols with their units, and the paper's default road.

Values are always stored and computed in SI units; a display unit only
changes how a number is shown (:meth:`Quantity.display`).

>>> round(INDICES["Jm"].display(2.2648703818e-06), 6)
2.26487
>>> INDICES["Jm"].display_unit
'µm'
>>> SLOT_SYMBOLS["rotor_bush"]
'Y'
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = [
    "SLOTS",
    "SLOT_SYMBOLS",
    "SLOT_NAMES",
    "Quantity",
    "INDICES",
    "INDEX_NAMES",
    "OBJECTIVES",
    "OUTPUTS",
    "ELEMENT_UNITS",
    "ELEMENT_NAMES",
    "DEFAULT_SPEED_KMH",
    "DEFAULT_KAPPA",
    "KMH",
    "index_label",
    "percent_change",
    "ELEMENT_RANGE",
    "MASS_RANGE",
    "STIFFNESS_RANGE",
    "SPEED_RANGE",
    "KAPPA_RANGE",
    "RIDE_INDICES",
]

#: Absorber locations, in the order used throughout the project.
SLOTS: tuple[str, ...] = ("strut", "stator_bush", "rotor_bush")
#: The paper's symbol for the network at each location.
SLOT_SYMBOLS: dict[str, str] = {"strut": "H", "stator_bush": "G", "rotor_bush": "Y"}
#: Plain-language name of each location.
SLOT_NAMES: dict[str, str] = {"strut": "strut", "stator_bush": "stator bush", "rotor_bush": "rotor bush"}

#: Speed of the paper's road [km/h].
DEFAULT_SPEED_KMH: float = 60.0
#: Roughness of the paper's road [m^3/cycle].
DEFAULT_KAPPA: float = 5e-7
#: One km/h in m/s.
KMH: float = 1.0 / 3.6


@dataclass(frozen=True)
class Quantity:
    """A computed quantity: its name, what it is, and its units.

    Parameters
    ----------
    name : str
        Key used in records and results (``"Jm"``).
    label : str
        What it is, in words (``"gap deformation, 0-25 Hz (Eq. 6)"``).
    unit : str
        SI unit of stored values (``"m"``).
    display_unit : str
        Unit in which tables and figures show it (``"µm"``).
    scale : float
        ``display value = scale * SI value`` (1e6 for µm).
    tex : str
        Symbol in TeX (``"J_m"``).
    ascii_unit : str
        ``display_unit`` in plain ASCII, for terminals (``"um"``).
    """

    name: str
    label: str
    unit: str
    display_unit: str
    scale: float = 1.0
    tex: str = ""
    ascii_unit: str = ""

    def display(self, value: float) -> float:
        """``value`` [SI] in the display unit."""
        return value * self.scale

    @property
    def header(self) -> str:
        """Column header such as ``$J_m$ [µm]``."""
        return f"${self.tex}$ [{self.display_unit}]"


#: The performance indices (paper Eqs. 4-6, A9).
INDICES: dict[str, Quantity] = {
    "J1": Quantity("J1", "body acceleration", "m/s^2", "m/s²", 1.0, "J_1", "m/s^2"),
    "J3": Quantity("J3", "tyre load", "N", "N", 1.0, "J_3", "N"),
    "Jm": Quantity("Jm", "gap deformation, 0-25 Hz (Eq. 6)", "m", "µm", 1e6, "J_m", "um"),
    "Jm_H2": Quantity("Jm_H2", "gap deformation, full band (Eq. A9)", "m", "µm", 1e6, r"J_{m,H_2}", "um"),
    "J1_Wk": Quantity("J1_Wk", "body acceleration, Wk weighted", "m/s^2", "m/s²", 1.0, r"J_{1,W_k}", "m/s^2"),
    "J2": Quantity("J2", "strut deflection (suspension working space)", "m", "mm", 1e3, "J_2", "mm"),
}
#: Index names, in display order.
INDEX_NAMES: tuple[str, ...] = tuple(INDICES)
#: Indices an optimisation can minimise.
OBJECTIVES: tuple[str, ...] = ("J1", "J3", "Jm", "Jm_H2", "J1_Wk", "J2")
#: The ride-engineering indices (computed where asked: :class:`~iwmlib.indices.BatchEvaluator`'s ``with_ride``).
RIDE_INDICES: tuple[str, ...] = ("J1_Wk", "J2")

#: Outputs of a model's realisation (response to road velocity), with units.
OUTPUTS: dict[str, Quantity] = {
    "acceleration": Quantity("acceleration", "body acceleration", "m/s^2", "m/s²", 1.0, r"\ddot x_2", "m/s^2"),
    "tyre_force": Quantity("tyre_force", "dynamic tyre load", "N", "N", 1.0, r"k_1(x_1 - x_0)", "N"),
    "gap": Quantity("gap", "gap deformation", "m", "µm", 1e6, r"x_{33} - x_{32}", "um"),
    "deflection": Quantity("deflection", "strut deflection", "m", "mm", 1e3, r"x_2 - x_{31}", "mm"),
}

#: Unit of each network element symbol: stiffness, damping, inertance.
ELEMENT_UNITS: dict[str, str] = {"k": "N/m", "c": "N s/m", "b": "kg", "kp": "N/m", "cp": "N s/m"}
#: Name of each network element symbol (kp, cp: the parasitic elements of a non-ideal inerter).
ELEMENT_NAMES: dict[str, str] = {
    "k": "stiffness",
    "c": "damping",
    "b": "inertance",
    "kp": "parasitic stiffness",
    "cp": "parasitic damping",
}


#: Accepted ranges of inputs (SI). Outside them the float evaluation is not tested, so values
#: there are refused with a message rather than risk a wrong number.
ELEMENT_RANGE: tuple[float, float] = (1e-6, 1e12)  # network element values k [N/m], c [N s/m], b [kg]
MASS_RANGE: tuple[float, float] = (1e-2, 1e5)  # vehicle masses [kg]
STIFFNESS_RANGE: tuple[float, float] = (1.0, 1e12)  # vehicle stiffnesses [N/m]
SPEED_RANGE: tuple[float, float] = (1e-3, 1e3)  # vehicle speed [m/s]
KAPPA_RANGE: tuple[float, float] = (1e-12, 1e-2)  # road roughness [m^3/cycle]


def index_label(name: str) -> str:
    """``$J_m$`` for ``"Jm"``: the TeX symbol of an index, in math mode.

    Parameters
    ----------
    name : str
        Index name, a key of :data:`INDICES` (``"J1"``, ``"J3"``, ``"Jm"``,
        ``"Jm_H2"``, ``"J1_Wk"``, ``"J2"``).

    Returns
    -------
    str
        The label, e.g. for a plot axis.

    Examples
    --------
    >>> index_label("Jm_H2")
    '$J_{m,H_2}$'
    """
    return f"${INDICES[name].tex}$"


def percent_change(value, reference):
    """Change of ``value`` against ``reference`` [%]: ``100 (value / reference - 1)``.

    The one formula of every change the project reports: a record's
    ``improvement`` of each index against the default design, a worst case
    against its optimum, a bound against a layout. Computed as a ratio
    first, so that equal inputs give bit-equal changes wherever they are
    computed.

    Parameters
    ----------
    value : float or ndarray
        The index (or quantity) of the design [any unit].
    reference : float or ndarray
        The same quantity of the reference design [same unit], nonzero.

    Returns
    -------
    float or ndarray
        The change [%]; negative where ``value`` is smaller.

    Examples
    --------
    >>> round(percent_change(1.2, 1.5), 12)
    -20.0
    >>> percent_change(3.0, 2.0)
    50.0
    """
    return 100.0 * (value / reference - 1.0)
