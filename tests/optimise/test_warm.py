"""iwmlib.optimise.warm: the loops an optimisation runs are compiled in this process, once, without a warning."""

import warnings

from iwmlib.indices import kernels
from iwmlib.optimise import evolution, scoring, warm


def test_compile_loops_compiles_every_loop_a_search_runs_once_and_quietly():
    warm.compile_loops.cache_clear()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a damper's search warns of nothing
        warm.compile_loops()
    for loop in (
        kernels.h2_solve,
        kernels.jm_sums,
        kernels.routh_stable,
        kernels.outer_monomials,
        kernels.search_indices,
    ):
        assert loop.signatures, loop  # compiled (or loaded) for at least one signature
    assert kernels.scaled_halves.signatures and evolution._draw_with.signatures
    assert kernels.admissible_elements.signatures and scoring.scored.signatures
    assert warm.compile_loops.cache_info().currsize == 1  # a second call does nothing
