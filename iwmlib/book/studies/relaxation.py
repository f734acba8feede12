"""Figures of the ``relaxation`` study (chapter 5): the paper's Figure 5.

Re-exported by :mod:`iwmlib.book.plots` (``plots.plot_relaxation``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

__all__ = ["plot_relaxation"]


def plot_relaxation(records: Sequence[Mapping], paper: Mapping[str, float | None] | None = None, figsize=None):
    """Change of J1 and J3 against the relaxation of the Jm limit (the paper's Figure 5).

    Parameters
    ----------
    records : sequence of dict
        Records of the ``relaxation`` study (objective J1 or J3, ``relaxation``
        0 ... 1 or None for the constraint removed).
    paper : mapping, optional
        ``{"J1": percent, "J3": percent}``: the paper's largest improvements,
        drawn as dotted lines.

    Returns
    -------
    matplotlib Figure
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=figsize or (9.0, 3.9))
    for ax, objective, letter in zip(axes, ("J1", "J3"), "ab"):
        recs = [r for r in records if r.get("objective") == objective]
        finite = sorted((r for r in recs if r["relaxation"] is not None), key=lambda r: r["relaxation"])
        x = [100 * r["relaxation"] for r in finite]
        y = [r["improvement"][objective] for r in finite]
        ax.plot(x, y, "o-", color="C0", label="Jm limit relaxed")
        removed = [r for r in recs if r["relaxation"] is None]
        if removed:
            ax.axhline(removed[0]["improvement"][objective], color="C1", ls="--", label="Jm constraint removed")
        if paper and paper.get(objective) is not None:
            ax.axhline(paper[objective], color="C3", ls=":", label="paper, largest change")
        sym = f"$J_{objective[1:]}$"
        ax.set_xlabel("relaxation of the $J_m$ limit [% above the default]")
        ax.set_ylabel(f"change of {sym} from the default [%]")
        ax.set_title(f"({letter}) {sym} optimised")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=9)
    fig.tight_layout()
    return fig
