"""iwmlib.book.plots.labels: the short text of a design."""

import iwmlib as iwm
from iwmlib.book.plots import design_label


def test_design_labels():
    assert design_label(iwm.Design()) == "H: I-1, G: I-1, Y: I-1"
