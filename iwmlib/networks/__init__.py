"""Passive absorber networks of springs, dampers and inerters.

A network is a series/parallel tree of two-terminal elements. It is described
by its *admittance* Y(s) = force / relative velocity (the force-current
analogy of Smith 2002):

=========  ===========  ====================
element    admittance   parameter [unit]
=========  ===========  ====================
spring     k / s        stiffness k [N/m]
damper     c            damping c [N s/m]
inerter    b s          inertance b [kg]
=========  ===========  ====================

Admittances add in parallel; impedances 1/Y add in series. A network placed
between two masses contributes ``s Y(s)`` to the dynamic stiffness.

Trees are *symbolic*: each element carries a symbol (``"k"``, ``"c"``, ``"b"``)
and values are supplied separately, as scalars or as arrays of many designs,
so one tree serves a whole batch of designs.

The nine named layouts of the paper (its Figure 2 is lost; this numbering is
the project's, see :data:`LAYOUT_DESCRIPTIONS`):

I-1 damper; III-1 k‖c‖b; III-2 c–(k‖b) (the paper's Eq. A3); III-3 k–(c‖b);
III-4 b–(k‖c); III-5 c‖(k–b); III-6 b‖(k–c); III-7 k–c–b; III-8 k‖(c–b),
where ‖ is "in parallel with" and – is "in series with".

Beyond the layouts, a :class:`Biquadratic` leaf stands for any positive-real
biquadratic admittance Y(s) = (a2 s^2 + a1 s + a0) / (d2 s^2 + d1 s + d0)
(layout name ``"biquadratic"``, :func:`biquadratic_absorber`); every layout
above is one (:func:`layout_biquadratic`).

The package, one job per module (lowest first; each imports only modules above it in this list):

- :mod:`~iwmlib.networks.elements`: the elements and connections, the :class:`Biquadratic` leaf, the symbols
  of a tree and its admittance Y(s);
- :mod:`~iwmlib.networks.nonideal`: the non-ideal inerter (parasitic damping and stiffness);
- :mod:`~iwmlib.networks.layouts`: the named layouts, the removable parallel springs, the tree of a layout name;
- :mod:`~iwmlib.networks.multilinear`: the monomial maps from the element values to the coefficients of Y;
- :mod:`~iwmlib.networks.polynomial_form`: Y = p/q for one design or a batch, the static stiffness;
- :mod:`~iwmlib.networks.biquadratic`: the positive-real test of a biquadratic and its coefficient checks;
- :mod:`~iwmlib.networks.absorbers`: :class:`Absorber` (a network with checked values) and its record,
  :func:`absorber`, :func:`biquadratic_absorber`, :func:`layout_biquadratic`;
- :mod:`~iwmlib.networks.specs`: spec strings read into absorbers (:func:`parse_absorber_spec`).

The package re-exports every name.
"""

from .. import polynomials as poly
from .absorbers import Absorber, AbsorberRecord, absorber, biquadratic_absorber, layout_biquadratic
from .biquadratic import (
    BIQUADRATIC_MAX,
    PR_RTOL,
    biquadratic_excess,
    biquadratic_in_range,
    is_positive_real_biquadratic,
)
from .elements import (
    BIQUADRATIC,
    BIQUADRATIC_SYMBOLS,
    Biquadratic,
    Damper,
    Inerter,
    Network,
    Parallel,
    Series,
    Spring,
    _rational,
    admittance,
    symbols,
)
from .layouts import LAYOUT_DESCRIPTIONS, LAYOUTS, PARALLEL_SPRING_LAYOUTS, layout_tree, removable_symbols
from .multilinear import _without, monomial_maps, monomials
from .nonideal import NONIDEAL, PARASITIC_SYMBOLS, nonideal_tree
from .polynomial_form import rational, static_stiffness
from .specs import parse_absorber_spec

__all__ = [
    "AbsorberRecord",
    "Spring",
    "Damper",
    "Inerter",
    "Series",
    "Parallel",
    "Network",
    "Absorber",
    "LAYOUTS",
    "LAYOUT_DESCRIPTIONS",
    "PARALLEL_SPRING_LAYOUTS",
    "absorber",
    "parse_absorber_spec",
    "symbols",
    "admittance",
    "rational",
    "static_stiffness",
    "removable_symbols",
    "monomials",
    "monomial_maps",
    "Biquadratic",
    "BIQUADRATIC",
    "BIQUADRATIC_SYMBOLS",
    "PR_RTOL",
    "layout_tree",
    "nonideal_tree",
    "NONIDEAL",
    "PARASITIC_SYMBOLS",
    "is_positive_real_biquadratic",
    "biquadratic_excess",
    "biquadratic_absorber",
    "layout_biquadratic",
]


#: Names re-exported besides the public API: a constant and the private helpers that the library, tests,
#: benchmarks and scripts use from ``iwmlib.networks`` (each defined in one module of the package; ``poly`` is
#: :mod:`iwmlib.polynomials`).
_REEXPORTED = (BIQUADRATIC_MAX, biquadratic_in_range, _rational, _without, poly)
