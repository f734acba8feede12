"""Figures of the ``robustness`` study (chapter 13): the headline changes over the drawn vehicles.

Re-exported by :mod:`iwmlib.book.plots` (``plots.plot_robustness``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ...quantities import INDICES

__all__ = ["plot_robustness"]


def plot_robustness(
    distributions: Sequence[Mapping],
    changes: Mapping[str, Mapping[str, Sequence[float]]],
    base: Mapping[str, float | None],
    paper: Mapping[str, float | None],
    figsize=None,
):
    """Box plots of each headline change [%] over the drawn vehicles, all draws and the Eq. 7-consistent ones.

    Parameters
    ----------
    distributions : sequence of dict
        :func:`iwmlib.studies.records.robust_distributions` (panel order and indices).
    changes : mapping
        Headline -> {"all draws": changes [%], "Eq. 7-consistent": changes [%]}.
    base, paper : mapping of str to float or None
        Headline -> change [%] of the base vehicle in its own study, and the paper's.

    Returns
    -------
    matplotlib Figure
        One panel per headline; every draw a dot over its box, the base vehicle and the paper as lines.
    """
    import matplotlib.pyplot as plt

    n = len(distributions)
    fig, axes = plt.subplots(1, n, figsize=figsize or (3.1 * n, 3.6), squeeze=False)
    rng = np.random.default_rng(0)  # horizontal jitter of the dots only
    for ax, dist in zip(axes[0], distributions):
        headline = dist["headline"]
        groups = [(label, np.asarray(values, dtype=float)) for label, values in changes[headline].items()]
        shown = [(label, v) for label, v in groups if v.size]
        if shown:
            ax.boxplot([v for _, v in shown], widths=0.5, showfliers=False)
            for i, (_, v) in enumerate(shown, start=1):
                ax.plot(i + rng.uniform(-0.12, 0.12, v.size), v, ".", color="tab:blue", ms=4, alpha=0.7)
            ax.set_xticks(range(1, len(shown) + 1), [f"{label}\n(n = {v.size})" for label, v in shown], fontsize=8)
        if base.get(headline) is not None:
            ax.axhline(base[headline], color="k", lw=1.2, label="base vehicle, its study")
        if paper.get(headline) is not None:
            ax.axhline(paper[headline], color="tab:red", ls="--", lw=1.2, label="paper")
        ax.set_title(f"{headline}", fontsize=10)
        ax.set_ylabel(f"change of ${INDICES[dist['index']].tex}$ [%]")
        if ax is axes[0][0] and ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    fig.tight_layout()
    return fig
