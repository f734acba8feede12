"""Time-domain response of a design to a sampled road (exact ZOH discretisation).

The state-space model of :func:`iwmlib.realisation.state_space`,

    x' = A x + B v,   y = C x,

(input: road velocity v [m/s]; outputs body acceleration [m/s^2], tyre
force [N] and, with a motor, gap deformation [m]) is discretised with a
zero-order hold (:func:`scipy.signal.cont2discrete`, ``method="zoh"``):

    x[k+1] = Ad x[k] + Bd v[k],   Ad = e^{A T},  Bd = integral_0^T e^{A s} ds B,

with T = 1/fs. This is *exact*, not an approximation of the ODE, whenever
the road velocity is constant over each sample interval, i.e. for a
piecewise-linear road displacement, which is exactly what
:func:`iwmlib.road.random_road` builds. Its accuracy does not depend on the
step being small relative to fast (even very fast, stiff) poles: those are
integrated exactly by the matrix exponential.

What *does* depend on fs is how well the held road represents the paper's
ideal white road velocity. Held white noise of variance 4 pi^2 kappa V fs
has the two-sided PSD 4 pi^2 kappa V sinc^2(f / fs): white to within
1 % (in power) below 0.055 fs, but falling to 0.405 of white at fs/2. So fs
must be several times the highest mode that matters: the bearing modes of
the IWM model are near 90-100 Hz and dominate the full-band gap RMS, whose
expected value at fs = 2000 Hz is 0.3 % below Jm,H2 (1.2 % at 1000 Hz,
4.8 % at 500 Hz) while J1 and J3 agree to better than 0.01 %.
:func:`expected_rms` gives the exact expected RMS of the ZOH simulation at
any fs, and :func:`simulate` warns when it falls more than
:data:`SAMPLING_TOLERANCE` below the white-noise value (the index).

The discrete recursion runs in modal coordinates: Ad = V diag(lambda) V^-1
decouples it into first-order complex recursions, each one call of
:func:`scipy.signal.lfilter` (compiled), about 15 times faster than
:func:`scipy.signal.dlsim`'s Python loop and equal to it to ~1e-12. If the
eigenvector matrix is ill-conditioned (a near-defective Ad), it falls back
to :func:`scipy.signal.dlsim`.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from typing import cast

import numpy as np
import scipy.linalg
import scipy.signal

from ._validation import check_positive_finite
from .model import Design, LumpedModel, iwm_model
from .realisation import StateSpace, state_space
from .road import Road, RoadProfile, random_road, road_velocity_variance

__all__ = [
    "DEFAULT_FS",
    "SAMPLING_TOLERANCE",
    "Response",
    "rms",
    "zoh_discretise",
    "stationary_covariance",
    "expected_rms",
    "simulate",
]

#: Default sample rate of a simulated road [Hz] (20 times the bearing modes).
DEFAULT_FS = 2000.0
#: Relative shortfall of the expected ZOH RMS below the index that triggers
#: the sampling warning of :func:`simulate`.
SAMPLING_TOLERANCE = 0.01
# the modal recursion is used when cond(V) is below this
_MODAL_COND_LIMIT = 1e8


def rms(x, axis: int = -1) -> np.ndarray | float:
    """Root mean square sqrt(mean(x^2)) along ``axis`` (no mean removed).

    The indices are RMS values of zero-mean responses, so no detrending is
    applied.

    Parameters
    ----------
    x : array_like
        Samples (any unit); must be finite and non-empty along ``axis``.
    axis : int, optional
        Axis to average over (default: the last).

    Returns
    -------
    float or ndarray
        RMS, in the unit of ``x``.
    """
    x = np.asarray(x, dtype=float)
    if x.ndim == 0 or x.shape[axis] == 0:
        raise ValueError("rms needs a non-empty array")
    if not np.all(np.isfinite(x)):
        raise ValueError("rms needs finite values")
    out = np.sqrt(np.mean(x * x, axis=axis))
    return float(out) if np.ndim(out) == 0 else out


@dataclass(frozen=True, eq=False)
class Response:
    """Time response of one design to one road profile.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Sample times [s] (those of ``road_profile``).
    acceleration : ndarray, shape (N,)
        Body (sprung-mass) vertical acceleration [m/s^2].
    tyre_force : ndarray, shape (N,)
        Tyre dynamic load k1 (x1 - x0) [N].
    gap : ndarray or None
        Magnetic gap deformation, rotor minus stator displacement [m]; None
        for a model without a motor.
    deflection : ndarray or None
        Strut deflection, body minus hub displacement [m].
    road_profile : RoadProfile
        The input.
    initial_state : ndarray, shape (n,)
        State at t = 0 (relative displacements [m], velocities [m/s],
        network states).
    states : ndarray, shape (n, N) or None
        State trajectory, if requested.
    """

    t: np.ndarray
    acceleration: np.ndarray
    tyre_force: np.ndarray
    gap: np.ndarray | None
    road_profile: RoadProfile
    initial_state: np.ndarray
    states: np.ndarray | None = None
    deflection: np.ndarray | None = None

    @property
    def outputs(self) -> dict[str, np.ndarray]:
        """``{"acceleration": ..., "tyre_force": ..., "gap": ..., "deflection": ...}`` (gap, deflection if any)."""
        out = {"acceleration": self.acceleration, "tyre_force": self.tyre_force}
        if self.gap is not None:
            out["gap"] = self.gap
        if self.deflection is not None:
            out["deflection"] = self.deflection
        return out

    def peaks(self) -> dict[str, float]:
        """Largest magnitude of each output over the record.

        ``acceleration`` [m/s^2], ``tyre_force`` (the change of the tyre
        load from its static value) [N], ``gap`` [m], ``deflection`` [m]:
        what a transient (a bump, a step) asks of the design.
        """
        return {name: float(np.max(np.abs(y))) for name, y in self.outputs.items()}

    def rms(self, skip: float = 0.0) -> dict[str, float]:
        """RMS of each output over t >= ``skip`` [s] (to drop a start-up transient).

        Compare with the indices: acceleration with J1 [m/s^2], tyre_force
        with J3 [N], deflection with J2 [m], gap with Jm_H2 [m] (not Jm: see
        :func:`iwmlib.spectra.analytic_rms`).
        """
        skip = float(skip)
        if not math.isfinite(skip) or skip < 0:
            raise ValueError(f"skip must be a finite non-negative time [s], got {skip!r}")
        keep = self.t >= skip
        if not np.any(keep):
            raise ValueError(f"skip = {skip} s leaves no samples (record ends at {self.t[-1]} s)")
        return {name: cast(float, rms(y[keep])) for name, y in self.outputs.items()}  # 1-D: a float


def zoh_discretise(ss: StateSpace, fs: float) -> tuple[np.ndarray, np.ndarray]:
    """Zero-order-hold discretisation (Ad, Bd) of ``ss`` at sample rate ``fs`` [Hz].

    x[k+1] = Ad x[k] + Bd v[k] with the input v held over each sample:
    Ad = exp(A / fs) and Bd its integral times B
    (:func:`scipy.signal.cont2discrete`, ``method="zoh"``).

    Parameters
    ----------
    ss : StateSpace
        Continuous-time realisation (:func:`~iwmlib.realisation.state_space`),
        input the road velocity [m/s].
    fs : float
        Sample rate [Hz], positive and finite.

    Returns
    -------
    Ad : ndarray, shape (n, n)
        Discrete state matrix [-].
    Bd : ndarray, shape (n, 1)
        Discrete input matrix (state per road velocity, over one sample).

    Examples
    --------
    >>> from iwmlib.model import Design, quarter_car_model
    >>> from iwmlib.realisation import state_space
    >>> Ad, Bd = zoh_discretise(state_space(quarter_car_model(), Design()), 1000.0)
    >>> Ad.shape, Bd.shape
    ((4, 4), (4, 1))
    """
    fs = check_positive_finite("fs", fs)
    D = np.zeros((ss.C.shape[0], ss.B.shape[1]))
    Ad, Bd, _, _, _ = scipy.signal.cont2discrete((ss.A, ss.B, ss.C, D), 1.0 / fs, method="zoh")
    return Ad, Bd


class _Modal:
    """Eigen-decomposition of Ad used by the modal recursion."""

    def __init__(self, Ad: np.ndarray, Bd: np.ndarray):
        lam, V = np.linalg.eig(Ad)
        self.ok = False
        cond = np.linalg.cond(V)
        if not np.isfinite(cond) or cond > _MODAL_COND_LIMIT:
            return
        Vinv = np.linalg.inv(V)
        recon = (V * lam) @ Vinv
        if np.linalg.norm(recon - Ad) > 1e-9 * cast(float, max(1.0, np.linalg.norm(Ad))):
            return
        self.lam, self.V, self.Vinv = lam, V, Vinv
        self.beta = Vinv @ Bd[:, 0]
        self.modes: Sequence[tuple[int | np.integer, float]]  # (index into lam, weight)
        real = lam.imag == 0.0
        upper = lam.imag > 0.0
        # conjugate pairs: keep the upper one and double its real part
        if real.sum() + 2 * upper.sum() == len(lam) and np.allclose(
            np.sort_complex(lam[upper].conj()), np.sort_complex(lam[lam.imag < 0.0]), rtol=1e-12, atol=0.0
        ):
            self.modes = [(i, 1.0) for i in np.flatnonzero(real)] + [(i, 2.0) for i in np.flatnonzero(upper)]
        else:
            self.modes = [(i, 1.0) for i in range(len(lam))]
        self.ok = True

    def run(self, u: np.ndarray, x0: np.ndarray, C: np.ndarray, return_states: bool):
        z0 = self.Vinv @ x0
        n_out, N = C.shape[0], len(u)
        y = np.zeros((n_out, N))
        X = np.zeros((len(x0), N)) if return_states else None
        for i, weight in self.modes:
            lam, beta, zi = self.lam[i], self.beta[i], z0[i]
            if lam.imag == 0.0 and weight == 1.0 and np.all(self.V[:, i].imag == 0.0):
                z = scipy.signal.lfilter([0.0, beta.real], [1.0, -lam.real], u, zi=[zi.real])[0]
                y += np.outer((C @ self.V[:, i]).real, z)
                if X is not None:
                    X += np.outer(self.V[:, i].real, z)
            else:
                z = scipy.signal.lfilter([0.0, beta], [1.0, -lam], u.astype(complex), zi=[zi])[0]
                y += weight * (np.outer(C @ self.V[:, i], z)).real
                if X is not None:
                    X += weight * np.outer(self.V[:, i], z).real
        return y, X


def _covariance(Ad: np.ndarray, Bd: np.ndarray, q: float, modal: _Modal | None) -> np.ndarray:
    if modal is not None and modal.ok:
        beta, lam, V = modal.beta, modal.lam, modal.V
        Pz = q * np.outer(beta, beta.conj()) / (1.0 - np.outer(lam, lam.conj()))
        P = (V @ Pz @ V.conj().T).real
    else:
        P = scipy.linalg.solve_discrete_lyapunov(Ad, q * (Bd @ Bd.T))
    return 0.5 * (P + P.T)


def stationary_covariance(ss: StateSpace, fs: float, road: Road) -> np.ndarray:
    """Stationary state covariance of the ZOH simulation on a random road.

    Solves P = Ad P Ad^T + sigma^2 Bd Bd^T with sigma^2 = 4 pi^2 kappa V fs,
    the variance of the held road velocity samples
    (:func:`iwmlib.road.random_road`).

    Parameters
    ----------
    ss : StateSpace
        Continuous model (must be asymptotically stable).
    fs : float
        Sample rate [Hz].
    road : Road
        Speed [m/s] and roughness [m^3/cycle].

    Returns
    -------
    ndarray, shape (n, n)
        Covariance of the state [state units squared].
    """
    if not ss.is_stable():
        raise ValueError("the design is not asymptotically stable: it has no stationary response")
    Ad, Bd = zoh_discretise(ss, fs)
    return _covariance(Ad, Bd, road_velocity_variance(road, fs), _Modal(Ad, Bd))


def expected_rms(
    design: Design | None = None,
    model: LumpedModel | None = None,
    road: Road | None = None,
    fs: float = DEFAULT_FS,
) -> dict[str, float]:
    """Exact expected RMS of each output of a stationary ZOH simulation.

    sqrt(C_i P C_i^T) with P from :func:`stationary_covariance`. As fs grows
    it tends to the index (J1, J3, Jm_H2) from below, the shortfall being
    the sinc^2 roll-off of the held road velocity near fs/2 (see the module
    docstring).

    Parameters
    ----------
    design, model, road
        As in :func:`iwmlib.indices.evaluate` (defaults: the benchmark, the
        five-mass IWM model, 60 km/h and kappa = 5e-7).
    fs : float
        Sample rate [Hz].

    Returns
    -------
    dict
        Output name to RMS (acceleration [m/s^2], tyre_force [N], gap [m]).
    """
    model = model or iwm_model()
    road = road or Road()
    ss = state_space(model, design or Design())
    P = stationary_covariance(ss, fs, road)
    values = np.einsum("ij,jk,ik->i", ss.C, P, ss.C)
    return {name: float(math.sqrt(max(v, 0.0))) for name, v in zip(ss.outputs, values)}


def _white_rms(ss: StateSpace, road: Road) -> dict[str, float]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        h2 = ss.h2_squared()
    return {name: road.h2_scale * math.sqrt(v) for name, v in h2.items()}


def _discretised(ss: StateSpace, fs: float, method: str) -> tuple[np.ndarray, np.ndarray, _Modal | None]:
    """(Ad, Bd) of :func:`zoh_discretise` and their modal form (None for ``method="dlsim"``).

    Parameters
    ----------
    ss : StateSpace
        The design's state-space model.
    fs : float
        Sample rate [Hz].
    method : {"auto", "modal", "dlsim"}
        As in :func:`simulate`; ``"modal"`` raises ``ValueError`` if the
        eigenvectors are ill-conditioned.
    """
    Ad, Bd = zoh_discretise(ss, fs)
    modal = _Modal(Ad, Bd) if method != "dlsim" else None
    if method == "modal" and modal is not None and not modal.ok:
        raise ValueError("the modal recursion is ill-conditioned for this design; use method='dlsim' or 'auto'")
    return Ad, Bd, modal


def _initial_state(
    initial_state, n: int, road_profile: RoadProfile, stable: bool, P: np.ndarray | None, seed: int | None
) -> np.ndarray:
    """x(0) of :func:`simulate` (its ``initial_state`` and ``seed``), n states.

    Parameters
    ----------
    initial_state : {"zero", "stationary"} or array_like
        As in :func:`simulate`.
    n : int
        Number of states of the design.
    road_profile : RoadProfile
        The simulated road (its ``road`` and ``seed`` give the stationary draw).
    stable : bool
        Whether the design is asymptotically stable.
    P : ndarray or None
        Stationary state covariance of the ZOH simulation (:func:`stationary_covariance`), None if not computed.
    seed : int or None
        Seed of the stationary draw, as in :func:`simulate`.

    Returns
    -------
    ndarray, shape (n,)
        The initial state.
    """
    road = road_profile.road
    if isinstance(initial_state, str):
        if initial_state == "zero":
            x0 = np.zeros(n)
        elif initial_state == "stationary":
            if road is None:
                raise ValueError("initial_state='stationary' needs a random road profile (road_profile.road is None)")
            if not stable:
                raise ValueError("the design is not asymptotically stable: it has no stationary state")
            if seed is None:
                rng = np.random.default_rng(None if road_profile.seed is None else [road_profile.seed, 1])
            else:
                rng = np.random.default_rng(seed)
            w, U = np.linalg.eigh(cast(np.ndarray, P))  # simulate computes P for a stable design on a random road
            x0 = U @ (np.sqrt(np.clip(w, 0.0, None)) * rng.standard_normal(n))
        else:
            raise ValueError(f"unknown initial_state {initial_state!r}; use 'zero', 'stationary' or an array")
    else:
        x0 = np.asarray(initial_state, dtype=float)
        if x0.shape != (n,) or not np.all(np.isfinite(x0)):
            raise ValueError(f"initial_state must be {n} finite numbers for this design, got shape {x0.shape}")
    return x0


def _warn_if_undersampled(ss: StateSpace, road: Road, P: np.ndarray, fs: float) -> None:
    """The sampling warning of :func:`simulate`: an output whose expected ZOH RMS falls short of its index.

    The warning is attributed to the caller of :func:`simulate` (``stacklevel=3``).

    Parameters
    ----------
    ss : StateSpace
        The design's state-space model.
    road : Road
        The random road (speed [m/s], roughness [m^3/cycle]).
    P : ndarray
        Stationary state covariance of the ZOH simulation at ``fs`` (:func:`stationary_covariance`).
    fs : float
        Sample rate [Hz].
    """
    white = _white_rms(ss, road)
    zoh = np.sqrt(np.maximum(np.einsum("ij,jk,ik->i", ss.C, P, ss.C), 0.0))
    for name, value in zip(ss.outputs, zoh):
        shortfall = 1.0 - value / white[name]
        if shortfall > SAMPLING_TOLERANCE:
            warnings.warn(
                f"fs = {fs:g} Hz is low for this design: the held road velocity is not white near fs/2, "
                f"and the expected RMS of {name} is {100 * shortfall:.2f} % below its white-noise index; "
                "raise fs",
                RuntimeWarning,
                stacklevel=3,
            )


def _recursion(
    ss: StateSpace,
    Ad: np.ndarray,
    Bd: np.ndarray,
    modal: _Modal | None,
    road_profile: RoadProfile,
    x0: np.ndarray,
    return_states: bool,
) -> tuple[np.ndarray, np.ndarray | None]:
    """The discrete recursion of :func:`simulate`: outputs (n_outputs, N), and the states (n, N) if asked.

    Modal ``lfilter`` where ``modal`` is usable, else :func:`scipy.signal.dlsim`.

    Parameters
    ----------
    ss : StateSpace
        The design's state-space model (its C and outputs).
    Ad, Bd : ndarray
        The ZOH-discretised system (:func:`zoh_discretise`) at the profile's fs.
    modal : _Modal or None
        Modal form of (Ad, Bd), None for ``method="dlsim"``.
    road_profile : RoadProfile
        Road velocity samples [m/s] and their sample rate fs [Hz].
    x0 : ndarray
        Initial state.
    return_states : bool
        Keep the state trajectory.
    """
    fs = road_profile.fs
    u = road_profile.velocity
    if modal is not None and modal.ok:
        y, X = modal.run(u, x0, ss.C, return_states)
    else:
        D = np.zeros((ss.C.shape[0], 1))
        _, yout, xout = scipy.signal.dlsim((Ad, Bd, ss.C, D, 1.0 / fs), u[:, None], x0=x0)
        y, X = yout.T, (xout.T if return_states else None)
    return y, X


def simulate(
    design: Design | None = None,
    model: LumpedModel | None = None,
    road_profile: RoadProfile | None = None,
    *,
    initial_state="zero",
    seed: int | None = None,
    method: str = "auto",
    return_states: bool = False,
    check_sampling: bool = True,
) -> Response:
    """Response of a design to a road profile, by exact ZOH discretisation.

    Parameters
    ----------
    design : Design, optional
        Absorbers; the paper's benchmark by default.
    model : LumpedModel, optional
        Vehicle model; the five-mass IWM model by default.
    road_profile : RoadProfile, optional
        Road velocity samples [m/s], each held for 1/fs. Default:
        ``random_road(Road(), duration=10.0, fs=2000.0, seed=0)``.
    initial_state : {"zero", "stationary"} or array_like, optional
        ``"zero"`` (default): start at rest, relative to the road (there is a
        start-up transient: drop it with ``Response.rms(skip=...)``).
        ``"stationary"``: draw x(0) from the stationary distribution of the
        ZOH simulation on ``road_profile.road`` (:func:`stationary_covariance`),
        so the whole record is stationary; needs a random road. Or an array
        of the n initial states.
    seed : int, optional
        Seed for the stationary initial state. Default: derived from the
        profile's seed, ``numpy.random.default_rng([road_profile.seed, 1])``
        (a stream independent of the road's), or fresh entropy if the
        profile has no seed.
    method : {"auto", "modal", "dlsim"}
        Discrete recursion: modal ``lfilter`` (fast), :func:`scipy.signal.dlsim`,
        or modal unless the eigenvectors are ill-conditioned (default).
    return_states : bool
        Keep the state trajectory (n x N floats) in ``Response.states``.
    check_sampling : bool
        For a random road, warn (``RuntimeWarning``) if fs is too low: the
        expected RMS of an output (:func:`expected_rms`) is more than
        :data:`SAMPLING_TOLERANCE` below its white-noise value (the index).

    Returns
    -------
    Response
        Outputs at the sample times: y[k] = C x(t_k) exactly for the held
        input. With a random road, ``rms()`` of a long record estimates J1,
        J3 and Jm_H2 (relative standard error:
        :func:`iwmlib.spectra.rms_relative_standard_error`).

    Notes
    -----
    The ZOH step x[k+1] = Ad x[k] + Bd v[k] is exact for a road velocity that
    is constant on each interval (a piecewise-linear road). Sampled white
    noise, held, is white to within 1 % in power only below about 0.055 fs,
    and falls to 0.405 of white at fs/2, so choose fs several times the
    fastest relevant mode (the bearing modes are near 100 Hz; the default
    :data:`DEFAULT_FS` is 2000 Hz).
    """
    design = design or Design()
    model = model or iwm_model()
    if road_profile is None:
        road_profile = random_road(Road(), duration=10.0, fs=DEFAULT_FS, seed=0)
    if not isinstance(road_profile, RoadProfile):
        raise ValueError(f"road_profile must be a RoadProfile, got {type(road_profile).__name__}")
    if method not in ("auto", "modal", "dlsim"):
        raise ValueError(f"unknown method {method!r}; use 'auto', 'modal' or 'dlsim'")
    ss = state_space(model, design)
    n = ss.A.shape[0]
    fs = road_profile.fs
    stable = ss.is_stable()
    if not stable:
        warnings.warn(
            "the design is not asymptotically stable: its response grows without bound", RuntimeWarning, stacklevel=2
        )
    Ad, Bd, modal = _discretised(ss, fs, method)
    road = road_profile.road
    wanted = check_sampling or (isinstance(initial_state, str) and initial_state == "stationary")
    P = _covariance(Ad, Bd, road_velocity_variance(road, fs), modal) if road is not None and stable and wanted else None
    x0 = _initial_state(initial_state, n, road_profile, stable, P, seed)
    if check_sampling and P is not None and road is not None:  # P is computed only on a random road
        _warn_if_undersampled(ss, road, P, fs)
    y, X = _recursion(ss, Ad, Bd, modal, road_profile, x0, return_states)
    out = dict(zip(ss.outputs, y))
    return Response(
        t=road_profile.t,
        acceleration=out["acceleration"],
        tyre_force=out["tyre_force"],
        gap=out.get("gap"),
        deflection=out.get("deflection"),
        road_profile=road_profile,
        initial_state=x0,
        states=X,
    )
