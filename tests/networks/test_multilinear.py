"""iwmlib.networks.multilinear: the monomial maps reproduce the tree's polynomial algebra."""

import numpy as np
import pytest

from iwmlib import networks


@pytest.mark.parametrize("name", sorted(networks.LAYOUTS))
def test_multilinear_map_equals_the_tree(name):
    tree = networks.LAYOUTS[name]
    rng = np.random.default_rng(len(name))
    values = {sym: 10 ** rng.uniform(-5, 11, 64) for sym in networks.symbols(tree)}
    for zeros in [frozenset()] + [frozenset({s}) for s in networks.removable_symbols(tree)]:
        vals = {sym: (np.zeros(64) if sym in zeros else v) for sym, v in values.items()}
        names, p_map, q_map = networks.monomial_maps(tree, zeros)
        m = networks.monomials(names, vals, (64,))
        reduced = networks._without(tree, zeros)
        p, q = networks.poly.cancel_common_s(*networks._rational(reduced, vals, (64,)))
        np.testing.assert_allclose(m @ p_map, p, rtol=1e-14)
        np.testing.assert_allclose(m @ q_map, q, rtol=1e-14)
