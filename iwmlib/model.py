"""Lumped-mass vehicle models and the design (absorber per location) fitted to them.

Three models are built from the same machinery (the paper's Figure 3):

* :func:`iwm_model`: the five-mass in-wheel-motor model of Eq. 1 / Eq. 3,
  masses m1 (tyre, rim), m2 (body), m31 (hub), m32 (stator), m33 (rotor);
  strut k2 + H(s) between m2 and m31, stator bush k31 + G(s) between m31 and
  m32, rotor bush k32 + Y(s) between m33 and m1, bearings k41 (m1-m31) and
  k42 (m32-m33), tyre k1 between the road and m1.
* :func:`three_mass_model`: the traditional IWM model, stator fixed to the hub
  and rotor fixed to the rim (the bushes rigid): wheel m1 + m33 and hub
  m31 + m32 joined by both bearings k41 + k42, body m2 on the strut.
* :func:`quarter_car_model`: body m2 on strut k2 + H(s) over one unsprung mass
  m1 + m31 + m32 + m33 on the tyre k1.

The input of every realisation is the road *velocity* [m/s] (white noise
for a random road, Appendix B). States are the mass displacements relative
to the road [m], the mass velocities [m/s] and the internal states of the
absorber networks.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import TypedDict

import numpy as np

from .networks import Absorber, AbsorberRecord, absorber, parse_absorber_spec
from .parameters import VehicleParameters
from .quantities import SLOTS

__all__ = [
    "Link",
    "LumpedModel",
    "Design",
    "DesignRecord",
    "iwm_model",
    "three_mass_model",
    "quarter_car_model",
    "MODELS",
    "build_model",
]


@dataclass(frozen=True)
class Link:
    """A connection between two masses.

    Parameters
    ----------
    a, b : int
        Indices of the two masses.
    stiffness : float
        Fixed spring in the connection [N/m].
    slot : str or None
        Absorber location whose network acts in parallel, or None.
    """

    a: int
    b: int
    stiffness: float
    slot: str | None = None


@dataclass(frozen=True)
class LumpedModel:
    """A chain/loop of masses on one tyre spring, with absorber slots.

    Parameters
    ----------
    name : str
        Model name.
    node_names : tuple of str
        Name of each mass.
    masses : tuple of float
        Masses [kg].
    links : tuple of Link
        Springs and absorber slots between masses.
    tyre_node : int
        Mass in contact with the road through the tyre spring.
    tyre_stiffness : float
        Tyre stiffness k1 [N/m].
    body_node : int
        Mass whose acceleration is J1's output (the sprung mass).
    gap_nodes : tuple of int or None
        (stator, rotor): the gap deformation is x_rotor - x_stator [m];
        None if the model has no motor gap.
    """

    name: str
    node_names: tuple
    masses: tuple
    links: tuple
    tyre_node: int
    tyre_stiffness: float
    body_node: int
    gap_nodes: tuple | None = None

    @property
    def n_masses(self) -> int:
        """Number of masses."""
        return len(self.masses)

    @property
    def slots(self) -> tuple[str, ...]:
        """Absorber locations of this model, in :data:`SLOTS` order."""
        present = {link.slot for link in self.links if link.slot}
        return tuple(s for s in SLOTS if s in present)

    @property
    def outputs(self) -> tuple[str, ...]:
        """Output names: body acceleration [m/s^2], tyre force [N], gap [m] (with a motor), strut deflection [m]."""
        base = ("acceleration", "tyre_force")
        return base + (("gap",) if self.gap_nodes is not None else ()) + ("deflection",)

    @property
    def strut_nodes(self) -> tuple[int, int]:
        """(body, hub): the masses the strut joins; the strut deflection is x_body - x_hub [m]."""
        for link in self.links:
            if link.slot == "strut":
                return (link.a, link.b) if link.a == self.body_node else (link.b, link.a)
        raise ValueError(f"model {self.name!r} has no strut")

    def incidence(self, slot: str) -> np.ndarray:
        """Vector e with e[a] = 1, e[b] = -1 for the link holding ``slot``."""
        for link in self.links:
            if link.slot == slot:
                e = np.zeros(self.n_masses)
                e[link.a], e[link.b] = 1.0, -1.0
                return e
        raise ValueError(f"model {self.name!r} has no absorber slot {slot!r}; slots: {', '.join(self.slots)}")

    @cached_property
    def mass_matrix(self) -> np.ndarray:
        """Diagonal mass matrix [kg]."""
        return np.diag(np.asarray(self.masses, dtype=float))

    @cached_property
    def stiffness_matrix(self) -> np.ndarray:
        """Stiffness of the fixed springs and the tyre [N/m] (networks excluded)."""
        K = np.zeros((self.n_masses, self.n_masses))
        for link in self.links:
            e = np.zeros(self.n_masses)
            e[link.a], e[link.b] = 1.0, -1.0
            K += link.stiffness * np.outer(e, e)
        K[self.tyre_node, self.tyre_node] += self.tyre_stiffness
        return K


def iwm_model(params: VehicleParameters | None = None) -> LumpedModel:
    """The five-mass in-wheel-motor model of the paper (Eq. 1).

    Parameters
    ----------
    params : VehicleParameters, optional
        Masses [kg] and stiffnesses [N/m]; the reconstructed Table 1 by
        default.

    Returns
    -------
    LumpedModel
        Masses m1, m2, m31, m32, m33 (in this order), with the absorber
        slots ``strut``, ``stator_bush`` and ``rotor_bush``.

    Examples
    --------
    >>> model = iwm_model()
    >>> model.node_names, model.slots
    (('m1', 'm2', 'm31', 'm32', 'm33'), ('strut', 'stator_bush', 'rotor_bush'))
    """
    p = params or VehicleParameters()
    # node order as in Eq. 1: x1, x2, x31, x32, x33
    return LumpedModel(
        name="iwm",
        node_names=("m1", "m2", "m31", "m32", "m33"),
        masses=(p.m1, p.m2, p.m31, p.m32, p.m33),
        links=(
            Link(1, 2, p.k2, "strut"),  # m2 - m31
            Link(2, 3, p.k31, "stator_bush"),  # m31 - m32
            Link(4, 0, p.k32, "rotor_bush"),  # m33 - m1
            Link(0, 2, p.k41),  # wheel bearing m1 - m31
            Link(3, 4, p.k42),  # motor bearing m32 - m33
        ),
        tyre_node=0,
        tyre_stiffness=p.k1,
        body_node=1,
        gap_nodes=(3, 4),
    )


def three_mass_model(params: VehicleParameters | None = None) -> LumpedModel:
    """The traditional three-mass IWM model (Figure 3b): rigid bushes.

    The rotor moves with the rim (wheel mass m1 + m33), the stator with the
    hub (m31 + m32); the two bearings k41 and k42 both join wheel and hub, so
    the gap deformation is the bearing deflection.

    Parameters
    ----------
    params : VehicleParameters, optional
        Masses [kg] and stiffnesses [N/m]; the reconstructed Table 1 by
        default (k31, k32 unused).

    Returns
    -------
    LumpedModel
        Masses m1 + m33, m2, m31 + m32, with the ``strut`` slot only.

    Examples
    --------
    >>> three_mass_model().masses
    (80.0, 420.0, 50.0)
    """
    p = params or VehicleParameters()
    return LumpedModel(
        name="three-mass",
        node_names=("m1+m33", "m2", "m31+m32"),
        masses=(p.m1 + p.m33, p.m2, p.m31 + p.m32),
        links=(Link(1, 2, p.k2, "strut"), Link(0, 2, p.k41 + p.k42)),
        tyre_node=0,
        tyre_stiffness=p.k1,
        body_node=1,
        gap_nodes=(2, 0),
    )


def quarter_car_model(params: VehicleParameters | None = None) -> LumpedModel:
    """The two-mass quarter car (Figure 3a) with all unsprung mass in one body.

    Parameters
    ----------
    params : VehicleParameters, optional
        Masses [kg] and stiffnesses [N/m]; the reconstructed Table 1 by
        default (only m2, the unsprung total, k1 and k2 are used).

    Returns
    -------
    LumpedModel
        Unsprung mass and body m2, with the ``strut`` slot only and no
        motor gap.

    Examples
    --------
    >>> model = quarter_car_model()
    >>> model.masses, model.slots, model.gap_nodes
    ((130.0, 420.0), ('strut',), None)
    """
    p = params or VehicleParameters()
    return LumpedModel(
        name="quarter-car",
        node_names=("unsprung", "m2"),
        masses=(p.unsprung_mass, p.m2),
        links=(Link(1, 0, p.k2, "strut"),),
        tyre_node=0,
        tyre_stiffness=p.k1,
        body_node=1,
        gap_nodes=None,
    )


#: Model builders by name (the CLI's ``--model``).
MODELS = {"iwm": iwm_model, "three-mass": three_mass_model, "quarter-car": quarter_car_model}


def build_model(name: str, params: VehicleParameters | None = None) -> LumpedModel:
    """Build the model called ``name`` (one of :data:`MODELS`).

    Parameters
    ----------
    name : {"iwm", "three-mass", "quarter-car"}
        Model name, as the CLI's ``--model``.
    params : VehicleParameters, optional
        Masses [kg] and stiffnesses [N/m]; the reconstructed Table 1 by
        default.

    Returns
    -------
    LumpedModel

    Raises
    ------
    ValueError
        For an unknown name.

    Examples
    --------
    >>> build_model("three-mass").node_names
    ('m1+m33', 'm2', 'm31+m32')
    """
    try:
        return MODELS[name](params)
    except KeyError:
        raise ValueError(f"unknown model {name!r}; known: {', '.join(MODELS)}") from None


# --------------------------------------------------------------------------
# designs


def _default(slot: str) -> Absorber:
    return absorber("I-1", c=5000.0 if slot == "strut" else 1000.0)


class DesignRecord(TypedDict):
    """JSON form of a design (:meth:`Design.as_record`): the absorber of each location."""

    strut: AbsorberRecord
    stator_bush: AbsorberRecord
    rotor_bush: AbsorberRecord


@dataclass(frozen=True)
class Design:
    """One absorber per location: strut H(s), stator bush G(s), rotor bush Y(s).

    Defaults are the paper's benchmark: a 5000 N s/m damper in the strut and
    1000 N s/m dampers in both bushes. A model uses only the slots it has
    (the quarter car and three-mass model ignore the bushes).

    Parameters
    ----------
    strut : Absorber or str, optional
        Strut network H(s), between body m2 and hub m31, in parallel with
        k2; an absorber or a ``"LAYOUT:k=..,c=..,b=.."`` string (k [N/m],
        c [N s/m], b [kg]). Default: a 5000 N s/m damper (layout I-1).
    stator_bush : Absorber or str, optional
        Stator bush network G(s), between hub m31 and stator m32, in
        parallel with k31. Default: a 1000 N s/m damper.
    rotor_bush : Absorber or str, optional
        Rotor bush network Y(s), between rotor m33 and rim m1, in parallel
        with k32. Default: a 1000 N s/m damper.

    Examples
    --------
    >>> Design(strut="I-1:c=4000").strut
    Absorber(name='I-1', tree=Damper(symbol='c'), values={'c': 4000.0})
    """

    strut: Absorber = field(default_factory=lambda: _default("strut"))
    stator_bush: Absorber = field(default_factory=lambda: _default("stator_bush"))
    rotor_bush: Absorber = field(default_factory=lambda: _default("rotor_bush"))

    def __post_init__(self) -> None:
        for slot in SLOTS:
            value = getattr(self, slot)
            if isinstance(value, str):  # "LAYOUT:k=..,c=..,b=.." as on the command line
                object.__setattr__(self, slot, parse_absorber_spec(value))
            elif not isinstance(value, Absorber):
                raise ValueError(f"{slot} must be an Absorber or a 'LAYOUT:k=..,c=..,b=..' string, got {value!r}")

    def __getitem__(self, slot: str) -> Absorber:
        if slot not in SLOTS:
            raise KeyError(slot)
        return getattr(self, slot)

    def replace(self, **absorbers: Absorber) -> Design:
        """Copy with some absorbers replaced (keyword: slot name)."""
        unknown = sorted(set(absorbers) - set(SLOTS))
        if unknown:
            raise ValueError(f"unknown absorber location {unknown[0]!r}; known: {', '.join(SLOTS)}")
        current = {slot: getattr(self, slot) for slot in SLOTS}
        current.update(absorbers)
        return Design(**current)

    def as_record(self) -> DesignRecord:
        """JSON-ready ``{slot: {"layout": ..., symbol: value}}`` (:class:`DesignRecord`)."""
        return {
            "strut": self.strut.as_record(),
            "stator_bush": self.stator_bush.as_record(),
            "rotor_bush": self.rotor_bush.as_record(),
        }
