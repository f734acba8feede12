"""The paper's optimisation studies (Secs. 3-5), cached, verified, resumable and parallel.

=================  ==========================================================  ==========
study              what                                                        paper
=================  ==========================================================  ==========
``bushes``         minimise Jm over the bushes (J1, J3 constrained): damper    Sec. 3.1,
                   bushes (G only, Y only, both), every layout for G alone     Tables 2-3
                   and Y alone, and every (G, Y) pair
``jm_all``         the three best bush pairs, each with every strut layout,    Sec. 3.2,
                   all parameters at once, for Jm                              Table 4
``strut``          every strut layout, damper bushes, for J1 and for J3        Sec. 4.1,
                                                                               Table 5
``relaxation``     the best strut layout for J1 and for J3, the Jm limit       Sec. 4.2,
                   raised 0 %, 5 %, ..., 100 %, and removed                    Figure 5
``all``            strut and both bushes at once, for J1 and for J3            Sec. 4.3,
                                                                               Table 6
``fullband``       beyond the paper: the ``bushes`` and ``jm_all`` studies     --
                   (a) minimising the full-band gap Jm_H2 with J1, J3 held,
                   (b) minimising Jm with J1, J3 and Jm_H2 held
``pareto``         beyond the paper: J1-Jm, J3-Jm, J1-J3 fronts (third index   --
                   held) of all parameters and of the strut alone, by the
                   epsilon-constraint method
``passive_bound``  beyond the paper: the best positive-real biquadratic        --
                   admittance at the bushes (Jm), the strut (J1, J3) and all
                   three locations (J1, J3): what any passive network of
                   degree <= 2 can do, against the best three-element layout
``sensitivity``    damping and inertance of the best designs varied +-20 %     Sec. 5,
                   on a grid, stiffness fixed (options: any one or two         Figs. 6-7
                   elements, any span)
``robustness``     beyond the paper: the headline optima (damper bushes, best  --
                   bush pair, all parameters for J1 and J3) re-found for
                   vehicles drawn around the reconstructed Table 1
``practical``      beyond the paper: the headlines under inertance caps, the   --
                   working space held, with non-ideal inerters
=================  ==========================================================  ==========

Where a study has many layout combinations (the bush pairs of ``bushes``,
the strut-and-bush triples of ``all``), every combination is first
*screened* with a small budget and the best few are *refined* with the full
budget (``all`` has a ``shortlist`` stage in between, which takes every
combination that screened close to the best); every stage is recorded
(``stage``), so no combination is skipped unseen. Later studies start some
members of their initial populations from earlier optima (recorded as
``start_points``): e.g. ``all`` starts from the ``strut`` optimum of its
strut layout combined with the ``bushes`` optimum of its bush pair.

Modules, lowest first: :mod:`~iwmlib.studies.schema` (the record types and
their JSON form), :mod:`~iwmlib.studies.records` (the queries on them), :mod:`~iwmlib.studies.profiles` (budgets),
:mod:`~iwmlib.studies.store` (result files keyed by their inputs),
:mod:`~iwmlib.studies.engine` (tasks, cache, parallel runs),
:mod:`~iwmlib.studies.summary` (summary rows), :mod:`~iwmlib.studies.common`
(the :class:`~iwmlib.studies.common.Study` type and shared helpers), one
module per study (:mod:`~iwmlib.studies.bushes`, :mod:`~iwmlib.studies.jm_all`,
:mod:`~iwmlib.studies.strut`, :mod:`~iwmlib.studies.relaxation`,
:mod:`~iwmlib.studies.all`, :mod:`~iwmlib.studies.sensitivity`,
:mod:`~iwmlib.studies.fullband`, :mod:`~iwmlib.studies.pareto`,
:mod:`~iwmlib.studies.passive_bound`, :mod:`~iwmlib.studies.robustness`,
:mod:`~iwmlib.studies.practical`) and :mod:`~iwmlib.studies.catalogue` (the
registry, :func:`run_study`, :func:`load_study`).
"""

from .catalogue import (
    CATALOGUE,
    PAPER_STUDIES,
    STUDIES,
    RunSpec,
    Study,
    load_study,
    result_path,
    run_inputs,
    run_study,
    study_closure,
    summarise,
)
from .engine import CacheMismatchWarning, merge_warnings
from .profiles import PROFILE_SETTINGS, PROFILES, Profile, Stage
from .records import (
    best,
    best_by_pair,
    best_damper,
    best_pair,
    best_single,
    case_label,
    find_best,
    layouts_of,
    optimised_slots,
    relaxation_curve,
    relaxation_reach,
)
from .store import list_runs
from .summary import format_summary

__all__ = [
    "CATALOGUE",
    "CacheMismatchWarning",
    "PROFILES",
    "PROFILE_SETTINGS",
    "Profile",
    "STUDIES",
    "PAPER_STUDIES",
    "RunSpec",
    "Stage",
    "Study",
    "best",
    "best_by_pair",
    "best_damper",
    "best_pair",
    "best_single",
    "case_label",
    "find_best",
    "format_summary",
    "layouts_of",
    "list_runs",
    "load_study",
    "merge_warnings",
    "study_closure",
    "optimised_slots",
    "relaxation_curve",
    "relaxation_reach",
    "result_path",
    "run_inputs",
    "run_study",
    "summarise",
]
