"""iwmlib.book.explorer: the notebook explorer's controls and figure."""

import matplotlib

matplotlib.use("Agg")

import iwmlib as iwm  # noqa: E402
from iwmlib.book.explorer import design_from_controls, explorer_figure  # noqa: E402

STATE = {
    "strut_layout": "III-4",
    "strut_k": 3e4,
    "strut_c": 4e3,
    "strut_b": 200.0,
    "stator_bush_layout": "I-1",
    "stator_bush_c": 1000.0,
    "rotor_bush_layout": "I-1",
    "rotor_bush_c": 1000.0,
}


def test_the_controls_give_the_design():
    design = design_from_controls(STATE)
    assert design.strut == iwm.absorber("III-4", k=3e4, c=4e3, b=200.0)
    assert design.stator_bush == iwm.Design().stator_bush


def test_the_figure_has_gains_and_psds_and_the_table_the_indices():
    import matplotlib.pyplot as plt

    design = design_from_controls(STATE)
    fig, table = explorer_figure(design, iwm.iwm_model(), iwm.Road())
    try:
        assert len(fig.axes) >= 2
        html = table._repr_html_()
        assert f"{iwm.evaluate(design).J1:.4g}" in html
    finally:
        plt.close(fig)
