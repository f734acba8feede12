"""iwmlib.book.plots: the book's figures and the responses they draw."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import iwmlib as iwm  # noqa: E402
from iwmlib.book.plots import design_label, draw_layouts, frequency_responses  # noqa: E402
from iwmlib.networks import LAYOUTS  # noqa: E402
from iwmlib.realisation import state_space  # noqa: E402


def test_gains_from_displacement_are_omega_times_the_velocity_gains():
    model, f = iwm.iwm_model(), np.array([0.5, 2.0, 11.0])
    gains = frequency_responses(model, None, f)
    ss = state_space(model, iwm.Design())
    velocity = ss.frequency_response(2 * np.pi * f)  # per road velocity
    for name in ("acceleration", "tyre_force", "gap"):
        row = ss.outputs.index(name)
        np.testing.assert_allclose(gains[name], 2 * np.pi * f * np.abs(velocity[row]), rtol=1e-9)


def test_every_layout_is_drawn():
    fig = draw_layouts()
    try:
        assert len(fig.axes) == len(LAYOUTS)
    finally:
        plt.close(fig)


def test_design_labels():
    assert design_label(iwm.Design()) == "H: I-1, G: I-1, Y: I-1"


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
