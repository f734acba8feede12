"""What an optimisation is: the problem, its bounds and budget, its limits and default values.

:class:`Problem` (the objective, the variable locations and their layouts,
the vehicle, the road and the constraints), :class:`Bounds` (the element
values' search bounds), :class:`Budget` (the effort), and the search bounds
of a biquadratic location (:data:`BIQUADRATIC_BOUNDS`); the limits of a
problem follow from the default design's indices (:func:`problem_limits`,
:func:`default_design_indices`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field
from functools import cached_property, lru_cache
from typing import Any, cast

import numpy as np

from .._validation import check_positive_finite
from ..indices import Indices, evaluate
from ..model import Design, iwm_model
from ..networks import (
    BIQUADRATIC,
    LAYOUTS,
    NONIDEAL,
    PARALLEL_SPRING_LAYOUTS,
    PARASITIC_SYMBOLS,
    layout_tree,
    symbols,
)
from ..parameters import VehicleParameters
from ..quantities import ELEMENT_RANGE, RIDE_INDICES, SLOTS
from ..quantities import INDEX_NAMES as QUANTITY_INDEX_NAMES
from ..quantities import OBJECTIVES as QUANTITY_OBJECTIVES
from ..road import Road

__all__ = [
    "OBJECTIVES",
    "METHODS",
    "INDEX_NAMES",
    "Bounds",
    "Budget",
    "DEFAULT_BUDGETS",
    "Problem",
    "default_design_indices",
    "problem_limits",
    "BIQUADRATIC_VARIABLES",
    "BIQUADRATIC_BOUNDS",
]

#: Indices that can be minimised (Jm_H2: the full-band gap deformation; J1_Wk, J2: the ride indices).
OBJECTIVES: tuple[str, ...] = QUANTITY_OBJECTIVES

#: Indices constrained by default (the paper's three; Jm_H2 only if asked, ``jm_h2_relaxation``).
_PAPER_INDICES: tuple[str, ...] = ("J1", "J3", "Jm")

#: Optimisation methods.
METHODS: tuple[str, ...] = ("fast", "paper")

#: Indices of a record, SI units: J1 [m/s^2], J3 [N], Jm [m], Jm_H2 [m], J1_Wk [m/s^2], J2 [m].
INDEX_NAMES: tuple[str, ...] = QUANTITY_INDEX_NAMES

#: Searched quantities of a biquadratic admittance (layout ``"biquadratic"``),
#: positive real by construction: the scale is fixed by d1 = 1, and
#: a1 = (sqrt(a2 d0) - sqrt(a0 d2))^2 + e with the excess e >= 0.
BIQUADRATIC_VARIABLES: tuple[str, ...] = ("a2", "a0", "d2", "d0", "e")

#: Search bounds of :data:`BIQUADRATIC_VARIABLES` (searched in log10 space), with d1 = 1:
#: a2 [kg] (inertance at high frequency), a0 [N/m] (stiffness at low frequency),
#: d2 [s], d0 [1/s], e [N s/m]. A quantity *at* its lower bound is exactly 0:
#: a coefficient that is 0 in a layout (e.g. a2 of k-(c||b), or e of every
#: three-element layout but the damper-like ones) is reached exactly, so a
#: layout optimum converted to a start point (zeros clipped to the bound)
#: is that layout, feasible wherever the layout was. Just above the bound
#: the quantity is tiny (it changes Y(j w) by about 1e-7, relative, over
#: 0.1-25 Hz). The upper bounds hold the conversions of every layout over
#: the element bounds of :class:`Bounds` (a2 = b, a0 = k, d2 = b/c or c/k,
#: d0 = k/c or c/b, e = 0 or c).
BIQUADRATIC_BOUNDS: dict[str, tuple[float, float]] = {
    "a2": (1e-6, 1e7),
    "a0": (1e-4, 1e10),
    "d2": (1e-10, 1e4),
    "d0": (1e-7, 1e8),
    "e": (1e-4, 1e8),
}

#: How the search evaluates a design the float route cannot certify (see
#: :class:`~iwmlib.indices.BatchEvaluator`): ``"reject"`` scores it as
#: infeasible; the reported optimum is re-evaluated exactly (:func:`~iwmlib.optimise.verify._verify`).
#: (Over the wide biquadratic bounds about a quarter of random designs are such;
#: deciding each exactly, ~30 ms, would dominate the search.)
SEARCH_FALLBACK = "reject"

#: What defines the search of a biquadratic location (part of its problem's cache key): its bounds, and
#: the fate of designs the float route cannot certify (see ``_Search``).
_BIQUADRATIC_SEARCH = {
    "bounds": {sym: list(pair) for sym, pair in BIQUADRATIC_BOUNDS.items()},
    "uncertified": SEARCH_FALLBACK,
    "at_lower_bound": 0.0,
}


@dataclass(frozen=True)
class Bounds:
    """Search bounds of the element values (searched in log10 space).

    Parameters
    ----------
    k : (float, float)
        Stiffness bounds [N/m].
    c : (float, float)
        Damping bounds [N s/m].
    b : (float, float)
        Inertance bounds [kg].

    Raises
    ------
    ValueError
        If a bound is not a positive finite number or low >= high.
    """

    k: tuple[float, float] = (1e2, 1e8)
    c: tuple[float, float] = (1e1, 1e6)
    b: tuple[float, float] = (1e-1, 1e5)

    def __post_init__(self) -> None:
        for sym, unit in (("k", "N/m"), ("c", "N s/m"), ("b", "kg")):
            pair = getattr(self, sym)
            if isinstance(pair, (str, bytes)) or not hasattr(pair, "__len__") or len(pair) != 2:
                raise ValueError(f"bounds of {sym} must be a pair (low, high) [{unit}], got {pair!r}")
            low = check_positive_finite(f"lower bound of {sym}", pair[0])
            high = check_positive_finite(f"upper bound of {sym}", pair[1])
            if not low < high:
                raise ValueError(f"bounds of {sym} need low < high, got ({low!r}, {high!r}) [{unit}]")
            object.__setattr__(self, sym, (low, high))

    def log10(self, symbol: str) -> tuple[float, float]:
        """(log10 low, log10 high) of element ``symbol`` ('k', 'c' or 'b')."""
        low, high = getattr(self, symbol)
        return math.log10(low), math.log10(high)

    def as_dict(self) -> dict[str, list[float]]:
        """``{"k": [low, high], "c": [...], "b": [...]}`` in SI units."""
        return {sym: list(getattr(self, sym)) for sym in ("k", "c", "b")}


def _positive_int(name: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"budget {name} must be a positive integer, got {value!r}")
    if value < 1:
        raise ValueError(f"budget {name} must be a positive integer, got {value!r}")
    return int(value)


@dataclass(frozen=True)
class Budget:
    """Effort of one optimisation (the same fields serve both methods).

    Parameters
    ----------
    population : int
        Individuals per generation per search variable: the DE population
        (``fast``) or the swarm (``paper``) has ``population * n_vars``
        members (at least 5).
    generations : int
        DE generations or PSO iterations.
    local_evaluations : int
        Evaluations allowed to the local stage in all: the SLSQP polish
        (``fast``), or pattern search and Nelder-Mead, half each (``paper``).
    local_starts : int
        Distinct candidates of the global stage that the local stage refines.

    Raises
    ------
    ValueError
        If a field is not a positive integer.
    """

    population: int = 15
    generations: int = 150
    local_evaluations: int = 3000
    local_starts: int = 2

    def __post_init__(self) -> None:
        for name in ("population", "generations", "local_evaluations", "local_starts"):
            object.__setattr__(self, name, _positive_int(name, getattr(self, name)))

    @classmethod
    def default(cls, method: str) -> Budget:
        """The default budget of ``method``."""
        _check_method(method)
        return DEFAULT_BUDGETS[method]

    def as_dict(self) -> dict[str, int]:
        """The fields as a dict."""
        return asdict(self)


#: Default budget of each method.
DEFAULT_BUDGETS: dict[str, Budget] = {
    "fast": Budget(population=15, generations=150, local_evaluations=3000, local_starts=2),
    "paper": Budget(population=15, generations=150, local_evaluations=2000, local_starts=1),
}


def _check_method(method: str) -> None:
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; use one of: {', '.join(METHODS)}")


@dataclass(frozen=True)
class Problem:
    """Minimise one index over the absorbers of some locations.

    Parameters
    ----------
    objective : {"J1", "J3", "Jm", "Jm_H2"}
        Index to minimise (Jm_H2: the full-band H2 norm of the gap
        deformation [m], whose 0-25 Hz counterpart is Jm).
    layouts : mapping of str to str
        Variable locations and their layouts, e.g.
        ``{"stator_bush": "III-2", "rotor_bush": "I-1"}``; locations are
        ``"strut"`` (H), ``"stator_bush"`` (G), ``"rotor_bush"`` (Y).
    relaxation : float or None
        The Jm limit is the default Jm times (1 + relaxation); None removes
        the Jm constraint. Only for the J1, J3 and Jm_H2 objectives (must
        be 0 for Jm). J1 and J3 limits are their default values.
    params : VehicleParameters
        Vehicle (the reconstructed Table 1 by default).
    road : Road
        Speed [m/s] and roughness [m^3/cycle].
    bounds : Bounds
        Search bounds of the element values.
    base : Design
        Absorbers of the locations not in ``layouts`` (the benchmark
        dampers by default).
    jm_h2_relaxation : float or None
        None (default): Jm_H2 is not constrained. A number: Jm_H2 is held
        at or below its default value times (1 + jm_h2_relaxation). Not
        for the Jm_H2 objective.
    limit_factors : mapping of str to float, optional
        Limits set as factors of the default value (e.g. ``{"Jm": 0.3}``:
        Jm at most 0.3 times its default), for the epsilon-constraint
        method of Pareto fronts; each index named is constrained (with
        this limit instead of the one set above), and must not be the
        objective. A very large factor frees an index in effect.
    parasitics : (float, float), optional
        Make every inerter non-ideal (:func:`~iwmlib.networks.nonideal_tree`):
        (series stiffness ``kp`` [N/m], parallel damping ``cp`` [N s/m]),
        held fixed; the search covers the ideal elements only.

    Raises
    ------
    ValueError
        For an unknown objective, location or layout, a bad relaxation or
        an empty set of locations.
    """

    objective: str
    layouts: Mapping[str, str]
    relaxation: float | None = 0.0
    params: VehicleParameters = field(default_factory=VehicleParameters)
    road: Road = field(default_factory=Road)
    bounds: Bounds = field(default_factory=Bounds)
    base: Design = field(default_factory=Design)
    jm_h2_relaxation: float | None = None
    limit_factors: Mapping[str, float] | None = None
    parasitics: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        if self.objective not in OBJECTIVES:
            raise ValueError(f"unknown objective {self.objective!r}; use one of: {', '.join(OBJECTIVES)}")
        if not isinstance(self.layouts, Mapping) or not self.layouts:
            raise ValueError("layouts must be a non-empty mapping of location to layout, e.g. {'strut': 'III-2'}")
        for slot, name in self.layouts.items():
            if slot not in SLOTS:
                raise ValueError(f"unknown absorber location {slot!r}; known: {', '.join(SLOTS)}")
            if name not in LAYOUTS and name != BIQUADRATIC:
                raise ValueError(f"unknown layout {name!r} for {slot}; known: {', '.join(LAYOUTS)}, {BIQUADRATIC}")
        object.__setattr__(self, "layouts", {slot: self.layouts[slot] for slot in SLOTS if slot in self.layouts})
        relaxation = self.relaxation
        if relaxation is not None:
            try:
                relaxation = float(relaxation)
            except (TypeError, ValueError):
                raise ValueError(f"relaxation must be a number >= 0 or None, got {self.relaxation!r}") from None
            if not math.isfinite(relaxation) or relaxation < 0:
                raise ValueError(f"relaxation must be a finite number >= 0 or None, got {self.relaxation!r}")
        if self.objective == "Jm" and relaxation != 0.0:
            raise ValueError("relaxation raises the Jm limit; it must be 0 when the objective is Jm")
        object.__setattr__(self, "relaxation", relaxation)
        jm_h2 = self.jm_h2_relaxation
        if jm_h2 is not None:
            if isinstance(jm_h2, bool) or not isinstance(jm_h2, (int, float)) or not math.isfinite(jm_h2) or jm_h2 < 0:
                raise ValueError(f"jm_h2_relaxation must be a finite number >= 0 or None, got {jm_h2!r}")
            if self.objective == "Jm_H2":
                raise ValueError("jm_h2_relaxation raises the Jm_H2 limit; it must be None when the objective is Jm_H2")
            object.__setattr__(self, "jm_h2_relaxation", float(jm_h2))
        if self.limit_factors is not None:
            if not isinstance(self.limit_factors, Mapping):
                raise ValueError(f"limit_factors must be a mapping of index to factor, got {self.limit_factors!r}")
            factors = {}
            for name, factor in self.limit_factors.items():
                if name not in INDEX_NAMES or name == self.objective:
                    raise ValueError(f"limit_factors: {name!r} is not an index other than the objective")
                if isinstance(factor, bool) or not isinstance(factor, (int, float)) or not 0 < factor < math.inf:
                    raise ValueError(f"limit_factors: the factor of {name} must be a positive finite number")
                factors[name] = float(factor)
            object.__setattr__(self, "limit_factors", {i: factors[i] for i in INDEX_NAMES if i in factors} or None)
        for name, cls in (("params", VehicleParameters), ("road", Road), ("bounds", Bounds), ("base", Design)):
            if not isinstance(getattr(self, name), cls):
                raise ValueError(f"{name} must be a {cls.__name__}, got {getattr(self, name)!r}")
        for slot in SLOTS:
            if self.base[slot].is_batch:
                raise ValueError(f"base design: {slot} must have scalar element values")
        if self.parasitics is not None:
            pair = self.parasitics
            if isinstance(pair, (str, bytes)) or not hasattr(pair, "__len__") or len(pair) != 2:
                raise ValueError(f"parasitics must be (series stiffness [N/m], parallel damping [N s/m]), got {pair!r}")
            low, high = ELEMENT_RANGE
            checked = tuple(check_positive_finite(name, v) for name, v in zip(("kp", "cp"), pair))
            if not all(low <= v <= high for v in checked):
                raise ValueError(f"parasitics must lie within {low:g} to {high:g}, got {pair!r}")
            if BIQUADRATIC in self.layouts.values():
                raise ValueError("parasitics apply to the inerters of named layouts, not to a biquadratic admittance")
            object.__setattr__(self, "parasitics", checked)

    @property
    def constraints(self) -> tuple[str, ...]:
        """Constrained indices: the other paper indices (without Jm if its limit is removed), Jm_H2 if asked,
        and any other index named in ``limit_factors`` (J1_Wk, J2)."""
        paper = tuple(i for i in _PAPER_INDICES if i != self.objective and not (i == "Jm" and self.relaxation is None))
        named = tuple(i for i in (self.limit_factors or {}) if i not in paper and i != "Jm_H2")
        jm_h2 = ("Jm_H2",) if self.jm_h2_relaxation is not None or "Jm_H2" in (self.limit_factors or {}) else ()
        ride = tuple(i for i in RIDE_INDICES if i in named)
        return tuple(i for i in _PAPER_INDICES if i in paper + named) + jm_h2 + ride

    @property
    def network_layouts(self) -> dict[str, str]:
        """The layout of each variable location as searched: with ``parasitics``, its non-ideal variant ("III-4*")."""
        if self.parasitics is None:
            return dict(self.layouts)
        out = {}
        for slot, name in self.layouts.items():
            has_inerter = name != BIQUADRATIC and "b" in symbols(LAYOUTS[name])
            out[slot] = name + NONIDEAL if has_inerter else name
        return out

    @property
    def parameter_names(self) -> tuple[str, ...]:
        """All element values of the variable locations, ``"slot.symbol"``."""
        layouts = self.network_layouts
        return tuple(f"{slot}.{sym}" for slot, name in layouts.items() for sym in symbols(layout_tree(name)))

    @property
    def fixed(self) -> dict[str, float]:
        """Element values held fixed: the parallel spring of III-1 and III-8 (0), and the parasitic elements."""
        out = {f"{slot}.k": 0.0 for slot, name in self.layouts.items() if name in PARALLEL_SPRING_LAYOUTS}
        for slot, name in self.network_layouts.items():
            if name.endswith(NONIDEAL):
                pair = cast(tuple[float, float], self.parasitics)  # a non-ideal layout only with parasitics
                out.update(dict(zip((f"{slot}.{sym}" for sym in PARASITIC_SYMBOLS), pair)))
        return out

    @cached_property
    def variables(self) -> tuple[str, ...]:
        """Searched element values, ``"slot.symbol"``.

        A biquadratic location has :data:`BIQUADRATIC_VARIABLES` (a2, a0,
        d2, d0 and the excess e; see :func:`biquadratic_values`).
        """
        fixed = self.fixed
        out: list[str] = []
        for slot, name in self.network_layouts.items():
            if name == BIQUADRATIC:
                out += [f"{slot}.{sym}" for sym in BIQUADRATIC_VARIABLES]
            else:
                out += [f"{slot}.{sym}" for sym in symbols(layout_tree(name)) if f"{slot}.{sym}" not in fixed]
        return tuple(out)

    @property
    def has_biquadratic(self) -> bool:
        """True if some location has a general biquadratic admittance."""
        return BIQUADRATIC in self.layouts.values()

    def log_bounds(self) -> np.ndarray:
        """(n_vars, 2) array of log10 bounds of :attr:`variables`."""
        out = []
        for name in self.variables:
            slot, sym = name.split(".")
            if self.layouts[slot] == BIQUADRATIC:
                low, high = BIQUADRATIC_BOUNDS[sym]
                out.append((math.log10(low), math.log10(high)))
            else:
                out.append(self.bounds.log10(sym))
        return np.array(out)

    def model(self):
        """The five-mass IWM model with these vehicle parameters (``params``)."""
        return iwm_model(self.params)

    def as_dict(self) -> dict:
        """Every input as JSON-ready data (the basis of cache keys)."""
        return {
            "objective": self.objective,
            "layouts": dict(self.layouts),
            "relaxation": self.relaxation,
            "params": self.params.as_dict(),
            "road": {"speed": self.road.speed, "kappa": self.road.kappa},
            "bounds": self.bounds.as_dict(),
            "base": self.base.as_record(),
            # only when set, so that the cache keys of the paper's problems are unchanged
            **({"jm_h2_relaxation": self.jm_h2_relaxation} if self.jm_h2_relaxation is not None else {}),
            **({"limit_factors": dict(self.limit_factors)} if self.limit_factors else {}),
            **({"parasitics": list(self.parasitics)} if self.parasitics else {}),
            **({"biquadratic": _BIQUADRATIC_SEARCH} if self.has_biquadratic else {}),
        }


def default_design_indices(params: VehicleParameters | None = None, road: Road | None = None) -> Indices:
    """Indices of the benchmark design (Eq. 7) for a vehicle and road, computed.

    The default :class:`~iwmlib.model.Design` on the five-mass IWM model,
    by the polynomial route of :func:`~iwmlib.indices.evaluate.evaluate`:
    the values the limits of a :class:`Problem` are set from.

    Parameters
    ----------
    params : VehicleParameters, optional
        Vehicle [kg, N/m]; the reconstructed Table 1 by default.
    road : Road, optional
        Speed [m/s] and roughness [m^3/cycle]; the default :class:`~iwmlib.road.Road`
        (60 km/h, 5e-7) by default.

    Returns
    -------
    Indices
        J1 [m/s^2], J3 [N], Jm and Jm_H2 [m], J1_Wk [m/s^2] and J2 [m].
    """
    return evaluate(Design(), iwm_model(params or VehicleParameters()), road or Road())


def problem_limits(problem: Problem, default: Mapping[str, float]) -> dict[str, float]:
    """The limit of each constrained index of ``problem`` [SI], from the default design's indices ``default``.

    The default values, the Jm limit raised by ``relaxation`` and the Jm_H2
    limit by ``jm_h2_relaxation``, then any ``limit_factors``.

    Parameters
    ----------
    problem : Problem
        The problem whose constraints (:attr:`Problem.constraints`) are set.
    default : mapping of str to float
        Indices of the default design, e.g. ``default_design_indices().as_dict()``:
        J1 [m/s^2], J3 [N], Jm and Jm_H2 [m], J1_Wk [m/s^2], J2 [m].

    Returns
    -------
    dict of str to float
        ``{index: limit}`` for each constrained index, in its unit.

    Examples
    --------
    >>> problem = Problem("J1", {"strut": "III-2"}, relaxation=0.1)
    >>> problem_limits(problem, {"J1": 1.5, "J3": 900.0, "Jm": 2e-6})
    {'J3': 900.0, 'Jm': 2.2e-06}
    """
    limits = {i: default[i] for i in problem.constraints}
    if "Jm" in limits and problem.relaxation is not None:
        limits["Jm"] *= 1.0 + problem.relaxation
    if "Jm_H2" in limits and problem.jm_h2_relaxation is not None:
        limits["Jm_H2"] *= 1.0 + problem.jm_h2_relaxation
    for name, factor in (problem.limit_factors or {}).items():
        limits[name] = default[name] * factor
    return limits


@lru_cache(maxsize=1024)
def _default_indices_cached(params: VehicleParameters, road: Road) -> tuple[tuple[str, float], ...]:
    default = evaluate(Design(), iwm_model(params), road)
    return tuple((i, getattr(default, i)) for i in INDEX_NAMES)


def _default_indices(params: VehicleParameters, road: Road) -> dict[str, float]:
    """Indices of the benchmark design (Eq. 7) for a vehicle and road [SI], computed once per process."""
    return dict(_default_indices_cached(params, road))
