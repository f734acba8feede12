"""Lumped-mass vehicle models and their state-space realisation.

Three models are built from the same machinery (the paper's Figure 3):

* :func:`iwm_model`: the five-mass in-wheel-motor model of Eq. 1 / Eq. 3,
  masses m1 (tyre, rim), m2 (body), m31 (hub), m32 (stator), m33 (rotor);
  strut k2 + H(s) between m2 and m31, stator bush k31 + G(s) between m31 and
  m32, rotor bush k32 + Y(s) between m33 and m1, bearings k41 (m1-m31) and
  k42 (m32-m33), tyre k1 between the road and m1.
* :func:`three_mass_model`: the traditional IWM model, stator fixed to the hub
  and rotor fixed to the rim (the bushes rigid): wheel m1 + m33 and hub
  m31 + m32 joined by both bearings k41 + k42, body m2 on the strut.
* :func:`quarter_car_model`: body m2 on strut k2 + H(s) over one unsprung mass
  m1 + m31 + m32 + m33 on the tyre k1.

The input of every realisation is the road *velocity* [m/s] (white noise
for a random road, Appendix B). States are the mass displacements relative
to the road [m], the mass velocities [m/s] and the internal states of the
absorber networks.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import scipy.linalg

from .networks import Absorber, absorber
from .parameters import VehicleParameters

__all__ = [
    "SLOTS",
    "SLOT_SYMBOLS",
    "Link",
    "LumpedModel",
    "Design",
    "StateSpace",
    "iwm_model",
    "three_mass_model",
    "quarter_car_model",
    "MODELS",
    "build_model",
    "state_space",
    "decompose_admittance",
]

#: Absorber locations, in the order used throughout the project.
SLOTS: tuple[str, ...] = ("strut", "stator_bush", "rotor_bush")
#: The paper's symbol for the network at each location.
SLOT_SYMBOLS: dict[str, str] = {"strut": "H", "stator_bush": "G", "rotor_bush": "Y"}


@dataclass(frozen=True)
class Link:
    """A connection between two masses.

    Parameters
    ----------
    a, b : int
        Indices of the two masses.
    stiffness : float
        Fixed spring in the connection [N/m].
    slot : str or None
        Absorber location whose network acts in parallel, or None.
    """

    a: int
    b: int
    stiffness: float
    slot: str | None = None


@dataclass(frozen=True)
class LumpedModel:
    """A chain/loop of masses on one tyre spring, with absorber slots.

    Parameters
    ----------
    name : str
        Model name.
    node_names : tuple of str
        Name of each mass.
    masses : tuple of float
        Masses [kg].
    links : tuple of Link
        Springs and absorber slots between masses.
    tyre_node : int
        Mass in contact with the road through the tyre spring.
    tyre_stiffness : float
        Tyre stiffness k1 [N/m].
    body_node : int
        Mass whose acceleration is J1's output (the sprung mass).
    gap_nodes : tuple of int or None
        (stator, rotor): the gap deformation is x_rotor - x_stator [m];
        None if the model has no motor gap.
    """

    name: str
    node_names: tuple
    masses: tuple
    links: tuple
    tyre_node: int
    tyre_stiffness: float
    body_node: int
    gap_nodes: tuple | None = None

    @property
    def n_masses(self) -> int:
        """Number of masses."""
        return len(self.masses)

    @property
    def slots(self) -> tuple[str, ...]:
        """Absorber locations of this model, in :data:`SLOTS` order."""
        present = {link.slot for link in self.links if link.slot}
        return tuple(s for s in SLOTS if s in present)

    @property
    def outputs(self) -> tuple[str, ...]:
        """Output names: body acceleration [m/s^2], tyre force [N], gap [m]."""
        base = ("acceleration", "tyre_force")
        return base + (("gap",) if self.gap_nodes is not None else ())

    def incidence(self, slot: str) -> np.ndarray:
        """Vector e with e[a] = 1, e[b] = -1 for the link holding ``slot``."""
        for link in self.links:
            if link.slot == slot:
                e = np.zeros(self.n_masses)
                e[link.a], e[link.b] = 1.0, -1.0
                return e
        raise ValueError(f"model {self.name!r} has no absorber slot {slot!r}; slots: {', '.join(self.slots)}")

    @cached_property
    def mass_matrix(self) -> np.ndarray:
        """Diagonal mass matrix [kg]."""
        return np.diag(np.asarray(self.masses, dtype=float))

    @cached_property
    def stiffness_matrix(self) -> np.ndarray:
        """Stiffness of the fixed springs and the tyre [N/m] (networks excluded)."""
        K = np.zeros((self.n_masses, self.n_masses))
        for link in self.links:
            e = np.zeros(self.n_masses)
            e[link.a], e[link.b] = 1.0, -1.0
            K += link.stiffness * np.outer(e, e)
        K[self.tyre_node, self.tyre_node] += self.tyre_stiffness
        return K


def iwm_model(params: VehicleParameters | None = None) -> LumpedModel:
    """The five-mass in-wheel-motor model of the paper (Eq. 1)."""
    p = params or VehicleParameters()
    # node order as in Eq. 1: x1, x2, x31, x32, x33
    return LumpedModel(
        name="iwm",
        node_names=("m1", "m2", "m31", "m32", "m33"),
        masses=(p.m1, p.m2, p.m31, p.m32, p.m33),
        links=(
            Link(1, 2, p.k2, "strut"),  # m2 - m31
            Link(2, 3, p.k31, "stator_bush"),  # m31 - m32
            Link(4, 0, p.k32, "rotor_bush"),  # m33 - m1
            Link(0, 2, p.k41),  # wheel bearing m1 - m31
            Link(3, 4, p.k42),  # motor bearing m32 - m33
        ),
        tyre_node=0,
        tyre_stiffness=p.k1,
        body_node=1,
        gap_nodes=(3, 4),
    )


def three_mass_model(params: VehicleParameters | None = None) -> LumpedModel:
    """The traditional three-mass IWM model (Figure 3b): rigid bushes.

    The rotor moves with the rim (wheel mass m1 + m33), the stator with the
    hub (m31 + m32); the two bearings k41 and k42 both join wheel and hub, so
    the gap deformation is the bearing deflection.
    """
    p = params or VehicleParameters()
    return LumpedModel(
        name="three-mass",
        node_names=("m1+m33", "m2", "m31+m32"),
        masses=(p.m1 + p.m33, p.m2, p.m31 + p.m32),
        links=(Link(1, 2, p.k2, "strut"), Link(0, 2, p.k41 + p.k42)),
        tyre_node=0,
        tyre_stiffness=p.k1,
        body_node=1,
        gap_nodes=(2, 0),
    )


def quarter_car_model(params: VehicleParameters | None = None) -> LumpedModel:
    """The two-mass quarter car (Figure 3a) with all unsprung mass in one body."""
    p = params or VehicleParameters()
    return LumpedModel(
        name="quarter-car",
        node_names=("unsprung", "m2"),
        masses=(p.unsprung_mass, p.m2),
        links=(Link(1, 0, p.k2, "strut"),),
        tyre_node=0,
        tyre_stiffness=p.k1,
        body_node=1,
        gap_nodes=None,
    )


#: Model builders by name (the CLI's ``--model``).
MODELS = {"iwm": iwm_model, "three-mass": three_mass_model, "quarter-car": quarter_car_model}


def build_model(name: str, params: VehicleParameters | None = None) -> LumpedModel:
    """Build the model called ``name`` (one of :data:`MODELS`)."""
    try:
        return MODELS[name](params)
    except KeyError:
        raise ValueError(f"unknown model {name!r}; known: {', '.join(MODELS)}") from None


# --------------------------------------------------------------------------
# designs


def _default(slot: str) -> Absorber:
    return absorber("I-1", c=5000.0 if slot == "strut" else 1000.0)


@dataclass(frozen=True)
class Design:
    """One absorber per location: strut H(s), stator bush G(s), rotor bush Y(s).

    Defaults are the paper's benchmark: a 5000 N s/m damper in the strut and
    1000 N s/m dampers in both bushes. A model uses only the slots it has
    (the quarter car and three-mass model ignore the bushes).
    """

    strut: Absorber = field(default_factory=lambda: _default("strut"))
    stator_bush: Absorber = field(default_factory=lambda: _default("stator_bush"))
    rotor_bush: Absorber = field(default_factory=lambda: _default("rotor_bush"))

    def __getitem__(self, slot: str) -> Absorber:
        if slot not in SLOTS:
            raise KeyError(slot)
        return getattr(self, slot)

    def replace(self, **absorbers: Absorber) -> "Design":
        """Copy with some absorbers replaced (keyword: slot name)."""
        unknown = sorted(set(absorbers) - set(SLOTS))
        if unknown:
            raise ValueError(f"unknown absorber location {unknown[0]!r}; known: {', '.join(SLOTS)}")
        current = {slot: getattr(self, slot) for slot in SLOTS}
        current.update(absorbers)
        return Design(**current)

    def as_record(self) -> dict:
        """JSON-ready ``{slot: {"layout": ..., symbol: value}}``."""
        return {slot: getattr(self, slot).as_record() for slot in SLOTS}


# --------------------------------------------------------------------------
# state space


def decompose_admittance(p: np.ndarray, q: np.ndarray):
    """Split Y = p/q into b s + c + k/s + r(s)/d(s), r/d strictly proper.

    Parameters
    ----------
    p, q : ndarray
        Ascending coefficients of one admittance (1-D).

    Returns
    -------
    inertance : float
        Coefficient of s [kg] (a parallel inerter path).
    damping : float
        Constant part [N s/m].
    stiffness : float
        Residue at s = 0 [N/m] (a parallel spring path).
    num, den : ndarray
        Ascending coefficients of the strictly proper remainder, ``den``
        monic with ``den(0) != 0`` (empty ``num`` if there is none).
    """
    p = np.trim_zeros(np.asarray(p, dtype=float), "b")
    q = np.trim_zeros(np.asarray(q, dtype=float), "b")
    stiffness = 0.0
    if q[0] == 0.0:
        q1 = q[1:]
        stiffness = p[0] / q1[0]
        num = np.zeros(max(len(p), len(q1)))
        num[: len(p)] += p
        num[: len(q1)] -= stiffness * q1
        p, q = num[1:], q1  # exact: num[0] is p0 - (p0/q10) q10 = 0
        if q[0] == 0.0:
            raise ValueError("an admittance with a double pole at s = 0 is not a passive network")
    if len(p) == 0:
        p = np.zeros(1)
    quotient, remainder = np.polydiv(p[::-1], q[::-1])
    quotient = quotient[::-1]
    if len(quotient) > 2:
        raise ValueError("admittance grows faster than s: not a passive network")
    damping = float(quotient[0])
    inertance = float(quotient[1]) if len(quotient) > 1 else 0.0
    den = q / q[-1]
    num = np.zeros(len(q) - 1)
    rem = remainder[::-1] / q[-1]
    num[: min(len(rem), len(num))] = rem[: len(num)]
    return inertance, damping, stiffness, num, den


@dataclass(frozen=True)
class StateSpace:
    """x' = A x + B w, y = C x, with w the road velocity [m/s].

    Attributes
    ----------
    A : ndarray, shape (n, n)
    B : ndarray, shape (n, 1)
    C : ndarray, shape (p, n)
        One row per output, in the order of ``outputs``.
    outputs : tuple of str
        ``acceleration`` [m/s^2], ``tyre_force`` [N] and, for models with a
        motor, ``gap`` (rotor minus stator displacement) [m].
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    outputs: tuple

    def row(self, output: str) -> np.ndarray:
        """Output row of C for ``output``."""
        return self.C[self.outputs.index(output)]

    def poles(self) -> np.ndarray:
        """Eigenvalues of A [rad/s]."""
        return np.linalg.eigvals(self.A)

    def is_stable(self, rtol: float = 1e-12) -> bool:
        """True if every pole p has Re(p) < -rtol |p| (rtol: a damping ratio).

        The test is per pole, so a slow, very lightly damped mode counts as
        stable down to a damping ratio of ``rtol``. Eigenvalues of a stiff
        A carry absolute errors of about eps ||A||, so a mode damped less
        than that cannot be told from an undamped one by this route;
        :class:`iwmlib.batch.BatchEvaluator` decides those by an exact
        Routh test instead.
        """
        poles = self.poles()
        return bool(np.all(poles.real < -rtol * np.abs(poles)))

    def frequency_response(self, omega: np.ndarray) -> np.ndarray:
        """G(j omega) for every output, shape (p, len(omega)).

        Vectorised over frequencies by one batched dense solve of
        (j omega I - A) X = B.
        """
        omega = np.atleast_1d(np.asarray(omega, dtype=float))
        n = self.A.shape[0]
        lhs = 1j * omega[:, None, None] * np.eye(n) - self.A
        rhs = np.broadcast_to(self.B.astype(complex), (len(omega), n, 1))
        x = np.linalg.solve(lhs, rhs)[..., 0]
        return (x @ self.C.T).T

    def h2_squared(self) -> dict[str, float]:
        """Squared H2 norm of each output, by the controllability Gramian.

        Solves A P + P A^T + B B^T = 0 (Bartels-Stewart,
        :func:`scipy.linalg.solve_continuous_lyapunov`, after balancing);
        ||C_i||^2 = C_i P C_i^T. Backward stable, but on stiff designs (very
        stiff bearings or networks, poles spread over many decades) the
        small entries of P lose digits: expect ~1e-10 relative near the
        benchmark and worse in the corners of the design space (the
        polynomial route of :mod:`iwmlib.batch` is the accurate one). A system
        that is not asymptotically stable gives ``inf`` for every output,
        with a ``RuntimeWarning``.
        """
        if not self.is_stable():
            warnings.warn("system is not asymptotically stable: H2 norms are infinite", RuntimeWarning, stacklevel=2)
            return {name: float("inf") for name in self.outputs}
        # a diagonal similarity (balancing) first: the bearing modes make A
        # badly scaled, and Bartels-Stewart loses digits on it otherwise
        A, (scaling, _) = scipy.linalg.matrix_balance(self.A, permute=False, separate=True)
        B = self.B / scaling[:, None]
        C = self.C * scaling[None, :]
        P = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
        values = np.einsum("ij,jk,ik->i", C, P, C)
        return {name: float(v) for name, v in zip(self.outputs, values)}


