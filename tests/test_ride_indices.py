"""The ride-engineering indices: J1_Wk (ISO 2631-1 Wk-weighted body acceleration) and J2 (strut deflection).

Against independent truths: the standard's table of |Wk|, numerical
quadrature of the squared frequency response (scipy.integrate.quad on the
state-space route's dense response), and the three routes against each
other on random designs.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
import scipy.integrate

import iwmlib as iwm
from iwmlib.indices import BatchEvaluator
from iwmlib.networks import LAYOUTS, symbols
from iwmlib.realisation import state_space
from iwmlib.weighting import wk_polynomials


def _quadrature(design, model, output, weighted=False):
    """(1/2 pi) int_0^inf 2 |G(j w)|^2 dw of one output, by adaptive quadrature over decades."""
    ss = state_space(model, design)
    if weighted:
        ss = ss.weighted("acceleration", *wk_polynomials())
        output = "weighted"
    row = ss.outputs.index(output)

    def g2(w):
        return abs(ss.frequency_response(np.array([w]))[row, 0]) ** 2

    total = 0.0
    edges = np.logspace(-4, 5, 28)
    for a, b in zip(edges[:-1], edges[1:]):
        total += scipy.integrate.quad(g2, a, b, limit=200, epsrel=1e-11, epsabs=0.0)[0]
    return iwm.Road().h2_scale * math.sqrt(total / math.pi)


@pytest.mark.parametrize(
    "design",
    [iwm.Design(), iwm.Design(strut=iwm.absorber("III-4", b=200.0, k=3e4, c=4e3))],
    ids=["benchmark", "inerter-strut"],
)
def test_ride_indices_are_the_quadrature_of_their_responses(design):
    model = iwm.iwm_model()
    got = iwm.evaluate(design, model)
    assert got.J2 == pytest.approx(_quadrature(design, model, "deflection"), rel=1e-7)
    assert got.J1_Wk == pytest.approx(_quadrature(design, model, None, weighted=True), rel=1e-7)


def test_three_routes_agree_on_random_designs():
    rng = np.random.default_rng(17)
    model, road = iwm.iwm_model(), iwm.Road()
    spans = {"k": (2, 8), "c": (1, 6), "b": (-1, 5)}
    names = list(LAYOUTS)
    for _ in range(25):
        design = iwm.Design(
            **{
                slot: iwm.absorber(name, **{s: 10 ** rng.uniform(*spans[s]) for s in symbols(LAYOUTS[name])})
                for slot, name in zip(iwm.SLOTS, rng.choice(names, size=3))
            }
        )
        poly = iwm.evaluate(design, model, road)
        exact = iwm.evaluate(design, model, road, method="exact")
        for name in ("J1_Wk", "J2"):
            assert getattr(poly, name) == pytest.approx(getattr(exact, name), rel=1e-9), name
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            other = iwm.evaluate(design, model, road, method="state-space")
        for name in ("J1_Wk", "J2"):
            assert getattr(other, name) == pytest.approx(getattr(exact, name), rel=1e-5), name


def test_the_batch_computes_them_only_when_asked():
    ev = BatchEvaluator(layouts={"strut": "I-1"})
    res = ev(np.array([[5000.0]]))
    assert res.J1_Wk is None and res.J2 is None
    ride = BatchEvaluator(layouts={"strut": "I-1"}, with_ride=True)(np.array([[5000.0]]))
    assert ride.J1[0] == res.J1[0]  # the other indices do not change by a bit
    assert ride.J2[0] == pytest.approx(iwm.evaluate().J2, rel=1e-12)


def test_a_stiffer_damper_shortens_the_working_space():
    soft = iwm.evaluate(iwm.Design(strut=iwm.absorber("I-1", c=2000.0)))
    hard = iwm.evaluate(iwm.Design(strut=iwm.absorber("I-1", c=8000.0)))
    assert hard.J2 < soft.J2 and hard.J1_Wk > soft.J1_Wk * 0.5
