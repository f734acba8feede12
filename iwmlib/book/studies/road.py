"""Tables of the road-simulation chapter (chapter 8): the designs a reader asks for, their indices, and the RMS
values of their simulations against the exact indices.

Chapter 8 runs no study of its own (it reads the ``bushes`` study's optima).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import cast

from ...indices import evaluate
from ...model import Design, LumpedModel
from ...networks import parse_absorber_spec
from ...quantities import INDICES, OUTPUTS, SLOTS
from ...road import Road
from ...spectra import rms_relative_standard_error
from ..plots.labels import design_label
from ..tables import Table, difference, fmt

__all__ = ["chosen_designs", "designs_table", "rms_table"]


def chosen_designs(designs: object, output: str = "gap") -> dict[str, Design]:
    """The default design and the designs of the chapter's ``designs`` parameter, checked.

    Parameters
    ----------
    designs : dict
        Label -> ``{location: "LAYOUT:k=..,c=..,b=.."}``; a location left out keeps its default damper.
    output : str
        The chapter's ``output`` parameter (checked: a key of :data:`~iwmlib.quantities.OUTPUTS`).

    Returns
    -------
    dict
        ``"default dampers"`` and each label -> its Design.

    Raises
    ------
    ValueError
        For an unknown output, a ``designs`` that is not a dict, or an unknown location.

    Examples
    --------
    >>> list(chosen_designs({"soft strut": {"strut": "I-1:c=2000"}}))
    ['default dampers', 'soft strut']
    """
    if output not in OUTPUTS:
        raise ValueError(f"output must be one of {', '.join(OUTPUTS)}, got {output!r}")
    if not isinstance(designs, dict):
        raise ValueError("designs must be a dict: label -> {slot: 'LAYOUT:k=..,c=..,b=..'}")
    chosen = {"default dampers": Design()}
    for label, spec in designs.items():
        unknown = sorted(set(spec) - set(SLOTS))
        if unknown:
            raise ValueError(f"design {label!r}: unknown absorber location {unknown[0]!r}; known: {', '.join(SLOTS)}")
        chosen[label] = Design().replace(**{slot: parse_absorber_spec(text) for slot, text in spec.items()})
    return chosen


def designs_table(designs: Mapping[str, Design], model: LumpedModel, road: Road) -> Table:
    """The layouts and the indices J1 [m/s²], J3 [N] and Jm [µm] of each design simulated.

    Parameters
    ----------
    designs : mapping
        Label -> Design.
    model : LumpedModel
        The vehicle model.
    road : Road
        The road.
    """
    rows = []
    for label, design in designs.items():
        ind = evaluate(design, model, road)
        rows.append(
            [label, design_label(design), fmt(ind.J1), fmt(ind.J3), fmt(INDICES["Jm"].display(cast(float, ind.Jm)))]
        )
    header = ["design", "layouts", "$J_1$ [m/s²]", "$J_3$ [N]", "$J_m$ [µm]"]
    return Table(header, rows, caption="Designs simulated", align="llrrr")


def rms_table(
    designs: Mapping[str, Design],
    responses: Mapping,
    model: LumpedModel,
    road: Road,
    duration: float,
    skip: float = 2.0,
) -> Table:
    """Each design's simulated RMS of the body acceleration, tyre load, strut deflection and gap against its exact
    index (J1, J3, J2, Jm_H2), their difference [%] and the expected scatter of the RMS (one standard error [%]).

    Parameters
    ----------
    designs : mapping
        Label -> Design.
    responses : mapping
        Label -> its simulated :class:`iwmlib.simulate.Response`.
    model : LumpedModel
        The vehicle model.
    road : Road
        The road.
    duration : float
        Length of the simulated record [s].
    skip : float
        Start-up transient left out of the RMS [s].
    """
    rows = []
    for label, design in designs.items():
        ind = evaluate(design, model, road)
        measured = responses[label].rms(skip=skip)
        rse = rms_relative_standard_error(design, model, road, duration=duration - skip)
        for key, index in (
            ("acceleration", ind.J1),
            ("tyre_force", ind.J3),
            ("deflection", ind.J2),
            ("gap", ind.Jm_H2),
        ):
            out = OUTPUTS[key]
            rows.append(
                [
                    label,
                    f"{out.label} [{out.display_unit}]",
                    fmt(out.display(cast(float, index))),
                    fmt(out.display(measured[key])),
                    difference(index, measured[key]),
                    f"±{100 * rse[key]:.1f} %",
                ]
            )
    header = ["design", "output", "index (exact)", "RMS of the simulation", "difference", "expected scatter (1σ)"]
    caption = "Simulated RMS values against the exact indices ($J_1$, $J_3$, $J_2$, $J_{m,H_2}$)"
    return Table(header, rows, caption=caption, align="llrrrr")
