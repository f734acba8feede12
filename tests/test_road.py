"""Random road profiles (Appendix B) and ISO 8608 classes.

Statistical tolerances: a sample variance of N independent normal samples
has relative standard deviation sqrt(2/N); a Welch estimate with nu degrees
of freedom has relative standard deviation sqrt(2/nu) per bin. Every
tolerance below is at least 4 such standard deviations, and far smaller
than the errors it guards against (a factor 2 in the one-/two-sided
convention, or a variance not proportional to fs).
"""

import math

import numpy as np
import pytest

from iwmlib import Road
from iwmlib.road import (
    ISO8608_CLASSES,
    RoadProfile,
    iso8608_class,
    iso8608_gd0,
    iso8608_kappa,
    iso8608_road,
    random_road,
    road_velocity_variance,
)
from iwmlib.spectra import welch_dof, welch_psd


@pytest.mark.parametrize(
    "road, fs",
    [(Road(), 500.0), (Road(speed=30.0, kappa=2e-6), 200.0), (Road.from_kmh(100.0, 8e-8), 2000.0)],
)
def test_velocity_variance_is_4pi2_kappa_V_fs(road, fs):
    n = 100_000
    profile = random_road(road, duration=n / fs, fs=fs, seed=3)
    assert profile.n_samples == n
    expected = 4 * math.pi**2 * road.kappa * road.speed * fs
    assert road_velocity_variance(road, fs) == pytest.approx(expected, rel=1e-14)
    v = profile.velocity
    # sample variance: relative sd sqrt(2/N) = 0.45 %; 5 sd
    assert np.var(v) / expected == pytest.approx(1.0, abs=5 * math.sqrt(2 / n))
    assert abs(v.mean()) < 5 * math.sqrt(expected / n)
    # white: lag-1 correlation ~ N(0, 1/N)
    rho1 = np.dot(v[:-1], v[1:]) / np.dot(v, v)
    assert abs(rho1) < 5 / math.sqrt(n)


def test_displacement_is_exact_integral_of_held_velocity():
    profile = random_road(Road(), duration=2.0, fs=1000.0, seed=1)
    assert profile.displacement[0] == 0.0
    np.testing.assert_allclose(
        np.diff(profile.displacement), profile.velocity[:-1] / profile.fs, rtol=1e-10, atol=1e-15
    )
    np.testing.assert_allclose(profile.t, np.arange(2000) / 1000.0)
    assert profile.duration == pytest.approx(2.0)
    np.testing.assert_allclose(profile.distance, Road().speed * profile.t)


def test_velocity_psd_is_white_at_the_two_sided_level():
    road, fs = Road(), 200.0
    profile = random_road(road, duration=1200.0, fs=fs, seed=4)
    f, P = welch_psd(profile.velocity, fs)
    level = 2 * 4 * math.pi**2 * road.kappa * road.speed  # one-sided
    interior = (f > 0) & (f < fs / 2)
    # mean of ~1600 bins, each sd sqrt(2/nu) = 6 %: sd of the mean < 0.3 %
    assert P[interior].mean() / level == pytest.approx(1.0, abs=0.02)


def test_displacement_psd_is_kappa_V_over_f2():
    """One-sided Welch PSD of x0 = 2 kappa V / f^2 (times the sampling factor)."""
    road, fs = Road(speed=20.0, kappa=5e-7), 200.0
    profile = random_road(road, duration=1200.0, fs=fs, seed=2)
    f, P = welch_psd(profile.displacement, fs, nperseg=int(8 * fs), detrend="linear")
    band = (f >= 2.0) & (f <= 20.0)  # away from the lowest bins, where the Hann window leaks
    fb = f[band]
    sampled = 2 * road.kappa * road.speed / fb**2 * (math.pi * fb / fs) ** 2 / np.sin(math.pi * fb / fs) ** 2
    ratio = P[band] / sampled
    nu = welch_dof(profile.n_samples, int(8 * fs))
    # 145 bins of sd sqrt(2/nu) = 6 %: the mean has sd ~0.6 %
    assert ratio.mean() == pytest.approx(1.0, abs=0.03)
    assert np.median(np.abs(ratio - 1)) < 2 * math.sqrt(2 / nu)
    # and the ideal kappa V / f^2 law, without the sampling factor, below 0.03 fs
    low = (f >= 2.0) & (f <= 6.0)
    assert (P[low] / (2 * road.kappa * road.speed / f[low] ** 2)).mean() == pytest.approx(1.0, abs=0.04)


