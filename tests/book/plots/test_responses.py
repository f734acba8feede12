"""iwmlib.book.plots.responses: the gains from road displacement the book's response figures draw."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

import iwmlib as iwm  # noqa: E402
from iwmlib.book.plots import frequency_responses  # noqa: E402
from iwmlib.realisation import state_space  # noqa: E402


def test_gains_from_displacement_are_omega_times_the_velocity_gains():
    model, f = iwm.iwm_model(), np.array([0.5, 2.0, 11.0])
    gains = frequency_responses(model, None, f)
    ss = state_space(model, iwm.Design())
    velocity = ss.frequency_response(2 * np.pi * f)  # per road velocity
    for name in ("acceleration", "tyre_force", "gap"):
        row = ss.outputs.index(name)
        np.testing.assert_allclose(gains[name], 2 * np.pi * f * np.abs(velocity[row]), rtol=1e-9)
