"""iwmlib.book.plots.psds: time histories and PSDs."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

import iwmlib as iwm  # noqa: E402


def test_the_simulated_psds_are_drawn_against_the_analytic_ones():
    from iwmlib.book.plots import plot_simulated_psds
    from iwmlib.road import random_road
    from iwmlib.simulate import simulate

    model, road = iwm.iwm_model(), iwm.Road.from_kmh(60.0, 5e-7)
    profile = random_road(road, duration=6.0, fs=2000.0, seed=1)
    designs = {"default": iwm.Design()}
    responses = {label: simulate(d, model, profile) for label, d in designs.items()}
    fig = plot_simulated_psds(responses, designs, model, road, "gap", 2000.0, skip=1.0, f_range=(0.5, 100.0))
    try:
        psd_axis = fig.axes[1]
        assert psd_axis.get_xlim() == (0.5, 100.0)
        assert len(psd_axis.get_lines()) >= 2  # the estimate and the analytic curve
    finally:
        plt.close(fig)