def test_seed_reproducible():
    a = random_road(Road(), 1.0, 100.0, seed=7)
    b = random_road(Road(), 1.0, 100.0, seed=7)
    c = random_road(Road(), 1.0, 100.0, seed=8)
    np.testing.assert_array_equal(a.velocity, b.velocity)
    assert not np.array_equal(a.velocity, c.velocity)
    assert a.seed == 7
    fresh = random_road(Road(), 1.0, 100.0, seed=None)
    assert fresh.seed is None and fresh.n_samples == 100


def test_iso8608_values():
    gd0 = {c: 16e-6 * 4**i for i, c in enumerate("ABCDEFGH")}
    assert ISO8608_CLASSES == tuple("ABCDEFGH")
    for c, value in gd0.items():
        assert iso8608_gd0(c) == pytest.approx(value, rel=1e-14)
        assert iso8608_kappa(c) == pytest.approx(value * 0.1**2 / 2, rel=1e-14)
        assert iso8608_class(iso8608_kappa(c)) == c
        assert iso8608_kappa(c.lower()) == iso8608_kappa(c)
    assert iso8608_kappa("A") == pytest.approx(8e-8)
    assert iso8608_kappa("B") == pytest.approx(3.2e-7)
    assert iso8608_kappa("C") == pytest.approx(1.28e-6)
    # the paper's kappa: G_d(n0) = 2 kappa / n0^2 = 1e-4 m^3, inside class B
    assert 2 * 5e-7 / 0.1**2 == pytest.approx(1e-4)
    assert iso8608_class(5e-7) == "B"
    # class limits: B spans G_d(n0) in [32e-6, 128e-6)
    assert iso8608_class(32e-6 * 0.01 / 2 * 0.999) == "A"
    assert iso8608_class(32e-6 * 0.01 / 2 * 1.001) == "B"
    assert iso8608_class(128e-6 * 0.01 / 2 * 1.001) == "C"
    assert iso8608_class(1.0) == "H"


def test_iso8608_road():
    profile = iso8608_road("C", speed=25.0, duration=2.0, fs=500.0, seed=5)
    assert profile.road == Road(speed=25.0, kappa=iso8608_kappa("C"))
    reference = random_road(Road(speed=25.0, kappa=1.28e-6), 2.0, 500.0, seed=5)
    np.testing.assert_allclose(profile.velocity, reference.velocity, rtol=1e-14)


@pytest.mark.parametrize("road_class", ["I", "", "AB", "Z", None, 3])
def test_unknown_iso_class_raises(road_class):
    with pytest.raises(ValueError, match="ISO 8608"):
        iso8608_kappa(road_class)


@pytest.mark.parametrize(
    "duration, fs",
    [
        (0.0, 100.0),
        (-1.0, 100.0),
        (math.nan, 100.0),
        (math.inf, 100.0),
        (1.0, 0.0),
        (1.0, -5.0),
        (1.0, math.inf),
        (0.01, 100.0),
        ("x", 100.0),
    ],
)
def test_bad_duration_or_fs_raise(duration, fs):
    with pytest.raises(ValueError):
        random_road(Road(), duration, fs)


@pytest.mark.parametrize("seed", [-1, 1.5, "0", True])
def test_bad_seed_raises(seed):
    with pytest.raises(ValueError, match="seed"):
        random_road(Road(), 1.0, 100.0, seed=seed)


def test_bad_road_and_profile_inputs_raise():
    with pytest.raises(ValueError, match="Road"):
        random_road({"speed": 10.0}, 1.0, 100.0)
    with pytest.raises(ValueError):
        Road(speed=10.0, kappa=math.nan)
    with pytest.raises(ValueError, match="finite"):
        RoadProfile.from_velocity([0.0, math.nan, 1.0], 100.0)
    with pytest.raises(ValueError):
        RoadProfile.from_velocity(np.zeros((3, 2)), 100.0)
    with pytest.raises(ValueError):
        RoadProfile.from_velocity([1.0, 2.0], 0.0)
    with pytest.raises(ValueError, match="speed"):
        _ = RoadProfile.from_velocity([1.0, 2.0], 10.0).distance
    with pytest.raises(ValueError, match="same length"):
        RoadProfile(t=np.arange(3.0), velocity=np.zeros(3), displacement=np.zeros(2), fs=1.0)
