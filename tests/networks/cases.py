"""Element values and complex frequencies the networks tests share."""

import numpy as np

from iwmlib.networks import LAYOUTS, symbols

#: Three element-value sets: stiffness [N/m], damping [N s/m], inertance [kg], far apart in scale.
VALUES = [dict(k=2e4, c=3e3, b=150.0), dict(k=3e6, c=40.0, b=2.5), dict(k=120.0, c=8e4, b=9e3)]
#: Complex frequencies s [rad/s], on and off the imaginary axis.
S = np.array([0.3j, 2.0 + 5j, 40j, -1.0 + 300j, 5e3j])


def layout_values(layout, vals):
    """The values of ``vals`` that the layout ``layout`` has."""
    return {sym: vals[sym] for sym in symbols(LAYOUTS[layout])}
