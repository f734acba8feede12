"""Budgets and layout subsets of the study profiles: ``quick`` (tests, CI) and ``full`` (the book)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from ..networks import LAYOUTS
from ..optimise.problem import Budget
from .records import PARETO_STRUT, STAGE_REFINE, STAGE_SCREEN, STAGE_SHORTLIST

__all__ = [
    "PROFILES",
    "PROFILE_SETTINGS",
    "Profile",
    "Stage",
    "RobustnessSettings",
    "ROBUSTNESS_SETTINGS",
    "check_layouts",
]

#: Profiles: ``quick`` (tests, CI) and ``full`` (the book).
PROFILES: tuple[str, ...] = ("quick", "full")


@dataclass(frozen=True)
class Stage:
    """One stage of a study with many layout combinations.

    The first stage optimises every combination; each later stage takes,
    per objective, the best ``keep`` of the previous stage, and also every
    one whose objective is within ``tolerance`` (relative) of the best of
    the previous stage, at most ``cap`` in all; it starts from their
    previous optima.

    Parameters
    ----------
    name : str
        Stage label of the records (``"screen"``, ``"shortlist"``, ``"refine"``).
    budget : Budget
        Budget of each optimisation of the stage.
    keep : int, optional
        Best combinations taken from the previous stage (None: all; the first stage).
    tolerance : float
        Also take those within this relative distance of the best (0.005 = 0.5 %).
    cap : int, optional
        At most this many per objective.
    """

    name: str
    budget: Budget
    keep: int | None = None
    tolerance: float = 0.0
    cap: int | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.budget, Budget):
            raise ValueError(f"stage {self.name!r}: budget must be a Budget, got {self.budget!r}")
        for name in ("keep", "cap"):
            value = getattr(self, name)
            if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 1):
                raise ValueError(f"stage {self.name!r}: {name} must be a positive integer or None, got {value!r}")
        if not (isinstance(self.tolerance, (int, float)) and 0.0 <= self.tolerance < float("inf")):
            raise ValueError(f"stage {self.name!r}: tolerance must be a finite number >= 0, got {self.tolerance!r}")


@dataclass(frozen=True)
class Profile:
    """Budgets and layout subsets of a profile.

    Parameters
    ----------
    layouts : tuple of str
        Layouts tried at each location.
    budget : Budget
        Budget of a full optimisation (the studies without stages).
    pair_stages : tuple of Stage
        Stages of the bush pairs of ``bushes``.
    all_stages : tuple of Stage
        Stages of the strut-and-bushes combinations of ``all``.
    relaxations : tuple of float or None
        Jm relaxations of the ``relaxation`` study (None: constraint removed).
    grid : int
        Grid points per axis of the ``sensitivity`` study.
    spread : float
        Relative variation of damping and inertance in ``sensitivity`` (0.2 = +-20 %).
    front_points : int
        Epsilon-constraint points of each front of the ``pareto`` study (besides its two ends).
    front_budgets : mapping of str to Budget
        Budget of those points, per design set of the ``pareto`` study
        (``"all parameters"``, ``"strut"``; each point starts from the front's
        two ends and the single-objective optimum); ``budget`` where a set
        is not named.
    """

    layouts: tuple[str, ...]
    budget: Budget
    pair_stages: tuple[Stage, ...]
    all_stages: tuple[Stage, ...]
    relaxations: tuple
    grid: int
    spread: float = 0.2
    front_points: int = 8
    front_budgets: Mapping[str, Budget] = field(default_factory=dict, hash=False)


_QUICK_BUDGET = Budget(population=6, generations=25, local_evaluations=300, local_starts=1)
_FULL_BUDGET = Budget(population=15, generations=150, local_evaluations=3000, local_starts=2)

#: Settings of each profile.
PROFILE_SETTINGS: dict[str, Profile] = {
    "quick": Profile(
        layouts=("I-1", "III-3", "III-4"),
        budget=_QUICK_BUDGET,
        pair_stages=(
            Stage(STAGE_SCREEN, Budget(population=4, generations=8, local_evaluations=100, local_starts=1)),
            Stage(STAGE_REFINE, _QUICK_BUDGET, keep=1),
        ),
        all_stages=(
            Stage(STAGE_SCREEN, Budget(population=3, generations=4, local_evaluations=100, local_starts=1)),
            Stage(STAGE_REFINE, _QUICK_BUDGET, keep=1),
        ),
        relaxations=(0.0, 0.5, 1.0, None),
        grid=5,
    ),
    "full": Profile(
        layouts=tuple(LAYOUTS),
        budget=_FULL_BUDGET,
        pair_stages=(
            Stage(STAGE_SCREEN, Budget(population=6, generations=25, local_evaluations=600, local_starts=2)),
            Stage(STAGE_REFINE, _FULL_BUDGET, keep=8),
        ),
        all_stages=(
            # 300 local evaluations from one start: the same refined optima as 600 from two, for 2/3 of the CPU
            # (benchmarks/results/budgets-full.json, site all-screen)
            Stage(STAGE_SCREEN, Budget(population=3, generations=8, local_evaluations=300, local_starts=1)),
            # J3 of the best strut with any bush pair screens within ~0.2 %: keep that whole band
            Stage(
                STAGE_SHORTLIST,
                Budget(population=8, generations=60, local_evaluations=3000, local_starts=2),
                keep=8,
                tolerance=0.005,
                cap=96,
            ),
            Stage(STAGE_REFINE, _FULL_BUDGET, keep=8),
        ),
        relaxations=tuple(round(0.05 * i, 2) for i in range(21)) + (None,),
        grid=21,
        front_points=30,
        # the strut's fronts: the hypervolume of the full budget's at a quarter of the CPU (site pareto)
        front_budgets={PARETO_STRUT: Budget(population=4, generations=20, local_evaluations=1500, local_starts=1)},
    ),
}


# --------------------------------------------------------------------------
# the ``robustness`` study (beyond the paper)


@dataclass(frozen=True)
class RobustnessSettings:
    """Vehicle counts and budgets of the ``robustness`` study in one profile.

    Every optimisation of a drawn vehicle starts from the base vehicle's
    optimum of the same layouts (its ``bushes`` and ``all`` studies), so
    budgets much smaller than those of the base studies suffice.

    Parameters
    ----------
    vehicles : int
        Random draws (besides the base vehicle).
    consistent : int
        Further draws of the same stream kept because they reproduce Eq. 7 at two digits.
    candidates : int
        At most this many further draws are tried to find them.
    damper : Budget
        Both damper bushes for Jm.
    pair_screen : Budget
        Each (G, Y) bush layout pair for Jm.
    pair_refine : Budget
        The best ``refine_pairs`` screened pairs of each vehicle.
    refine_pairs : int
        Pairs refined per vehicle.
    shortlist : int or None
        Pairs screened per drawn vehicle: the base vehicle's best ones (None: every pair).
    full_screen_draws : int
        The first random draws screen every pair nonetheless (a check of the shortlist).
    all_parameters : Budget
        Strut and both bushes (the base vehicle's best layouts) for J1 and for J3.
    all_refine : int
        Per objective, the vehicles with the smallest all-parameter gains re-optimised again ...
    all_refine_budget : Budget
        ... with this budget (the lower tail is where a small budget falls short most).
    span : float
        Relative half-width of the draws (0.15 = +-15 %).
    """

    vehicles: int
    consistent: int
    candidates: int
    damper: Budget
    pair_screen: Budget
    pair_refine: Budget
    refine_pairs: int
    shortlist: int | None
    full_screen_draws: int
    all_parameters: Budget
    all_refine: int
    all_refine_budget: Budget
    span: float = 0.15


#: Settings of the ``robustness`` study in each profile.
ROBUSTNESS_SETTINGS: dict[str, RobustnessSettings] = {
    "quick": RobustnessSettings(
        vehicles=3,
        consistent=1,
        candidates=1000,
        damper=Budget(population=2, generations=4, local_evaluations=80, local_starts=1),
        pair_screen=Budget(population=1, generations=2, local_evaluations=40, local_starts=1),
        pair_refine=Budget(population=2, generations=4, local_evaluations=80, local_starts=1),
        refine_pairs=1,
        shortlist=4,
        full_screen_draws=1,
        all_parameters=Budget(population=1, generations=3, local_evaluations=80, local_starts=1),
        all_refine=1,
        all_refine_budget=Budget(population=2, generations=4, local_evaluations=100, local_starts=1),
    ),
    "full": RobustnessSettings(
        vehicles=50,
        consistent=12,
        candidates=20000,
        damper=Budget(population=4, generations=20, local_evaluations=300, local_starts=1),
        pair_screen=Budget(population=1, generations=4, local_evaluations=150, local_starts=1),
        pair_refine=Budget(population=6, generations=30, local_evaluations=1500, local_starts=2),
        refine_pairs=2,
        shortlist=8,
        full_screen_draws=4,
        all_parameters=Budget(population=6, generations=40, local_evaluations=3000, local_starts=2),
        all_refine=6,
        all_refine_budget=_FULL_BUDGET,
    ),
}


def check_layouts(layouts: Sequence[str] | None, profile: Profile) -> tuple[str, ...]:
    """The layouts a run tries at each location: ``layouts`` checked, or the profile's subset.

    Parameters
    ----------
    layouts : sequence of str or None
        Layout names (of :data:`iwmlib.networks.LAYOUTS`; repeats dropped, order kept), or None for the
        profile's own subset.
    profile : Profile
        The run's profile.

    Returns
    -------
    tuple of str

    Raises
    ------
    ValueError
        For a string, a non-sequence, an empty sequence or an unknown layout name.

    Examples
    --------
    >>> check_layouts(["III-3", "I-1", "III-3"], PROFILE_SETTINGS["quick"])
    ('III-3', 'I-1')
    """
    if layouts is None:
        return profile.layouts
    if isinstance(layouts, str) or not isinstance(layouts, Iterable):
        raise ValueError(f"layouts must be a sequence of layout names, got {layouts!r}")
    names = tuple(dict.fromkeys(layouts))
    if not names:
        raise ValueError("layouts must name at least one layout")
    for name in names:
        if name not in LAYOUTS:
            raise ValueError(f"unknown layout {name!r}; known: {', '.join(LAYOUTS)}")
    return names
