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
