"""Two tracks: the random road's right track against the isotropic-surface coherence of
docs/model.md §12, and the vehicle in roll (docs/vehicle.md, "Roll")."""

import numpy as np
import pytest
from scipy import signal, special

from trackedstation import Station

SPACING = 2.9  # m


def _profiles(seed, spacing, length=2000.0, speed=20.0, h=0.005):
    """The left and right tracks' road.z of one seed, every speed·h = 0.1 m, from the FMU."""
    out = []
    for track in (1, 2):
        params = {"coupling": 2, "road.profile": 3, "road.isoClass": 4, "road.seed": seed, "road.track": track, "road.trackSpacing": spacing, "road.start": 0.0, "road.speed": speed}
        with Station(params=params) as s:
            out.append(s.run(["road.z"], length / speed, h)[:, 1])
    return out


def test_without_spacing_both_tracks_are_one_profile(fmu_path):
    left, right = _profiles(5, 0.0, length=200.0)
    assert np.array_equal(left, right)


def test_the_tracks_coherence_is_the_isotropic_surfaces(fmu_path):
    """The coherence of the two tracks B = 2.9 m apart, estimated from 40 roads (Welch's
    cross- and auto-spectra summed over bands of wavenumber, 2 km each), against the closed
    form for an isotropic surface with the ISO 8608 slope (Kamash & Robson 1978),
    γ(n) = 2πnB·K₁(2πnB), averaged over each band's harmonics with their weights a_i² ∝ n⁻².
    The estimate is a statistic: over N harmonics its standard deviation is
    √((1 − γ²)/2N), and each band must lie within four of them (measured: within 0.02 of
    0.50, 0.24, 0.11, 0.04 in the first four bands)."""
    bands = np.array([0.05, 0.1, 0.15, 0.2, 0.3, 0.5, 1.0, 2.0])
    seeds = range(1, 41)
    dx = 0.1
    sums = np.zeros((len(bands) - 1, 3))
    for seed in seeds:
        left, right = (p[int(2.0 / dx) :] for p in _profiles(seed, SPACING))  # past the 1 m fade-in
        f, pll = signal.welch(left, fs=1 / dx, nperseg=4096)
        _, prr = signal.welch(right, fs=1 / dx, nperseg=4096)
        _, plr = signal.csd(left, right, fs=1 / dx, nperseg=4096)
        for k in range(len(bands) - 1):
            m = (f >= bands[k]) & (f < bands[k + 1])
            sums[k] += [plr[m].real.sum(), pll[m].sum(), prr[m].sum()]
    # the road's harmonics (docs/model.md §12)
    dn = (5.0 - 0.05) / 500
    n = 0.05 + (np.arange(500) + 0.5) * dn
    x = 2 * np.pi * n * SPACING
    gamma = x * special.k1(x)
    for k in range(len(bands) - 1):
        m = (n >= bands[k]) & (n < bands[k + 1])
        expected = (gamma[m] / n[m] ** 2).sum() / (1 / n[m] ** 2).sum()
        estimate = sums[k, 0] / np.sqrt(sums[k, 1] * sums[k, 2])
        sigma = np.sqrt((1 - expected**2) / (2 * m.sum() * len(seeds)))
        assert abs(estimate - expected) < 4 * sigma, (bands[k], estimate, expected, sigma)
    # and the closed form's shape itself: nearly one at long wavelengths, gone by nB = 1
    assert gamma[0] > 0.6 and gamma[n * SPACING > 1.0].max() < 0.01