def state_space(model: LumpedModel, design: Design | None = None) -> StateSpace:
    """State-space realisation of ``model`` fitted with ``design``.

    Each network admittance is split by :func:`decompose_admittance`: its
    inerter-like part adds to the mass matrix, its damper-like part to the
    damping matrix, its spring-like part to the stiffness matrix, and the
    strictly proper rest is realised in (balanced) controllable canonical
    form, adding internal states driven by the relative velocity.

    Parameters
    ----------
    model : LumpedModel
        The vehicle model.
    design : Design, optional
        Absorbers (scalar values); the benchmark design by default.

    Returns
    -------
    StateSpace
        Input road velocity [m/s]; outputs as in :attr:`LumpedModel.outputs`.
    """
    design = design or Design()
    n = model.n_masses
    M = model.mass_matrix.copy()
    K = model.stiffness_matrix.copy()
    Cd = np.zeros((n, n))
    blocks = []  # (incidence, Ar, Br, Cr)
    for slot in model.slots:
        ab = design[slot]
        if ab.is_batch:
            raise ValueError("state_space takes one design; use iwmlib.batch for arrays of designs")
        e = model.incidence(slot)
        inertance, damping, stiffness, num, den = decompose_admittance(*ab.rational())
        M += inertance * np.outer(e, e)
        Cd += damping * np.outer(e, e)
        K += stiffness * np.outer(e, e)
        order = len(den) - 1
        if order > 0 and np.any(num):
            Ar = np.zeros((order, order))
            Ar[:-1, 1:] = np.eye(order - 1)
            Ar[-1, :] = -den[:-1]
            Br = np.zeros((order, 1))
            Br[-1, 0] = 1.0
            Cr = num[None, :order].copy()
            Ar, (sca, _) = scipy.linalg.matrix_balance(Ar, permute=False, separate=True)
            Br, Cr = Br / sca[:, None], Cr * sca[None, :]
            blocks.append((e, Ar, Br, Cr))
    n_int = sum(block[1].shape[0] for block in blocks)
    N = 2 * n + n_int
    A = np.zeros((N, N))
    Minv = np.linalg.inv(M)
    A[:n, n : 2 * n] = np.eye(n)
    A[n : 2 * n, :n] = -Minv @ K
    A[n : 2 * n, n : 2 * n] = -Minv @ Cd
    at = 2 * n
    for e, Ar, Br, Cr in blocks:
        m = Ar.shape[0]
        A[n : 2 * n, at : at + m] = -Minv @ np.outer(e, Cr[0])
        A[at : at + m, n : 2 * n] = Br @ e[None, :]
        A[at : at + m, at : at + m] = Ar
        at += m
    B = np.zeros((N, 1))
    B[:n, 0] = -1.0
    rows = [A[n + model.body_node].copy()]
    tyre = np.zeros(N)
    tyre[model.tyre_node] = model.tyre_stiffness
    rows.append(tyre)
    if model.gap_nodes is not None:
        gap = np.zeros(N)
        stator, rotor = model.gap_nodes
        gap[rotor], gap[stator] = 1.0, -1.0
        rows.append(gap)
    return StateSpace(A=A, B=B, C=np.array(rows), outputs=model.outputs)
