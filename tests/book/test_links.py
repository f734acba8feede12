"""iwmlib.book.links: links that open a design in the live explorer, to the last bit."""

from __future__ import annotations

from urllib.parse import parse_qsl

import iwmlib as iwm
from iwmlib.book.links import explorer_href, explorer_link, explorer_query
from iwmlib.optimise import design_from_record


def test_a_link_carries_the_exact_design():
    record = {
        "strut": {"layout": "III-4", "b": 226.12345678901234, "k": 27000.000000000004, "c": 2300.0},
        "stator_bush": {"layout": "III-1", "k": 0.0, "c": 812.3456789012345, "b": 3.3e-05},
        "rotor_bush": {"layout": "I-1", "c": 1000.0},
    }
    query = explorer_query(record)
    specs = dict(parse_qsl(query, keep_blank_values=True))
    again = iwm.Design(**{slot: iwm.parse_absorber_spec(spec) for slot, spec in specs.items()})
    assert again == design_from_record(record)  # every value to the last bit
    assert f"b={226.12345678901234!r}" in query  # 17 significant digits where the value needs them
    assert explorer_href(record).startswith("../live-explorer.html?strut=III-4:")


def test_designs_the_explorer_cannot_show_get_no_link():
    biquadratic = iwm.Design(rotor_bush=iwm.biquadratic_absorber([1.0, 2.0, 3.0], [1.0, 1.0, 1.0]))
    nonideal = iwm.Design(rotor_bush=iwm.absorber("III-4*", b=10.0, k=1e4, c=100.0, kp=1e5, cp=10.0))
    assert explorer_query(biquadratic) is None and explorer_query(nonideal) is None


def test_the_anchor_names_the_page_and_the_design():
    html = explorer_link(iwm.Design(), text="open")
    assert html.startswith("<a ") and 'href="../live-explorer.html?strut=I-1:c=5000.0' in html and ">open</a>" in html
