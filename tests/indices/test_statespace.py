"""iwmlib.indices.statespace: the state-space route and its verdict."""

import pytest

import iwmlib as iwm
from iwmlib.indices.statespace import state_space_indices, state_space_report

DESIGNS = [iwm.Design(), iwm.Design(strut=iwm.absorber("III-4", k=3e4, c=4e3, b=200.0))]


@pytest.mark.parametrize("design", DESIGNS, ids=["benchmark", "inerter-strut"])
def test_the_route_vouches_for_ordinary_designs_and_agrees(design):
    model, road = iwm.iwm_model(), iwm.Road()
    report = state_space_report(design, model, road)
    assert report.reliable, report.reason
    polynomial = iwm.evaluate(design, model, road)
    for name in ("J1", "J3", "Jm"):
        assert getattr(report.indices, name) == pytest.approx(getattr(polynomial, name), rel=1e-8)


def test_indices_are_the_reports():
    model, road = iwm.iwm_model(), iwm.Road()
    assert state_space_indices(DESIGNS[0], model, road) == state_space_report(DESIGNS[0], model, road).indices
